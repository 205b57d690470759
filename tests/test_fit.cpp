// Fits: recovery of known parameters, covariance against its definition, and the bias of
// the effective temperature the log-law fit gives on exact equilibrium data.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/rng.hpp"
#include "core/measure/exact_equilibrium.hpp"
#include "core/research/fit.hpp"

using namespace vp;

TEST_CASE("log-law fit recovers A and B from exact values", "[fit]") {
  const std::vector<double> mu = {10, 20, 40, 80, 160};
  std::vector<double> y, e;
  for (double m : mu) {
    y.push_back(1.7 * std::log1p(250.0 / m));
    e.push_back(0.01 * y.back());
  }
  const FitResult f = fit_log_law(mu, y, e);
  REQUIRE(f.converged);
  CHECK(f.params[0] == Approx(1.7).epsilon(1e-8));
  CHECK(f.params[1] == Approx(250).epsilon(1e-8));
  CHECK(f.chi2 < 1e-12);
  CHECK(f.dof == 3);
  // errors scale with the data errors
  for (auto& x : e) x *= 2;
  const FitResult g = fit_log_law(mu, y, e);
  CHECK(g.error(0) == Approx(2 * f.error(0)).epsilon(1e-6));
  CHECK(g.error(1) == Approx(2 * f.error(1)).epsilon(1e-6));
}

TEST_CASE("log-law fit: covariance equals the scatter of fits to noisy data", "[fit]") {
  const std::vector<double> mu = {10, 20, 40, 80, 160};
  std::vector<double> truth, e;
  for (double m : mu) {
    truth.push_back(1.7 * std::log1p(250.0 / m));
    e.push_back(0.02 * truth.back());
  }
  vp::Rng rng(7, 0);
  const int trials = 2000;
  double sa = 0, sa2 = 0, chi2 = 0;
  FitResult first;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> y(mu.size());
    for (std::size_t k = 0; k < mu.size(); ++k) y[k] = truth[k] + e[k] * rng.normal();
    const FitResult f = fit_log_law(mu, y, e);
    if (t == 0) first = f;
    sa += f.params[0];
    sa2 += f.params[0] * f.params[0];
    chi2 += f.chi2;
  }
  const double sd = std::sqrt(sa2 / trials - (sa / trials) * (sa / trials));
  // the standard deviation of a standard deviation from 2000 trials is ~1.6%: allow 5 of them
  CHECK(sd == Approx(first.error(0)).epsilon(0.08));
  CHECK(chi2 / trials == Approx(3.0).epsilon(0.1));  // mean chi2 = dof; SE of the mean 2.4/sqrt(2000)/3 ~ 2%
}

TEST_CASE("any model's fit: exact parameters recovered, and the log law as a model fits as its own fit", "[fit]") {
  // y = a exp(-b x) + c from a start far off, exact data: the parameters to 1e-6
  const Model decay = [](const std::vector<double>& p, double x) { return p[0] * std::exp(-p[1] * x) + p[2]; };
  const std::vector<double> x = {0, 0.5, 1, 1.5, 2, 3, 4, 6};
  std::vector<double> y, e;
  for (double t : x) {
    y.push_back(2.5 * std::exp(-0.8 * t) + 0.3);
    e.push_back(0.01);
  }
  const FitResult exact = fit_model(decay, {1, 0.3, 0}, x, y, e);
  REQUIRE(exact.converged);
  CHECK(exact.params[0] == Approx(2.5).epsilon(1e-6));
  CHECK(exact.params[1] == Approx(0.8).epsilon(1e-6));
  CHECK(exact.params[2] == Approx(0.3).epsilon(1e-6));
  CHECK(exact.dof == 5);
  // the log law as a model: the same parameters and covariance as its own fit
  const std::vector<double> mu = {10, 20, 40, 80, 160};
  std::vector<double> ly, le;
  vp::Rng rng(11, 0);
  for (double m : mu) {
    le.push_back(0.02 * 1.7 * std::log1p(250.0 / m));
    ly.push_back(1.7 * std::log1p(250.0 / m) + le.back() * rng.normal());
  }
  const Model log_law_model = [](const std::vector<double>& p, double m) { return p[0] * std::log1p(p[1] / m); };
  const FitResult own = fit_log_law(mu, ly, le), general = fit_model(log_law_model, {1, 100}, mu, ly, le);
  REQUIRE(own.converged);
  REQUIRE(general.converged);
  CHECK(general.chi2 == Approx(own.chi2).epsilon(1e-6));
  CHECK(general.params[1] == Approx(own.params[1]).epsilon(1e-5));
  CHECK(general.error(0) == Approx(own.error(0)).epsilon(1e-4));
  CHECK(general.error(1) == Approx(own.error(1)).epsilon(1e-4));
  // too few points for the parameters: no fit
  CHECK_FALSE(fit_model(decay, {1, 1, 1}, {0, 1}, {1, 2}, {1, 1}).converged);
}

TEST_CASE("effective temperature from the log-law fit on exact equilibrium data", "[fit]") {
  // Point particles in equilibrium: L and sigma_Z^2 exact (digamma/trigamma). T_eff from the
  // fitted slope must be T_w up to the fit form's bias, which this test bounds: the law
  // ln(1 + B m/M) is the large-M/m form of psi(N+1+M/m) - psi(M/m), and over M/m = 10..160
  // the fit is 3.3% high at M/m = 10; over 20..320 (the equilibrium plan's range) it is
  // 1.5% high at 20 and within 0.5% elsewhere.
  const int n = 420;
  const std::vector<double> mu = {20, 40, 80, 160, 320};
  std::vector<double> L, e;
  for (double m : mu) {
    L.push_back(exact::equilibrium_points(n, m, 1.0, 1.0, 1.0).L);
    e.push_back(0.003 * L.back());
  }
  const FitResult f = fit_log_law(mu, L, e);
  REQUIRE(f.converged);
  for (std::size_t k = 0; k < mu.size(); ++k) {
    const double sigma = exact::equilibrium_points(n, mu[k], 1.0, 1.0, 1.0).sigma;
    const double teff = sigma * sigma / -log_law_slope(f, mu[k])[0];
    INFO("M/m = " << mu[k] << ": T_eff/T_w = " << teff);
    CHECK(std::abs(teff - 1) < (mu[k] > 20 ? 0.005 : 0.02));
  }
}

TEST_CASE("straight-line fit and weighted mean", "[fit]") {
  const FitResult f = fit_line({0, 1, 2, 3}, {1, 3, 5, 7}, {1, 1, 1, 1});
  CHECK(f.params[0] == Approx(1));
  CHECK(f.params[1] == Approx(2));
  // textbook errors for unit weights: var(b) = 1/Sxx = 1/5, var(a) = sum x^2/(n Sxx) = 14/20
  CHECK(f.error(1) == Approx(std::sqrt(0.2)));
  CHECK(f.error(0) == Approx(std::sqrt(0.7)));
  const auto m = weighted_mean({1, 3}, {1, 1});
  CHECK(m[0] == Approx(2));
  CHECK(m[1] == Approx(std::sqrt(0.5)));
  CHECK(m[2] == Approx(2));
  CHECK_THROWS(fit_line({1}, {1}, {1}));
  CHECK_THROWS(fit_line({1, 2}, {1, 2}, {1, 0}));
}
