// One rule for what cannot be estimated: NaN in data (null in JSON), "n/a" on screen.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/tally.hpp"
#include "core/measure/live.hpp"
#include "core/measure/live_readouts.hpp"
#include "core/measure/observables.hpp"

using namespace vp;

TEST_CASE("piston_readouts: NaN where nothing can be estimated", "[readouts]") {
  Tally t;
  PistonReadouts r = piston_readouts(t, 10, 60);
  CHECK(std::isnan(r.L));
  CHECK(std::isnan(r.sigma));
  CHECK(std::isnan(r.ell3));
  CHECK(std::isnan(r.T_P));
  CHECK(std::isnan(r.T_L));
  t.time = 2;  // a piston at rest for 2 time units at z_ref + 1: a mean, no spread
  t.z1 = 2;
  t.z2 = 2;
  r = piston_readouts(t, 10, 60);
  CHECK(r.L == 11);
  CHECK(r.sigma == 0);
  CHECK(std::isnan(r.ell3));  // the moments of ell need a spread
  CHECK(std::isnan(r.ell4));
  CHECK(r.T_P == 0);
  CHECK(std::isnan(r.T_L));
  t.layer_count = 2;
  t.layer_kx = 2;
  t.layer_kz = 2;
  CHECK(piston_readouts(t, 10, 60).T_L == 1);
}

TEST_CASE("live_readouts: null while settling, the scene typed by the table", "[readouts]") {
  SceneParams scene;
  scene.n = 60;
  scene.width = 12;
  scene.transient = 20;
  LiveSimulation live(scene);
  nlohmann::json j = live_readouts(live);
  CHECK(j["settling"] == true);
  CHECK(j["L_star"].is_null());
  CHECK(j["tp_over_tl"].is_null());
  CHECK(j["hist_ell"].empty());
  CHECK(j["scene"]["n"] == 60);
  CHECK(j["scene"]["wall"] == "sawtooth");
  CHECK(j["scene"].size() == scene_key_table().size());
  while (live.settling()) live.advance(1);
  for (int k = 0; k < 20; ++k) live.advance(1);
  j = live_readouts(live);
  CHECK(j["settling"] == false);
  CHECK(j["L_star"].is_number());
  CHECK(j["L_star"].get<double>() > 0);
  CHECK(j["hist_ell"].size() == 60);
}
