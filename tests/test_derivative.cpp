// The model-free derivative dL*/dmu (core/research/derivative.*): exact where it must be, its
// errors those of the linear map, and the choice of window and degree (docs/OUTPUT.md) from
// the research's own mass grids.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/research/derivative.hpp"

using namespace vp;

namespace {

// L* = A ln(1 + B/mu) (1 + c/mu): the research's law times a correction it cannot absorb.
double corrected_law(double A, double B, double c, double mu) {
  return A * std::log1p(B / mu) * (1 + c / mu);
}
double corrected_law_slope(double A, double B, double c, double mu) {
  return -A * B / (mu * (mu + B)) * (1 + c / mu) - A * std::log1p(B / mu) * c / (mu * mu);
}

}  // namespace

TEST_CASE("local slopes: exact where ln L* is a quadratic in ln mu, any window", "[derivative]") {
  const std::vector<double> mu = {10, 15, 24, 36, 60, 90, 150, 240};
  std::vector<double> y, err;
  for (double m : mu) {
    const double t = std::log(m);
    y.push_back(std::exp(3 - 0.7 * t + 0.05 * t * t));
    err.push_back(0.01 * y.back() * (1 + m / 100));  // unequal errors: the weights must not matter
  }
  for (int window : {3, 5, 8}) {
    const LocalSlopes s = local_slopes(mu, y, err, {window, 2});
    REQUIRE(s.ok);
    for (std::size_t i = 0; i < mu.size(); ++i) {
      const double t = std::log(mu[i]), exact = y[i] * (-0.7 + 0.1 * t) / mu[i];
      CHECK(s.slope[i] == Approx(exact).epsilon(1e-9));
    }
  }
}

TEST_CASE("local slopes: input order does not matter, too few points are refused", "[derivative]") {
  const std::vector<double> mu = {60, 24, 150, 36, 90, 120}, y = {1.1, 1.66, 0.63, 1.4, 0.87, 0.73};
  const std::vector<double> err(6, 0.003);
  const LocalSlopes s = local_slopes(mu, y, err);
  const LocalSlopes sorted = local_slopes({24, 36, 60, 90, 120, 150}, {1.66, 1.4, 1.1, 0.87, 0.73, 0.63}, err);
  REQUIRE(s.ok);
  CHECK(s.slope[0] == Approx(sorted.slope[2]).epsilon(1e-12));
  CHECK(s.slope[2] == Approx(sorted.slope[5]).epsilon(1e-12));
  CHECK(s.error(1) == Approx(sorted.error(0)).epsilon(1e-12));
  CHECK_FALSE(local_slopes({24, 36}, {1.66, 1.4}, {0.003, 0.003}).ok);
  CHECK_THROWS(local_slopes({24, 24, 36}, {1, 1, 1}, {0.1, 0.1, 0.1}));
  CHECK_THROWS(local_slopes({24, 36, 60}, {1, 1, 1}, {0.1, 0, 0.1}));
  CHECK_THROWS(local_slopes({24, 36, 60}, {1, -1, 1}, {0.1, 0.1, 0.1}));
}

TEST_CASE("local slopes: the reported covariance is the spread over noise realizations", "[derivative]") {
  // 4000 realizations: a variance's relative standard error is sqrt(2/4000) = 2.2%; allowed 4 SE.
  const std::vector<double> mu = {24, 36, 60, 90, 120, 150};
  std::vector<double> exact, err;
  for (double m : mu) {
    exact.push_back(corrected_law(3.7, 154, 5, m));
    err.push_back(0.003 * exact.back());
  }
  const LocalSlopeMethod fixed{0, 3};  // a fixed degree: the estimate is then linear in the L*
  const LocalSlopes ref = local_slopes(mu, exact, err, fixed);
  REQUIRE(ref.ok);
  std::mt19937_64 rng(18);
  std::normal_distribution<double> unit(0, 1);
  const int n = 4000;
  std::vector<double> sum(mu.size(), 0), sum2(mu.size(), 0);
  double cross = 0;  // of points 2 and 3 (neighbours: strongly correlated)
  for (int r = 0; r < n; ++r) {
    std::vector<double> y = exact;
    for (std::size_t k = 0; k < y.size(); ++k) y[k] += err[k] * unit(rng);
    const LocalSlopes s = local_slopes(mu, y, err, fixed);
    for (std::size_t k = 0; k < mu.size(); ++k) {
      const double dev = s.slope[k] - ref.slope[k];
      sum[k] += dev;
      sum2[k] += dev * dev;
    }
    cross += (s.slope[2] - ref.slope[2]) * (s.slope[3] - ref.slope[3]);
  }
  for (std::size_t k = 0; k < mu.size(); ++k) {
    INFO("point " << k);
    CHECK(std::abs(sum[k] / n) < 4 * ref.error(static_cast<int>(k)) / std::sqrt(n));  // linear: no bias from noise
    CHECK(sum2[k] / n / ref.covariance[k][k] == Approx(1).margin(4 * std::sqrt(2.0 / n)));
  }
  const double corr = ref.covariance[2][3] / (ref.error(2) * ref.error(3));
  CHECK(std::abs(corr) > 0.2);  // neighbours share points
  CHECK(cross / n / ref.covariance[2][3] == Approx(1).margin(0.15));
}

TEST_CASE("local slopes: the default window and degree, chosen on the research's mass grids", "[derivative]") {
  // Each plan's grid of M/m with L* from the research's law times (1 + c m/M) (c = 5 and 10:
  // chi2/dof of the log law 5 to 100 at these errors, as in docs/REPRODUCTION.md) and the
  // quick profile's errors: L* 0.3%, sigma* 2% (T_eff = sigma*^2 / -slope: 4% from sigma*).
  // A method's error of the slope at a point is sqrt(bias^2 + SE^2) (bias: noise-free
  // estimate - exact); the default has the least worst-case error over every point of every
  // grid and law, or within 10% of the least, among the methods whose bias stays below the
  // standard error of T_eff everywhere (a bias never dominates what is reported).
  struct Grid {
    const char* plan;
    std::vector<double> mu;
  };
  const Grid grids[] = {{"fig8/fig9", {24, 36, 60, 90, 120, 150}},
                        {"fig10", {10, 15, 24, 36, 60, 90, 150, 240}},
                        {"fdt", {20, 40, 80, 160, 320}}};
  const double sigma_part = 2 * 0.02;  // relative error of T_eff from sigma*
  // (window 0: all points)
  const LocalSlopeMethod candidates[] = {{4, 2}, {5, 2}, {0, 2}, {4, 3}, {5, 3},
                                         {6, 3}, {7, 3}, {0, 3}, {6, 4}, {0, 4}};
  const LocalSlopeMethod chosen{};
  double chosen_worst = 0, best_worst = 1e300;
  std::string table;  // shown with -s (docs/OUTPUT.md quotes it)
  for (const LocalSlopeMethod& m : candidates) {
    double worst = 0, worst_bias = 0;
    for (const Grid& g : grids)
      for (double c : {5.0, 10.0})
        for (double B : {130.0, 250.0}) {
          std::vector<double> y, err;
          for (double mu : g.mu) {
            y.push_back(corrected_law(1, B, c, mu));
            err.push_back(0.003 * y.back());
          }
          const LocalSlopes s = local_slopes(g.mu, y, err, m);
          REQUIRE(s.ok);
          for (std::size_t i = 0; i < g.mu.size(); ++i) {
            const double exact = corrected_law_slope(1, B, c, g.mu[i]);
            const double bias = (s.slope[i] - exact) / exact, se = s.error(static_cast<int>(i)) / std::abs(exact);
            worst = std::max(worst, std::hypot(bias, se));
            worst_bias = std::max(worst_bias, std::abs(bias) / std::hypot(se, sigma_part));
          }
        }
    char line[160];
    std::snprintf(line, sizeof line, "window %d degree %d: worst |bias| / SE(T_eff) %.3f, worst slope error %.2f%%\n",
                  m.window, m.degree, worst_bias, 100 * worst);
    table += line;
    const bool unbiased = worst_bias < 1;
    if (unbiased) best_worst = std::min(best_worst, worst);
    if (m.window == chosen.window && m.degree == chosen.degree) {
      CHECK(unbiased);
      chosen_worst = worst;
    }
  }
  INFO(table);
  CHECK(chosen_worst <= 1.1 * best_worst);
}
