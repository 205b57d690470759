// Batch filters in front of the disk-disk contact solvers, for the engine's innermost loop:
// one disk against every member of a cell, all partners at once.
//
// Why: in the piston column a prediction tries 20 to 40 partners and about 95% miss; the
// scalar solver spends most of its time rejecting them in unpredictable branches. Here every
// partner takes the same branch-free arithmetic of the solvers' rejecting steps, which the
// compiler vectorises (an AVX2 build of the same loop is chosen at run time where the CPU has
// it), and only the survivors go to the exact scalar solver. The same IEEE operations in the
// same order (no FMA: -ffp-contract=off) make the filter's decisions those of the solvers on
// every machine (tests/test_pair_scan.cpp checks it on random and edge cases).
#pragma once

#include <cstdint>

namespace vp {

// Partners' states (each at its own clock t), structure-of-arrays, `count` entries. The
// arrays must be readable up to `count` rounded up to a multiple of kLanes, with finite values
// there (their results are ignored): the filters work in whole vectors.
struct PartnerStates {
  static constexpr int kLanes = 4;  // an AVX2 vector of doubles
  // `n` rounded up to whole vectors: the readable length for n partners.
  static constexpr int padded(int n) { return (n + kLanes - 1) / kLanes * kLanes; }
  const double* x;
  const double* z;
  const double* vx;
  const double* vz;
  const double* t;
  int count;
  // Partners start .. start + chunk - 1 (at most 64: one filter call).
  PartnerStates slice(int start, int chunk) const {
    return {x + start, z + start, vx + start, vz + start, t + start, chunk};
  }
};

// The disk being predicted, at `now`.
struct ScanOrigin {
  double x, z, vx, vz;
  double now;
  double gravity;
  double diameter;
  double period;  // x period for the periodic-image solver
};

// Bit k (count <= 64) clear where disk_disk_time(partner k at `now`, shifted by (shift_x[k],
// shift_z[k])) is certainly kNever (receding, or passing more than d away), set where the
// scalar solver must decide; bits past the count are clear.
std::uint64_t pair_candidates(const ScanOrigin& o, const PartnerStates& p, const double* shift_x,
                              const double* shift_z);
// pair_candidates with one shift for every partner (the members of one cell).
std::uint64_t pair_candidates_shifted(const ScanOrigin& o, const PartnerStates& p, double shift_x, double shift_z);
// Bit k clear where disk_disk_time_periodic_x(partner k at `now`, ...) is certainly kNever
// (nearly every partner: steep relative motion whose nearest image is missed or behind), set
// where the scalar solver must decide; never clear for a partner the solver would hit; bits
// past the count are clear. (Full-width rows only: no z shift.)
std::uint64_t periodic_x_candidates(const ScanOrigin& o, const PartnerStates& p);

// periodic_x_candidates of up to three rows at once, their bits side by side:
// row r's partner k at bit first[r] + k (first[0] = 0, the counts summing to at most 64; bits
// past the last row's count are clear). One call instead of one per row.
std::uint64_t periodic_x_candidates_rows(const ScanOrigin& o, const PartnerStates* rows, int row_count, int* first);

// Which build runs ("avx2" or "generic"), for benchmarks and tests.
const char* pair_scan_isa();
// For tests: builds this CPU can run (0 generic, 1 avx2: 1 or 2 of them), and forcing one
// (-1: the best again).
int pair_scan_builds();
void pair_scan_force_build(int build);

}  // namespace vp
