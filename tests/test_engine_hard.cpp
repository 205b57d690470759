// Hard cases for the engine: each ends cleanly, with a result or a clear error, never a hang
// or an overlap.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/constants.hpp"
#include "core/engine/engine.hpp"
#include "core/measure/run.hpp"

using namespace vp;
using Catch::Matchers::Contains;

namespace {
double value(const RunOutput& out, const char* group, const char* key) {
  return out.summary[group][key]["value"].get<double>();
}
double error(const RunOutput& out, const char* group, const char* key) {
  return out.summary[group][key]["error"].get<double>();
}

// The wall's mean force equals the weight of disks and piston (momentum balance, exact in a
// steady state): within 3 of its standard errors.
void check_momentum_balance(const RunOutput& out) {
  const double ratio = value(out, "balance", "wall_force_over_weight");
  const double se = error(out, "balance", "wall_force_over_weight");
  INFO("wall force / weight " << ratio << " +- " << se);
  CHECK(se > 0);
  CHECK(std::fabs(ratio - 1) < 3 * se);
}

RunOutput quick_run(SceneParams s) {
  s.transient = 100;
  s.duration = 500;
  s.trajectories = 2;
  RunOptions o;
  o.threads = 2;
  return run_scene(s, o);
}
}  // namespace

TEST_CASE("inelastic collapse under a heavy piston is detected and named", "[engine][hard]") {
  SceneParams s;
  s.alpha = 0.5;
  s.mass_ratio = 1000;
  s.v_wall = 1;
  Engine e(s, 0);
  try {
    for (std::uint64_t k = 0; k < 50000000; ++k) e.step();
    FAIL("no collapse detected in 5e7 events");
  } catch (const EngineError& err) {
    const std::string what = err.what();
    CHECK_THAT(what, Contains("inelastic collapse"));
    CHECK_THAT(what, Contains("disk "));
    CHECK_THAT(what, Contains("t = "));
    CHECK_THAT(what, Contains("key tc"));
  }
}

TEST_CASE("the same collapse with the TC model runs and stays valid", "[engine][hard]") {
  SceneParams s;
  s.alpha = 0.5;
  s.mass_ratio = 1000;
  s.v_wall = 1;
  s.tc = 1e-4;
  Engine e(s, 0);
  for (int k = 0; k < 2000000; ++k) {
    REQUIRE(e.step());
    if (k % 1000 == 0) e.validate();
  }
  CHECK(e.counters().tc_elastic > 0);
  CHECK(e.counters().pair > 500000);
}

TEST_CASE("a light piston (M/m = 1): large excursions, always valid", "[engine][hard]") {
  SceneParams s;
  s.mass_ratio = 1;
  Engine e(s, 0);
  for (int k = 0; k < 1000000; ++k) {
    REQUIRE(e.step());
    if (k % 100 == 0) e.validate();
  }
  CHECK(e.counters().piston > 50);  // not vacuous: the light piston flies high and is hit rarely
  const RunOutput out = quick_run(s);
  CHECK(value(out, "piston", "L") > 0);
  check_momentum_balance(out);
}

TEST_CASE("a fast wall (v_wall = 1e4): the column 5e8 d tall scales like the default one", "[engine][hard]") {
  // In the dilute limit every length scales with v_W^2/g0: L* = L g0/v_W^2 at v_W = 1e4 (a
  // column 250^2 times taller, positions of ~1e9 d: the clock's and the heights' digits are
  // stretched) equals L* at the default v_W = 40 with the same run lengths, within 3 combined
  // standard errors. (Both runs see the same transient bias: 100 collisions per particle.)
  SceneParams fast;
  fast.v_wall = 1e4;
  const RunOutput f = quick_run(fast), d = quick_run(SceneParams{});
  CHECK(f.summary["counts"]["pair_collisions"].get<double>() >= 2 * 600 * fast.n / 2);
  const double diff = value(f, "scaled", "L_star") - value(d, "scaled", "L_star");
  const double se = std::hypot(error(f, "scaled", "L_star"), error(d, "scaled", "L_star"));
  INFO("L* at v_W = 1e4 minus L* at 40: " << diff << " +- " << se);
  CHECK(se > 0);
  CHECK(std::fabs(diff) < 3 * se);
}

TEST_CASE("a nearly still wall (v_wall = 1e-3): the gas settles into a bed, never denser than hexagonal",
          "[engine][hard]") {
  SceneParams s;
  s.v_wall = 1e-3;
  const RunOutput out = quick_run(s);
  const double phi = out.summary["gas"]["max_packing_fraction"].get<double>();
  const double L = value(out, "piston", "L");
  // a dense bed forms (the default gas is at phi ~ 0.001), below close packing (pi / (2 sqrt 3))
  CHECK(phi > 0.3);
  CHECK(phi < 0.9069);
  // the piston rests above the disks packed as densely as possible: N (pi d^2 / 4) / (0.9069 W)
  CHECK(L > s.n * 0.7853981633974483 / (0.9069 * s.width));
}

TEST_CASE("two disks under a piston", "[engine][hard]") {
  SceneParams s;
  s.n = 2;
  s.width = 4;
  s.v_wall = 5;
  Engine e(s, 0);
  for (int k = 0; k < 200000; ++k) {
    REQUIRE(e.step());
    e.validate();
  }
  CHECK(e.counters().pair > 100);
  const RunOutput out = quick_run(s);
  CHECK(value(out, "piston", "sigma") > 0);
  check_momentum_balance(out);
}

// [long]: 2 x 10^7 events before the watchdog fires (3-6 s here, 70 s under the sanitizers,
// which find nothing in a loop of two disks that its first thousand events would not show).
TEST_CASE("a gas that never collides stops with a clear error", "[engine][hard][long]") {
  SceneParams s;
  s.n = 2;
  // two disks moving only vertically, 10 d apart: wall and piston never change v_x, so they
  // never meet, and a duration counted in collisions could never be reached
  std::vector<DiskState> disks = {{5, 3, 0, 10, 0}, {15, 7, 0, -5, 0}};
  Engine e(s, disks, PistonState{50, 0, 0}, 0);
  try {
    for (std::uint64_t k = 0; k < 200000000; ++k) e.step();
    FAIL("no error in 2e8 events");
  } catch (const EngineError& err) {
    CHECK_THAT(std::string(err.what()), Contains("too dilute"));
  }
  CHECK(e.counters().pair == 0);
}

TEST_CASE("disks, wall and piston starting in contact, at rest", "[engine][hard]") {
  // A column of disks stacked exactly touching, the lowest on the floor, the piston resting on
  // the top one, everything at rest: every contact is at distance zero at t = 0.
  SceneParams s;
  s.n = 10;
  s.width = 4;
  s.v_wall = 3;
  std::vector<DiskState> disks;
  for (int k = 0; k < s.n; ++k) disks.push_back({1.0, 0.5 + k * 1.0, 0, 0, 0});
  const double top = 0.5 + (s.n - 1) * 1.0 + 0.5;
  Engine e(s, disks, PistonState{top, 0, 0}, 0);
  e.validate();
  for (int k = 0; k < 300000; ++k) {
    REQUIRE(e.step());
    if (k % 10 == 0) e.validate();
  }
  CHECK(e.counters().pair > 1000);
  CHECK(e.counters().piston > 10);
  CHECK(e.piston_height_at(e.now()) > top);  // the wall's kicks lifted the piston
}

// Large systems (issue 17): the layouts the engine takes past the cache, checked in full.
TEST_CASE("a box of 10^5 disks at packing fraction 0.3, validated every 10^3 events for 10^6 events",
          "[engine][hard][validate][large]") {
  SceneParams s;
  s.wall = WallKind::periodic;
  s.alpha = 1;
  s.n = 100000;
  s.width = s.height = std::sqrt(s.n * kPi / 4 / 0.3);
  Engine e(s, 3);
  const double energy = e.total_energy();
  for (int k = 0; k < 1000000; ++k) {
    REQUIRE(e.step());
    if (k % 1000 == 0) e.validate();
  }
  e.validate();
  CHECK(e.counters().pair > 250000);                        // not vacuous: the events were mostly collisions
  CHECK(std::fabs(e.total_energy() / energy - 1) < 1e-11);  // elastic: energy to round-off
}

TEST_CASE("a column of 42000 disks (N/W = 6), validated every 10^3 events for 10^6 events",
          "[engine][hard][validate][large]") {
  SceneParams s;
  s.n = 42000;
  s.width = s.n / 6.0;
  Engine e(s, 4);
  for (int k = 0; k < 1000000; ++k) {
    REQUIRE(e.step());
    if (k % 1000 == 0) e.validate();
  }
  e.validate();
  CHECK(e.counters().pair > 100000);
  CHECK(e.counters().wall > 1000);
  CHECK(e.counters().piston > 10);
}
