// The batch filters of core/engine/pair_scan.hpp against the scalar solvers they stand in front of:
// a filter may keep a partner that misses (the scalar solver then says kNever), but it must
// never drop one the scalar solver would hit. Every build the CPU can run (generic, AVX2) must
// agree lane for lane.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/engine/contact.hpp"
#include "core/engine/pair_scan.hpp"
#include "core/engine/rng.hpp"

using namespace vp;

namespace {

struct Partner {
  double x, z, vx, vz, t;
};

// A cell's structure-of-arrays, padded to whole vectors (with zeros, as the grid keeps them,
// or with a given partner: one the filters keep, so that a padding lane leaking into the mask
// shows).
struct Cell {
  std::vector<double> x, z, vx, vz, t;
  explicit Cell(const std::vector<Partner>& ps, Partner pad = {0, 0, 0, 0, 0}) {
    const std::size_t n = static_cast<std::size_t>(PartnerStates::padded(static_cast<int>(ps.size())));
    x.assign(n, pad.x), z.assign(n, pad.z), vx.assign(n, pad.vx), vz.assign(n, pad.vz), t.assign(n, pad.t);
    for (std::size_t k = 0; k < ps.size(); ++k)
      x[k] = ps[k].x, z[k] = ps[k].z, vx[k] = ps[k].vx, vz[k] = ps[k].vz, t[k] = ps[k].t;
  }
  PartnerStates states(int count) const { return {x.data(), z.data(), vx.data(), vz.data(), t.data(), count}; }
};

// One random partner around the origin disk, with the awkward cases mixed in: nearly
// horizontal or vertical relative motion, tiny speeds, touching and overlapped pairs.
Partner random_partner(Rng& rng, const ScanOrigin& o, double width, double sx, double sz) {
  Partner p;
  const double kind = rng.uniform();
  p.t = o.now - 3 * rng.uniform();
  p.vx = rng.normal() * 5;
  p.vz = rng.normal() * 5;
  if (kind < 0.1)
    p.vz = o.vz + 1e-9 * rng.normal() + o.gravity * (o.now - p.t);  // relative uz ~ 0
  else if (kind < 0.2)
    p.vx = o.vx + 1e-9 * rng.normal();  // relative ux ~ 0
  else if (kind < 0.25) {
    p.vx = o.vx;
    p.vz = o.vz + o.gravity * (o.now - p.t);
  }  // no relative motion
  // Place it so that at `now` it sits at a chosen offset from the origin disk.
  double ox = (rng.uniform() - 0.5) * width, oz = (rng.uniform() - 0.5) * 8;
  if (kind > 0.9) {  // touching or slightly overlapped (round-off), any direction
    const double a = 2 * 3.14159265358979 * rng.uniform();
    const double r = o.diameter * (1 + (rng.uniform() - 0.7) * 1e-12);
    ox = r * std::cos(a);
    oz = r * std::sin(a);
  }
  const double dt = o.now - p.t;
  p.x = o.x + ox - sx - p.vx * dt;
  p.z = o.z + oz - sz - p.vz * dt + 0.5 * o.gravity * dt * dt;
  return p;
}

// Engine::disk_at's arithmetic, then the scalar solver, as Engine::scan_cells calls it.
double scalar_time(const ScanOrigin& o, const Partner& p, double sx, double sz, bool periodic_x) {
  const double dt = o.now - p.t;
  const double x = p.x + p.vx * dt;
  const double z = p.z + p.vz * dt - 0.5 * o.gravity * dt * dt;
  const double vz = p.vz - o.gravity * dt;
  if (periodic_x) return disk_disk_time_periodic_x(x - o.x, z + sz - o.z, p.vx - o.vx, vz - o.vz, o.diameter, o.period);
  return disk_disk_time(x + sx - o.x, z + sz - o.z, p.vx - o.vx, vz - o.vz, o.diameter);
}

// A partner overlapping the origin disk (seen through the shift) and approaching it: every
// filter keeps it (the periodic one too: no vertical relative motion, so not steep).
Partner approaching_partner(const ScanOrigin& o, double sx, double sz) {
  return {o.x + 0.5 * o.diameter - sx, o.z - sz, o.vx - 1, o.vz, o.now};
}

// Bits 0 .. count-1.
std::uint64_t first_bits(int count) {
  return count < 64 ? (std::uint64_t{1} << count) - 1 : ~std::uint64_t{0};
}

}  // namespace

TEST_CASE("batch filters never drop a partner the scalar solver hits", "[pair_scan]") {
  Rng rng(17, 0);
  long kept = 0, hits = 0, total = 0;
  for (int round = 0; round < 20000; ++round) {
    const double width = 3 + 100 * rng.uniform();
    const ScanOrigin o{width * rng.uniform(),
                       50 * rng.uniform(),
                       rng.normal() * 5,
                       rng.normal() * 5,
                       10 * rng.uniform(),
                       round % 3 ? 1.0 : 0.0,
                       1.0,
                       width};  // (gravity 0: the fall-free variants)
    // the cell's image shift (periodic wraps), as the engine passes it
    const double kind = rng.uniform();
    const double sx = kind < 0.3 ? (rng.uniform() < 0.5 ? -width : width) : 0;
    const double sz = kind > 0.6 ? (rng.uniform() < 0.5 ? -40.0 : 40.0) : 0;
    std::vector<Partner> ps(1 + static_cast<int>(rng.uniform() * 63));
    for (auto& p : ps) p = random_partner(rng, o, width, sx, sz);
    const Cell cell(ps, approaching_partner(o, sx, sz));
    const PartnerStates states = cell.states(static_cast<int>(ps.size()));
    const std::vector<double> shift_x(cell.x.size(), sx), shift_z(cell.x.size(), sz);
    for (bool periodic_x : {false, true}) {
      std::uint64_t masks[2];
      for (int build = 0; build < pair_scan_builds(); ++build) {
        pair_scan_force_build(build);
        masks[build] =
            periodic_x ? periodic_x_candidates(o, states) : pair_candidates(o, states, shift_x.data(), shift_z.data());
        REQUIRE((masks[build] & ~first_bits(states.count)) == 0);  // the padding lanes do not leak
        REQUIRE(masks[build] == masks[0]);                         // every build agrees with the generic one
        if (!periodic_x) {  // one shift for the whole cell: the same decisions as per-partner shifts
          const std::uint64_t shifted = pair_candidates_shifted(o, states, sx, sz);
          REQUIRE(shifted == masks[build]);
        }
      }
      pair_scan_force_build(-1);
      for (int k = 0; k < states.count; ++k) {
        INFO("round " << round << " partner " << k << " periodic " << periodic_x);
        const bool kept_k = (masks[0] >> k) & 1;
        // (full-width rows have no shifts: the periodic filter and solver see the partner as it is)
        const double t = periodic_x ? scalar_time(o, ps[k], 0, 0, true) : scalar_time(o, ps[k], sx, sz, false);
        ++total;
        if (t < kNever) {
          ++hits;
          REQUIRE(kept_k);
        }
        kept += kept_k;
      }
    }
  }
  INFO("best build " << pair_scan_isa() << ", " << pair_scan_builds() << " builds compared");
  CHECK(hits > 20000);      // the cases exercise real contacts
  CHECK(kept < total / 2);  // and the filters do drop most partners
}

TEST_CASE("three rows' periodic filter in one call: the rows' own masks side by side", "[pair_scan]") {
  Rng rng(23, 0);
  long set_bits = 0;
  for (int round = 0; round < 3000; ++round) {
    const double width = 3 + 100 * rng.uniform();
    const ScanOrigin o{width * rng.uniform(),
                       50 * rng.uniform(),
                       rng.normal() * 5,
                       rng.normal() * 5,
                       10 * rng.uniform(),
                       1.0,
                       1.0,
                       width};
    const int rows_n = 1 + round % 3;
    std::vector<Cell> cells;
    std::vector<int> counts;
    int total = 0;
    for (int r = 0; r < rows_n; ++r) {
      const int left = 64 - total - (rows_n - 1 - r);  // room for at least one partner in each later row
      const int count = 1 + static_cast<int>(rng.uniform() * std::min(left, 30));
      std::vector<Partner> ps(count);
      for (auto& p : ps) p = random_partner(rng, o, width, 0, 0);
      cells.emplace_back(ps, approaching_partner(o, 0, 0));
      counts.push_back(count);
      total += count;
    }
    std::vector<PartnerStates> rows;
    for (int r = 0; r < rows_n; ++r) rows.push_back(cells[r].states(counts[r]));
    for (int build = 0; build < pair_scan_builds(); ++build) {
      pair_scan_force_build(build);
      std::uint64_t expected = 0;
      for (int r = 0, base = 0; r < rows_n; ++r) {
        const std::uint64_t m = periodic_x_candidates(o, rows[r]);
        REQUIRE((m & ~first_bits(counts[r])) == 0);
        expected |= m << base;
        base += counts[r];
      }
      int first[3] = {-1, -1, -1};
      const std::uint64_t got = periodic_x_candidates_rows(o, rows.data(), rows_n, first);
      INFO("round " << round << " build " << build);
      REQUIRE(got == expected);
      REQUIRE((got & ~first_bits(total)) == 0);
      REQUIRE(first[0] == 0);
      for (int r = 1; r < rows_n; ++r) REQUIRE(first[r] == first[r - 1] + counts[r - 1]);
      set_bits += __builtin_popcountll(got);
    }
    pair_scan_force_build(-1);
  }
  CHECK(set_bits > 1000);  // not vacuous: survivors in the masks compared
}
