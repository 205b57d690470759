// Quantities derived from a plan's points: error propagation of ratios, T_eff and kappa from
// an exact log law and from a law the log law cannot fit (fit-based and model-free side by
// side), the plateau of T_eff/T_P, the power law of kappa, points without errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/engine/format.hpp"
#include "core/research/derived.hpp"

using namespace vp;
using Catch::Matchers::WithinRel;

namespace {

// A point's summary as analyze reads it: the sawtooth wall, v_W^2/g0 = 1600, m v_W^2 = 1600.
PointData point(double mass_ratio, double L, double sigma, double T_P, double L_rel = 1e-4, double sigma_rel = 1e-3) {
  PointData p;
  p.name = "mass_ratio=" + std::to_string(mass_ratio);
  p.dir = "synthetic";
  p.summary["params"] = {{"mass", 1.0},   {"gravity", 1.0},  {"v_wall", 40.0},          {"wall", "sawtooth"},
                         {"alpha", 0.95}, {"alpha_p", 0.99}, {"mass_ratio", mass_ratio}};
  p.summary["piston"]["L"] = {{"value", L}, {"error", L_rel * L}};
  p.summary["piston"]["sigma"] = {{"value", sigma}, {"error", sigma_rel * sigma}};
  p.summary["piston"]["T_P"] = {{"value", T_P}, {"error", 1e-3 * T_P}};
  return p;
}

}  // namespace

TEST_CASE("derived: a ratio carries the relative errors in quadrature", "[derived]") {
  const Value r = ratio({6, 0.3}, {3, 0.4});
  CHECK(r.v == 2);
  CHECK_THAT(r.e, WithinRel(2 * std::hypot(0.05, 0.4 / 3), 1e-12));
}

TEST_CASE("derived: T_eff and kappa from points on an exact log law", "[derived]") {
  // L* = A ln(1 + B/mu) exactly, A = 0.5, B = 400: dL*/dmu = -A B / (mu (mu + B)). With
  // sigma*_Z chosen so that T_eff/T_unit = 0.01 at every mass, the fit must give it back.
  const double A = 0.5, B = 400, unit = 1600;
  std::vector<PointData> points;
  for (double mu : {24.0, 36.0, 60.0, 90.0, 120.0, 150.0}) {
    const double L_star = A * std::log(1 + B / mu), slope = -A * B / (mu * (mu + B));
    const double sigma_star = std::sqrt(0.01 * -slope);
    points.push_back(point(mu, L_star * unit, sigma_star * unit, 0.02 * unit));
  }
  std::vector<const PointData*> group;
  for (const auto& p : points) group.push_back(&p);
  const TeffGroup g = teff_group(group, "alpha = 0.95");
  REQUIRE(g.ok);
  CHECK_THAT(g.fit.params[0], WithinRel(A, 1e-6));
  CHECK_THAT(g.fit.params[1], WithinRel(B, 1e-6));
  for (const auto& t : g.points) {
    INFO("M/m = " << t.mu);
    CHECK_THAT(t.fit.teff.v, WithinRel(0.01, 1e-5));
    CHECK(t.fit.teff.e > 0);
    const double L_star = A * std::log(1 + B / t.mu), slope = -A * B / (t.mu * (t.mu + B));
    CHECK_THAT(t.fit.kappa.v, WithinRel(-slope / L_star, 1e-5));
    // the model-free slope: a local quadratic in ln mu, within a fraction of its error here
    CHECK(std::abs(t.model_free.teff.v - 0.01) < 0.5 * t.model_free.teff.e);
  }
  CHECK(g.warnings.empty());
  // T_eff / T_P = 0.01 / 0.02 at every mass: the plateau is 0.5
  const Value b = plateau(g, 60, SlopeMethod::fit);
  CHECK_THAT(b.v, WithinRel(0.5, 1e-5));
  CHECK(b.e > 0);
  const Value b_free = plateau(g, 60, SlopeMethod::model_free);
  CHECK(std::abs(b_free.v - 0.5) < 0.5 * b_free.e);
}

namespace {

// L* = A ln(1 + B/mu) (1 + c/mu), sigma* such that T_eff* = sigma*^2 / (-dL*/dmu) = teff at
// every mass, T_P* = 2 teff; errors of the quick profile (L* 0.3%, sigma* 1%), noise drawn
// with a fixed seed.
struct Synthetic {
  std::vector<PointData> points;
  std::vector<const PointData*> group;
};
Synthetic corrected_law_points(const std::vector<double>& masses, double c, double teff, unsigned seed) {
  const double A = 3.7, B = 154, unit = 1600;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit_normal(0, 1);
  Synthetic s;
  for (double mu : masses) {
    const double L_star = A * std::log1p(B / mu) * (1 + c / mu);
    const double slope = -A * B / (mu * (mu + B)) * (1 + c / mu) - A * std::log1p(B / mu) * c / (mu * mu);
    const double sigma_star = std::sqrt(teff * -slope);
    const double L_noisy = L_star * (1 + 0.003 * unit_normal(rng));
    const double sigma_noisy = sigma_star * (1 + 0.01 * unit_normal(rng));
    s.points.push_back(point(mu, L_noisy * unit, sigma_noisy * unit, 2 * teff * unit, 0.003, 0.01));
  }
  for (const auto& p : s.points) s.group.push_back(&p);
  return s;
}

bool any_contains(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& l : lines)
    if (l.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("derived: a law the log law cannot fit: model-free T_eff within 2 SE, the fit flagged", "[derived]") {
  // The acceptance: L* = log law x (1 + c m/M), c = 10, at the quick profile's errors.
  const double teff = 0.01;
  const Synthetic s = corrected_law_points({24, 36, 60, 90, 120, 150}, 10, teff, 181);
  const TeffGroup g = teff_group(s.group, "alpha = 0.95");
  REQUIRE(g.ok);
  REQUIRE(g.local.ok);
  INFO(fit_text(g));
  CHECK(g.fit.reduced_chi2() > kPoorFitChi2);
  CHECK(any_contains(g.warnings, "fits poorly"));
  for (const auto& t : g.points) {
    INFO("M/m = " << t.mu << ": model-free " << t.model_free.teff.v << " +- " << t.model_free.teff.e << ", fit "
                  << t.fit.teff.v << " +- " << t.fit.teff.e);
    CHECK(std::abs(t.model_free.teff.v - teff) < 2 * t.model_free.teff.e);
    CHECK(t.model_free.teff.e < 0.1 * teff);  // not vacuous: errors of a few percent
  }
  const Value b = plateau(g, 60, SlopeMethod::model_free);
  CHECK(std::abs(b.v - 0.5) < 2 * b.e);
  // The corrected law, selected for the same data, fits them and agrees with the model-free T_eff.
  const TeffGroup h = teff_group(s.group, "alpha = 0.95", MassLaw::log_corrected);
  REQUIRE(h.ok);
  CHECK(h.fit.reduced_chi2() < kPoorFitChi2);
  CHECK_THAT(h.fit.params[2], WithinRel(10, 0.5));
  for (const auto& t : h.points) CHECK(std::abs(t.fit.teff.v - teff) < 2 * t.fit.teff.e);
}

TEST_CASE("derived: the model-free power law of kappa recovers an exact exponent", "[derived]") {
  // L* = K mu^(-3/4) exactly: kappa = -(1/L*) dL*/dmu = (3/4) / mu, a log-log slope of -1.
  std::vector<PointData> points;
  for (double mu : {10.0, 15.0, 24.0, 36.0, 60.0, 90.0, 150.0, 240.0}) {
    const double L_star = 20 * std::pow(mu, -0.75), slope = -0.75 * L_star / mu;
    points.push_back(point(mu, L_star * 1600, std::sqrt(0.01 * -slope) * 1600, 0.02 * 1600));
  }
  std::vector<const PointData*> group;
  for (const auto& p : points) group.push_back(&p);
  const TeffGroup g = teff_group(group, "power law");
  REQUIRE(g.local.ok);
  const FitResult f = kappa_power_law(g, SlopeMethod::model_free);
  REQUIRE(f.converged);
  CHECK(std::abs(f.params[1] + 1) < 2 * f.error(1));
  CHECK(f.error(1) > 0);
  CHECK(f.error(1) < 0.05);
}

TEST_CASE("derived: points without an error are left out with a warning, never shown as exact", "[derived]") {
  Synthetic s = corrected_law_points({24, 36, 60, 90, 120}, 0, 0.01, 5);
  s.points[2].summary["piston"]["L"]["error"] = nullptr;
  const TeffGroup g = teff_group(s.group, "alpha = 0.95");
  CHECK(g.points.size() == 4);
  CHECK(any_contains(g.warnings, "point " + s.points[2].name + " left out"));
  CHECK(ve({1.0, std::nan("")}).at("error").is_null());
  CHECK(format_value_error(1.5, std::nan("")) == "1.5 ± n/a");
}
