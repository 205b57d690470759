// Error bars: correlation times of known processes and the coverage of the jackknife.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/rng.hpp"
#include "core/measure/statistics.hpp"

using namespace vp;

namespace {
std::vector<double> ar1(Rng& rng, double phi, int n) {
  std::vector<double> x(n);
  double v = 0;
  for (int k = 0; k < n; ++k) x[k] = v = phi * v + rng.normal();
  return x;
}
// `trajectories` series of `n` AR(1) bins each, as bins of the piston's height (z1, time 1).
std::vector<std::vector<Tally>> ar1_bins(Rng& rng, double phi, int trajectories, int n) {
  std::vector<std::vector<Tally>> bins(trajectories);
  for (auto& traj : bins)
    for (double x : ar1(rng, phi, n)) {
      Tally t;
      t.time = 1;
      t.z1 = x;
      traj.push_back(t);
    }
  return bins;
}
}  // namespace

TEST_CASE("integrated autocorrelation time of AR(1) series", "[statistics]") {
  Rng rng(1, 0);
  // tau_int = (1 + phi) / (2 (1 - phi)) in units of the spacing. The estimate with a window of
  // M lags has a variance of 2 (2M + 1) / N tau^2 (Madras and Sokal 1988), here with M about
  // 6 tau (Sokal's window) and N = 2e5 points: within 3 of those standard errors.
  for (double phi : {0.0, 0.5, 0.9}) {
    std::vector<std::vector<double>> series;
    for (int k = 0; k < 4; ++k) series.push_back(ar1(rng, phi, 50000));
    const double expected = (1 + phi) / (2 * (1 - phi));
    const double window = std::ceil(6 * expected), points = 4 * 50000;
    const double se = expected * std::sqrt(2 * (2 * window + 1) / points);
    const double tau = integrated_autocorrelation_time(series);
    INFO("phi " << phi << ": tau_int " << tau << ", expected " << expected << " +- " << se);
    CHECK(std::fabs(tau - expected) < 3 * se);
  }
}

TEST_CASE("jackknife errors over blocks cover the truth at the stated rate", "[statistics]") {
  // Correlated data (AR(1), phi = 0.8) in bins, blocks of 10 tau_int: the 1-SE interval of the
  // mean must contain the true mean (0) in ~68% of 400 independent data sets (binomial SE 2.3%).
  Rng rng(2, 0);
  const double phi = 0.8;
  int covered = 0;
  const int sets = 400;
  for (int k = 0; k < sets; ++k) {
    const std::vector<std::vector<Tally>> bins = ar1_bins(rng, phi, 2, 2000);
    const int length = static_cast<int>(std::ceil(10 * (1 + phi) / (2 * (1 - phi))));
    const auto blocks = make_blocks(bins, length);
    std::vector<Tally> per_traj(2);
    for (int j = 0; j < 2; ++j)
      for (const auto& b : bins[j]) per_traj[j] += b;
    const Estimate e = estimate(blocks, per_traj, [](const Tally& t) { return t.z1 / t.time; });
    covered += std::fabs(e.value) <= e.error;
  }
  const double rate = static_cast<double>(covered) / sets;
  INFO("coverage " << rate);
  CHECK(std::fabs(rate - 0.683) < 3 * 0.023);
}

TEST_CASE("blocks: remainder joins the last block, a short trajectory is one block", "[statistics]") {
  std::vector<std::vector<Tally>> bins(2);
  for (int k = 0; k < 25; ++k) {
    Tally t;
    t.time = 1;
    bins[0].push_back(t);
  }
  for (int k = 0; k < 3; ++k) {
    Tally t;
    t.time = 1;
    bins[1].push_back(t);
  }
  const auto blocks = make_blocks(bins, 10);
  REQUIRE(blocks.size() == 3);
  CHECK(blocks[0].time == 10);
  CHECK(blocks[1].time == 15);
  CHECK(blocks[2].time == 3);
}

TEST_CASE("an estimate's own correlation time and effective samples, from its error", "[statistics]") {
  // AR(1) bins, blocks of 10 tau: the estimate's tau_int is (1 + phi) / (2 (1 - phi)) bins, up to
  // the noise of the blocked variance (relative standard error sqrt(2 / blocks)) and its
  // blocking bias (about -1/10): within 3 of those standard errors plus the bias.
  Rng rng(3, 0);
  for (double phi : {0.0, 0.8}) {
    const std::vector<std::vector<Tally>> bins = ar1_bins(rng, phi, 4, 20000);
    const double expected = (1 + phi) / (2 * (1 - phi));
    const int length = static_cast<int>(std::ceil(10 * expected));
    const auto blocks = make_blocks(bins, length);
    std::vector<Tally> pooled, per_traj(4);
    for (int j = 0; j < 4; ++j)
      for (const auto& b : bins[j]) {
        per_traj[j] += b;
        pooled.push_back(b);
      }
    const Estimator mean = [](const Tally& t) { return t.z1 / t.time; };
    Estimate e = estimate(blocks, per_traj, mean);
    add_correlation(e, pooled, mean);
    const double se = expected * std::sqrt(2.0 / static_cast<double>(blocks.size()));
    INFO("phi " << phi << ": tau_int " << e.tau_int_bins << ", expected " << expected << " +- " << se);
    CHECK(std::fabs(e.tau_int_bins - expected) < 3 * se + 0.1 * expected);
    CHECK(e.effective_samples == Approx(80000 / (2 * e.tau_int_bins)));
  }
  // no error, no correlation time: unknown, not 0
  Estimate none;
  add_correlation(none, {Tally{}, Tally{}}, [](const Tally&) { return 1.0; });
  CHECK(std::isnan(none.tau_int_bins));
  CHECK(std::isnan(none.effective_samples));
}
