// The method check (core/research/method_check.hpp): on data from the research's own law the
// fitted law comes back unbiased; on data from a law it cannot fit (the research's law times
// 1 + c/mu) the check finds the fit biased and the model-free derivative not, as a direct
// comparison with the generating law says.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/rng.hpp"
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
    // and the bias found is the fit's actual error here, to within the stand-in's uncertainty
    INFO("the fit's actual error " << fit_error);
    CHECK(std::fabs(c.kappa_slope.bias[0].v - fit_error) < c.kappa_slope.yardstick());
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
