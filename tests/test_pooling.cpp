// The pooling stage on synthetic bins with a known answer: the pooled L is the exact time
// average over every trajectory's bins, and its error the standard error of independent bins.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/rng.hpp"
#include "core/measure/pooling.hpp"

using namespace vp;

TEST_CASE("pooled L: the time average of all bins, its error that of independent bins", "[pooling]") {
  SceneParams scene;
  MeasureConfig config;
  config.z_ref = 100;
  Rng rng(7, 0);
  constexpr int kTrajectories = 2, kBins = 400;
  constexpr double kSpread = 1.5;
  std::vector<TrajectoryResult> results(kTrajectories);
  double sum = 0, sum2 = 0;
  for (auto& r : results) {
    for (int b = 0; b < kBins; ++b) {  // a piston resting at a new height in each bin of unit time
      const double h = 5 + kSpread * rng.normal();
      Tally t;
      t.time = 1;
      t.z1 = h;
      t.z2 = h * h;
      t.z3 = h * h * h;
      t.z4 = h * h * h * h;
      t.v2 = 0.25;
      r.bins.push_back(t);
      sum += h;
      sum2 += h * h;
    }
  }
  const RunEstimates e = pool_estimates(scene, results, config);
  const double n = kTrajectories * kBins, mean = sum / n;
  CHECK(e.piston.L.value == Approx(config.z_ref + mean).epsilon(1e-12));
  CHECK(e.piston.T_P.value == Approx(scene.piston_mass() * 0.25).epsilon(1e-12));
  const double se = std::sqrt((sum2 / n - mean * mean) / (n - 1));
  const double blocks = static_cast<double>(e.blocking.blocks);
  INFO("error " << e.piston.L.error << " against " << se << " from " << blocks << " blocks");
  REQUIRE(blocks >= 20);
  // the error of an error estimate from B blocks is about 1/sqrt(2 (B - 1)) of it
  CHECK(std::abs(e.piston.L.error / se - 1) < 3 / std::sqrt(2 * (blocks - 1)));
  CHECK(e.counts.events == 0);
  CHECK(e.final_state_hash.size() == kTrajectories);
}
