// Quantities derived from a plan's points: error propagation of ratios, T_eff and kappa from
// an exact log law, and the plateau of T_eff/T_P.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/research/derived.hpp"

using namespace vp;
using Catch::Matchers::WithinRel;

namespace {

// A point's summary as analyze reads it: the sawtooth wall, v_W^2/g0 = 1600, m v_W^2 = 1600.
PointData point(double mass_ratio, double L, double sigma, double T_P) {
  PointData p;
  p.name = "mass_ratio=" + std::to_string(mass_ratio);
  p.dir = "synthetic";
  p.summary["params"] = {{"mass", 1.0},   {"gravity", 1.0},  {"v_wall", 40.0},          {"wall", "sawtooth"},
                         {"alpha", 0.95}, {"alpha_p", 0.99}, {"mass_ratio", mass_ratio}};
  p.summary["piston"]["L"] = {{"value", L}, {"error", 1e-4 * L}};
  p.summary["piston"]["sigma"] = {{"value", sigma}, {"error", 1e-3 * sigma}};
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
    CHECK_THAT(t.teff.v, WithinRel(0.01, 1e-5));
    CHECK(t.teff.e > 0);
    const double L_star = A * std::log(1 + B / t.mu), slope = -A * B / (t.mu * (t.mu + B));
    CHECK_THAT(t.kappa.v, WithinRel(-slope / L_star, 1e-5));
  }
  // T_eff / T_P = 0.01 / 0.02 at every mass: the plateau is 0.5
  const Value b = plateau(g, 60);
  CHECK_THAT(b.v, WithinRel(0.5, 1e-5));
  CHECK(b.e > 0);
}
