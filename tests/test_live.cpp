// The viewer's live simulation: every slider moved through its range keeps the engine valid,
// statistics restart at each change, and T_eff so far comes from two masses.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/measure/live.hpp"

using namespace vp;
using Catch::Matchers::Contains;

TEST_CASE("moving every slider through its range keeps validate() true", "[live]") {
  SceneParams s;
  s.n = 100;
  s.width = 20;
  s.v_wall = 10;
  LiveSimulation live(s);
  const std::vector<std::pair<std::string, std::vector<double>>> sweeps = {
      {"alpha", {0.5, 0.7, 0.9, 0.99, 1.0}}, {"alpha_p", {0.5, 0.8, 1.0}}, {"mass_ratio", {1, 10, 100, 1000, 60}},
      {"v_wall", {1, 5, 40, 200, 10}},       {"gravity", {0.1, 1, 5, 1}},
  };
  double last_tau = live.tau();
  int changes = 0;
  for (const auto& [key, values] : sweeps) {
    for (double v : values) {
      live.set(key, v);
      ++changes;
      INFO(key << " = " << v);
      CHECK(live.restart_tau() == live.tau());  // statistics restarted
      for (int f = 0; f < 30; ++f) {
        live.advance(0.5);
        live.engine().validate();
      }
      const Snapshot snap = live.snapshot();
      CHECK(snap.tau >= last_tau);  // the session's tau never goes back
      last_tau = snap.tau;
      for (int i = 0; i < s.n; ++i) CHECK(snap.z[i] <= snap.piston_z - s.diameter / 2 + 1e-6);
    }
  }
  CHECK(live.scene().gravity == 1);
  CHECK(live.rebuilds() == 1u + changes);
  CHECK_THROWS_WITH(live.set("n", 3), Contains("not a live parameter"));
  CHECK_THROWS_WITH(live.set("alpha", 1.5), Contains("alpha"));
}

TEST_CASE("T_eff so far: two masses give dL/dM", "[live]") {
  SceneParams s;
  s.n = 60;
  s.width = 20;
  s.wall = WallKind::thermal;
  s.wall_temperature = 100;
  s.alpha = s.alpha_p = 1;
  s.mass_ratio = 10;
  LiveSimulation live(s);
  CHECK(std::isnan(live.effective_temperature()));
  for (int f = 0; f < 400; ++f) live.advance(1);
  live.set("mass_ratio", 20);
  for (int f = 0; f < 400; ++f) live.advance(1);
  REQUIRE(live.segments().size() == 1);
  const double teff = live.effective_temperature();
  // a rough estimate (a finite difference of two short runs): the right sign and size
  CHECK(teff > 30);
  CHECK(teff < 300);
}
