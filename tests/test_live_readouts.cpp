// One rule for what cannot be estimated: NaN in data (null in JSON), "n/a" on screen.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/tally.hpp"
#include "core/measure/frame.hpp"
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

TEST_CASE("readouts_of scales, and says nothing while settling", "[readouts]") {
  Snapshot s;
  s.unit_length = 2;
  s.piston_z = 10;
  s.L = 8;
  s.sigma = 1;
  s.ell3 = 0.1;
  s.ell4 = 3;
  s.T_P = 2;
  s.T_L = 4;
  Readouts r = readouts_of(s);
  CHECK(r.z_star == 5);
  CHECK(r.L_star == 4);
  CHECK(r.sigma_star == 0.5);
  CHECK(r.tp_over_tl == 0.5);
  CHECK(std::isnan(r.tp_over_tl_error));
  s.settling = true;
  r = readouts_of(s);
  CHECK(r.z_star == 5);  // the piston is shown; no statistic from before the transient
  CHECK(std::isnan(r.L_star));
  CHECK(std::isnan(r.tp_over_tl));
  CHECK(readout_text(std::nan(""), "%.3f") == "n/a");
  CHECK(readout_text(0.5, "%.3f") == "0.500");
}

TEST_CASE("readout_texts: estimates to their error's precision, n/a where none", "[readouts]") {
  const double nan = std::nan("");
  Readouts r{1234.56, 5.123456, 4.98765, 0.51234, 0.0123456, 3.00049, 0.8423,
             0.1234,  nan,      nan,     1.0012,  0.0034,    nan,     nan};
  ReadoutTexts t = readout_texts(r, " +- ");
  CHECK(t.tau == "1234.6");
  CHECK(t.z_star == "5.123");
  CHECK(t.L_star == "4.988");
  CHECK(t.sigma_star == "0.5123");
  CHECK(t.force_balance == "1.0012 +- 0.0034");
  CHECK(t.teff_over_tp == "n/a");
  r.L_star_error = 0.0123;
  r.teff_over_tp = 1.23456;
  CHECK(readout_texts(r, " +- ").L_star == "4.988 +- 0.012");
  CHECK(readout_texts(r, " +- ").teff_over_tp == "1.235");
  CHECK(t.ell3 == "0.01235");
  CHECK(t.ell4 == "3");
  CHECK(t.tp_over_tl == "0.84 +- 0.12");
  r.tp_over_tl_error = nan;
  CHECK(readout_texts(r, " +- ").tp_over_tl == "0.8423");
  r.L_star = nan;
  r.tp_over_tl = nan;
  t = readout_texts(r, " +- ");
  CHECK(t.L_star == "n/a");
  CHECK(t.tp_over_tl == "n/a");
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
