// The method check (core/research/method_check.hpp): on data from the research's own law the
// fitted law comes back unbiased; on data from a law it cannot fit (the research's law times
// 1 + c/mu) the check finds the fit biased and the model-free derivative not, as a direct
// comparison with the generating law says.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/rng.hpp"
#include "core/measure/exact_equilibrium.hpp"
#include "core/research/method_check.hpp"

using namespace vp;

namespace {

constexpr double kUnit = 1600;  // v_W^2/g0 at v_W = 40

// fig10's grid; L* = 3.7 ln(1 + 154/mu) (1 + c/mu) with relative noise `rel` (seeded).
std::vector<PointData> law_points(double c, double rel, std::uint64_t seed) {
  Rng rng(seed, 0);
  std::vector<PointData> points;
  for (double mu : {10.0, 15.0, 24.0, 36.0, 60.0, 90.0, 150.0, 240.0}) {
    const double L_star = 3.7 * std::log1p(154 / mu) * (1 + c / mu);
    PointData p;
    p.name = "mass_ratio=" + std::to_string(mu);
    p.dir = "synthetic";
    p.summary["params"] = {{"mass", 1.0},   {"gravity", 1.0},  {"v_wall", 40.0},  {"wall", "sawtooth"},
                           {"alpha", 0.95}, {"alpha_p", 0.99}, {"mass_ratio", mu}};
    p.summary["piston"]["L"] = {{"value", L_star * (1 + rel * rng.normal()) * kUnit}, {"error", rel * L_star * kUnit}};
    p.summary["piston"]["sigma"] = {{"value", 0.05 * kUnit}, {"error", 0.0005 * kUnit}};
    p.summary["piston"]["T_P"] = {{"value", 0.4 * kUnit}, {"error", 0.004 * kUnit}};
    points.push_back(p);
  }
  return points;
}

MethodBias check(const std::vector<PointData>& points) {
  std::vector<const PointData*> group;
  for (const auto& p : points) group.push_back(&p);
  return check_methods(group, MassLaw::log, LocalSlopeMethod{}, 200, 7);
}

}  // namespace

TEST_CASE("method check: the research's law fits its own data unbiased", "[method_check]") {
  const MethodBias b = check(law_points(0, 0.002, 1));
  REQUIRE(b.done());
  for (const StandInCheck& c : b.checks) {
    INFO(c.law.formula << ": fit bias " << c.kappa_slope.bias[0].v << " +- " << c.kappa_slope.bias[0].e);
    CHECK_FALSE(c.kappa_slope.biased(0));
    CHECK_FALSE(c.kappa_slope.biased(1));
  }
  CHECK_THAT(resting_text(b, &StandInCheck::kappa_slope), Catch::Matchers::StartsWith("either derivative"));
}

TEST_CASE("method check: on a law the fit misses, the fit is found biased and the model-free not", "[method_check]") {
  // c = 10: the log law's chi2/dof is about 100 at 0.2% errors (docs/REPRODUCTION.md's case).
  const std::vector<PointData> points = law_points(10, 0.002, 2);
  const MethodBias b = check(points);
  REQUIRE(b.done());
  // the fit's actual error on these data: its slope against the generating law's (equal weights)
  std::vector<const PointData*> group;
  for (const auto& p : points) group.push_back(&p);
  const TeffGroup g = teff_group(group, "c = 10");
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (const TeffPoint& t : g.points) {
    const double B = 154, c = 10, mu = t.mu, L = 3.7 * std::log1p(B / mu) * (1 + c / mu);
    const double dL = -3.7 * B / (mu * (mu + B)) * (1 + c / mu) - 3.7 * std::log1p(B / mu) * c / (mu * mu);
    const double x = std::log(mu), y = std::log(-dL / L);
    sx += x, sy += y, sxx += x * x, sxy += x * y, n += 1;
  }
  const double truth = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double fit_error = kappa_power_law(g, SlopeMethod::fit).params[1] - truth;
  const auto json = method_check_json(b);
  CHECK(json["stand_ins"].size() == b.checks.size());
  for (const StandInCheck& c : b.checks) {
    INFO(c.law.formula << ": fit " << c.kappa_slope.bias[0].v << ", model-free " << c.kappa_slope.bias[1].v
                       << " (spread " << c.kappa_slope.spread[1] << ")");
    CHECK(c.kappa_slope.biased(0));
    CHECK_FALSE(c.kappa_slope.biased(1));
    // and the bias found is the fit's actual error here, to within 3 of the stand-in's
    // uncertainties (the yardstick: the stand-in is fitted to these noisy data). Measured over
    // seeds 1-12 of law_points and the stand-ins that fit: (found - actual) / yardstick has an
    // rms of 0.94 and a largest value of 2.3, so a tolerance of one yardstick (as first
    // written) failed a third of the seeds; this seed's draws give 1.12.
    INFO("the fit's actual error " << fit_error);
    CHECK(std::fabs(c.kappa_slope.bias[0].v - fit_error) < 3 * c.kappa_slope.yardstick());
  }
  CHECK_THAT(method_check_text(b), Catch::Matchers::Contains("(fit, biased"));
  // T_eff/T_P's trend: sigma* and T_P are the same at every mass here, so T_eff goes as
  // 1/slope, and the fit's wrong slopes tilt it; the model-free one much less (its local
  // cubics truncate this strongly curved law a little: -0.002 against the fit's -0.012)
  for (const StandInCheck& c : b.checks) {
    INFO(c.law.formula << ": trend bias fit " << c.trend.bias[0].v << ", model-free " << c.trend.bias[1].v);
    CHECK(c.trend.biased(0));
    CHECK(std::fabs(c.trend.bias[0].v) > 3 * std::fabs(c.trend.bias[1].v));
  }
  CHECK(json["stand_ins"][0].contains("trend_bias"));
  CHECK_THAT(resting_text(b, &StandInCheck::trend), Catch::Matchers::StartsWith("the model-free derivative"));
  CHECK_THAT(resting_text(b, &StandInCheck::kappa_slope),
             Catch::Matchers::StartsWith("the model-free derivative, much the less biased"));
}

namespace {

// The equilibrium plan's column (thermal wall, N = 420, W = 70, T_w = 1000): L* from the exact
// law plus the disks' excluded length times `excess`, times `scale`, with relative noise 5e-4.
std::vector<PointData> equilibrium_points(double excess, double scale, std::uint64_t seed) {
  Rng rng(seed, 0);
  const double excluded = (1 + 420 * 3.141592653589793 / 2 / 70) / 1000;
  std::vector<PointData> points;
  for (double mu : {14.0, 20.0, 28.0, 40.0, 57.0, 80.0, 113.0, 160.0, 226.0, 320.0}) {
    const double L_star = scale * (exact::polygamma(0, 421 + mu) - exact::polygamma(0, mu) + excess * excluded);
    PointData p;
    p.name = "mass_ratio=" + std::to_string(mu);
    p.dir = "synthetic";
    p.summary["params"] = {{"mass", 1.0},       {"gravity", 1.0}, {"wall_temperature", 1000.0},
                           {"wall", "thermal"}, {"alpha", 1.0},   {"alpha_p", 1.0},
                           {"mass_ratio", mu},  {"n", 420},       {"width", 70.0},
                           {"diameter", 1.0},   {"v_wall", 40.0}};
    p.summary["piston"]["L"] = {{"value", L_star * (1 + 5e-4 * rng.normal()) * 1000}, {"error", 5e-4 * L_star * 1000}};
    p.summary["piston"]["sigma"] = {{"value", 0.3 * 1000}, {"error", 0.001 * 1000}};
    p.summary["piston"]["T_P"] = {{"value", 1000.0}, {"error", 3.0}};
    points.push_back(p);
  }
  return points;
}

}  // namespace

TEST_CASE("method check: in equilibrium the exact law stands in, and a column off it does not fit it",
          "[method_check]") {
  const MethodBias on_law = check(equilibrium_points(1, 1, 3));
  REQUIRE(on_law.done());
  const StandInCheck& exact_law = on_law.checks.front();
  CHECK_THAT(exact_law.law.formula, Catch::Matchers::Contains("exact equilibrium law, N = 420"));
  CHECK_THAT(exact_law.law.formula, Catch::Matchers::Contains("(first order in density: 0.01042)"));
  // the truth's slope, so both methods' biases are measured against the law itself
  for (double mu : {14.0, 57.0, 320.0})
    CHECK_THAT(exact_law.law.slope(mu),
               Catch::Matchers::WithinRel(exact::polygamma(1, 421 + mu) - exact::polygamma(1, mu), 1e-12));
  // the model-free derivative is unbiased on the exact law well inside the grid
  for (std::size_t i = 2; i + 2 < on_law.mu.size(); ++i) CHECK(std::fabs(exact_law.slope_bias[i][1].v) < 0.003);

  // 2% more length at every mass (a wrong temperature scale): the exact law no longer fits
  const MethodBias off_law = check(equilibrium_points(1, 1.02, 3));
  CHECK_THAT(off_law.not_fitting.front(), Catch::Matchers::StartsWith("L* = c + psi(N + 1 + M/m) - psi(M/m)"));
  // not in equilibrium: no exact law is tried
  std::vector<PointData> driven = equilibrium_points(1, 1, 3);
  for (PointData& p : driven) p.summary["params"]["wall"] = "sawtooth";
  const MethodBias b = check(driven);
  for (const StandInCheck& c : b.checks) CHECK_THAT(c.law.formula, !Catch::Matchers::Contains("equilibrium"));
  for (const std::string& n : b.not_fitting) CHECK_THAT(n, !Catch::Matchers::Contains("equilibrium"));
}
