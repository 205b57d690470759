// Batch form of the disk-disk contact solvers for the engine's innermost loop: one disk
// against every member of a cell, all partners at once.
//
// Why: in the piston column a prediction tries 20 to 40 partners and nearly all miss; the
// scalar solver spends most of its time in unpredictable branches. Here every partner takes
// the same branch-free arithmetic (misses become kNever by selection), which the compiler
// vectorises, with an AVX2 build of the same loop chosen at run time where the CPU has it.
// Both builds do the same IEEE operations in the same order (no FMA: -ffp-contract=off), so
// the times are bit-identical to disk_disk_time / disk_disk_time_periodic_x on every machine
// (tests/test_pair_scan.cpp checks this on random and edge cases).
#pragma once

#include <cstdint>

namespace vp {

// Partners' states (each at its own clock t), structure-of-arrays, `count` entries.
struct PartnerBatch {
  static constexpr int kCapacity = 64;
  static constexpr int kLanes = 4;  // the filters work in whole groups of this many partners
  double x[kCapacity], z[kCapacity], vx[kCapacity], vz[kCapacity], t[kCapacity];
  double sx[kCapacity], sz[kCapacity];  // image shift of each partner (periodic wraps)
  int count = 0;
  // Fills the lanes from count up to the next multiple of kLanes with a copy of lane 0
  // (call before a filter; count stays).
  void pad() {
    for (int k = count; k % kLanes; ++k) {
      x[k] = x[0], z[k] = z[0], vx[k] = vx[0], vz[k] = vz[0], t[k] = t[0], sx[k] = sx[0], sz[k] = sz[0];
    }
  }
};

// The disk being predicted, at `now`.
struct ScanOrigin {
  double x, z, vx, vz;
  double now;
  double gravity;
  double diameter;
  double period;            // x period for the periodic-image solver
};

// out[k] = 0 where disk_disk_time(partner k at `now`, shifted by its (sx, sz)) is certainly
// kNever (receding, or passing more than d away), 1 where the scalar solver must decide.
void pair_candidates(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out);
// out[k] = 0 where disk_disk_time_periodic_x(partner k at `now`, ...) is certainly kNever
// (nearly every partner: steep relative motion whose nearest image is missed or behind), 1
// where the scalar solver must decide. Never 0 for a partner the solver would hit.
void periodic_x_candidates(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out);

// Which build runs ("avx2" or "generic"), for benchmarks and tests.
const char* pair_scan_isa();
// For tests: force the generic build (false: choose by CPU again).
void pair_scan_force_generic(bool generic);

}  // namespace vp
