// core/measure/stationarity.hpp: the headline estimates' first and last thirds, on synthetic
// bins with a known answer (independent bins, so blocks of one bin are honest).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/measure/stationarity.hpp"

using namespace vp;

namespace {

// Trajectories of `bins` unit-time bins: the piston at height L(k) + noise in bin k (a narrow
// spread inside the bin), V^2 and the layer's temperature around 1.
std::vector<TrajectoryResult> synthetic(int trajectories, int bins, double drift_per_bin, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 1);
  std::vector<TrajectoryResult> out(trajectories);
  for (auto& r : out)
    for (int k = 0; k < bins; ++k) {
      Tally t;
      const double z = 100 + drift_per_bin * k + noise(rng), spread = 5 + 0.1 * noise(rng);
      t.time = 1;
      t.z1 = z;
      t.z2 = z * z + spread * spread;
      t.v2 = 1 + 0.05 * noise(rng);
      t.samples = 10;
      t.layer_count = 20;
      t.layer_kx = t.layer_kz = 20 * (1 + 0.05 * noise(rng));
      r.bins.push_back(t);
    }
  return out;
}

SceneParams piston_scene() {
  SceneParams s;
  s.mass_ratio = 1;  // piston mass = disk mass: T_P = <V^2>
  return s;
}

}  // namespace

TEST_CASE("stationarity: a stationary series passes, in about the stated fraction", "[stationarity]") {
  int warned = 0;
  const int runs = 200;
  for (int k = 0; k < runs; ++k) {
    const Stationarity s = test_stationarity(piston_scene(), synthetic(4, 60, 0, 100 + k), 1, 0);
    REQUIRE(s.tested);
    REQUIRE(s.quantities.size() == 4);
    for (const auto& q : s.quantities) REQUIRE(std::isfinite(q.drift_se));
    warned += !s.stationary();
  }
  // 4 quantities at 4 SE: about 3e-4 of runs warn (more with jackknife errors from 20 blocks
  // per third); 5 of 200 would say the error of the difference is underestimated
  CHECK(warned <= 5);
}

TEST_CASE("stationarity: a drift of the mean height is found and named", "[stationarity]") {
  // 0.04 per bin over 60 bins: thirds 1.6 apart, each mean's error 1/sqrt(80) = 0.11 (10 SE apart)
  const Stationarity s = test_stationarity(piston_scene(), synthetic(4, 60, 0.04, 7), 1, 0);
  REQUIRE(s.tested);
  CHECK_FALSE(s.stationary());
  REQUIRE(s.quantities[0].key == "piston.L");
  CHECK(s.quantities[0].drift_se > 4);
  REQUIRE(s.drift_messages().size() >= 1);
  CHECK(s.drift_messages()[0].rfind("piston.L drifts by +", 0) == 0);
  const nlohmann::json j = stationarity_json(s);
  CHECK(j["stationary"] == false);
  CHECK(j["quantities"]["piston.L"]["drift_se"].get<double>() > 4);
}

TEST_CASE("stationarity: a run too short for its blocks is tested roughly, and too few bins not at all",
          "[stationarity]") {
  const Stationarity rough = test_stationarity(piston_scene(), synthetic(2, 60, 0.04, 7), 40, 0);  // blocks > a third
  CHECK(rough.tested);
  CHECK(rough.rough);
  CHECK_FALSE(rough.stationary());
  CHECK(stationarity_json(rough)["rough"] == true);
  const Stationarity s = test_stationarity(piston_scene(), synthetic(1, 6, 0, 3), 1, 0);  // 2 bins per third
  CHECK_FALSE(s.tested);
  CHECK_FALSE(s.stationary());
  CHECK(stationarity_json(s)["stationary"].is_null());
}
