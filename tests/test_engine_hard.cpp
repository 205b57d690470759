// Hard cases for the engine: each ends cleanly, with a result or a clear error, never a hang
// or an overlap.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/engine.hpp"
#include "core/measure/run.hpp"

using namespace vp;
using Catch::Matchers::Contains;

namespace {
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
  CHECK(std::isfinite(out.summary["piston"]["L"]["value"].get<double>()));
}

TEST_CASE("extreme wall speeds: v_wall = 1e4 and 1e-3 give results", "[engine][hard]") {
  for (double v : {1e4, 1e-3}) {
    SceneParams s;
    s.v_wall = v;
    INFO("v_wall = " << v);
    const RunOutput out = quick_run(s);
    const double L = out.summary["piston"]["L"]["value"].get<double>();
    CHECK(std::isfinite(L));
    CHECK(L > 0);
    CHECK(out.summary["counts"]["pair_collisions"].get<double>() >= 2 * 600 * s.n / 2);
  }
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
  CHECK(std::isfinite(out.summary["piston"]["sigma"]["value"].get<double>()));
}

TEST_CASE("a gas that never collides stops with a clear error", "[engine][hard]") {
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
