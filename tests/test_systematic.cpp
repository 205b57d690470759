// The systematic errors of the derived quantities (core/research/systematic.hpp): the noise
// variance of an estimator difference is the one the local fits' stored weights give, and the
// bound is never 0 where an alternative exists, even where every estimator agrees exactly.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/research/systematic.hpp"

using namespace vp;
using Catch::Matchers::WithinRel;

namespace {

// Nine points of the sawtooth wall (v_W^2/g0 = 1600) with L* = exp(ln_L(ln mu)), L* to 0.1%,
// sigma* chosen for T_eff* near 0.01, noise on L* drawn with `seed` (none for seed 0).
template <class LnL>
std::vector<PointData> points_on(LnL ln_L, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 1);
  std::vector<PointData> points;
  for (double mu : {10.0, 15.0, 24.0, 36.0, 60.0, 90.0, 150.0, 240.0, 400.0}) {
    const double L_star = std::exp(ln_L(std::log(mu))), L_error = 1e-3 * L_star;
    const double L = (L_star + (seed ? L_error * noise(rng) : 0.0)) * 1600;
    PointData p;
    p.name = "mass_ratio=" + std::to_string(mu);
    p.dir = "synthetic";
    p.summary["params"] = {{"mass", 1.0},   {"gravity", 1.0},  {"v_wall", 40.0},  {"wall", "sawtooth"},
                           {"alpha", 0.95}, {"alpha_p", 0.99}, {"mass_ratio", mu}};
    p.summary["piston"]["L"] = {{"value", L}, {"error", L_error * 1600}};
    p.summary["piston"]["sigma"] = {{"value", 0.01 * L}, {"error", 1e-5 * L}};
    p.summary["piston"]["T_P"] = {{"value", 20.0}, {"error", 0.02}};
    points.push_back(p);
  }
  return points;
}

TeffAnalysis analysis_of(const std::vector<PointData>& points) {
  std::vector<const PointData*> group;
  for (const PointData& p : points) group.push_back(&p);
  return teff_analysis(group, "alpha = 0.95", MassLaw::log, {});
}

GroupQuantity slope_at(std::size_t i) {
  return [i](const TeffGroup& g, SlopeMethod m) { return g.points[i].by(m).slope; };
}

}  // namespace

TEST_CASE("systematic: a difference's noise variance is the local fits' stored weights'", "[systematic]") {
  // The research's law with a correction, noise drawn: every local fit is a linear map of the
  // L* at fixed fit weights (weight[i][j] = d slope_i / d L*_j), so var(slope_a - slope_b) at
  // point i is sum_j (w_a[i][j] - w_b[i][j])^2 e_j^2 to first order. The input shifts give the
  // full first-order map, in which the fits' own weights 1/(e/L*)^2 move with L* too (a term
  // proportional to the fits' residuals); the rule it replaces, |e_a^2 - e_b^2|, is off by
  // factors.
  const TeffAnalysis a = analysis_of(
      points_on([](double x) { return std::log(0.5 * std::log(1 + 400 / std::exp(x)) * (1 + 5 / std::exp(x))); }, 7));
  REQUIRE(a.main.local.ok);
  REQUIRE(a.local.size() == 3);
  for (std::size_t i = 0; i < a.main.points.size(); ++i) {
    const std::vector<Difference> diffs = differences(a, SlopeMethod::model_free, slope_at(i));
    REQUIRE(diffs.size() >= a.local.size());
    for (std::size_t k = 0; k < a.local.size(); ++k) {
      double expected = 0;
      for (std::size_t j = 0; j < a.main.points.size(); ++j)
        expected +=
            std::pow((a.main.local.weight[i][j] - a.local[k].local.weight[i][j]) * a.main.points[j].L_star.e, 2);
      // The term the weights leave out scales with each fit's own sensitivity, not with their
      // difference: within 0.5% of the two slopes' variances.
      const double own =
          std::pow(a.main.points[i].model_free.slope.e, 2) + std::pow(a.local[k].points[i].model_free.slope.e, 2);
      INFO("point " << i << ", alternative " << k << ": " << diffs[k].variance << " against " << expected);
      CHECK(std::abs(diffs[k].variance - expected) <= 0.005 * own);
      CHECK(diffs[k].variance > 0);
    }
  }
}

TEST_CASE("systematic: where every alternative agrees exactly, the bound is the difference's noise, not 0",
          "[systematic]") {
  // ln L* quadratic in ln mu, no noise: every local polynomial of degree 2 or more reproduces
  // it, so each difference d is 0 to rounding; the old rule (d^2 minus a noise term, floored
  // at 0) printed "± 0 (sys)" here. The bound is sqrt(d^2 + var(d)) = the largest noise.
  const TeffAnalysis a = analysis_of(points_on([](double x) { return 0.5 - 0.6 * x + 0.02 * x * x; }, 0));
  REQUIRE(a.main.local.ok);
  for (std::size_t i = 0; i < a.main.points.size(); ++i) {
    const Value v = with_systematic(a, SlopeMethod::model_free, slope_at(i));
    double largest_noise = 0;
    for (const Difference& x : differences(a, SlopeMethod::model_free, slope_at(i))) {
      CHECK(std::abs(x.d) < 1e-6 * std::sqrt(x.variance) + 1e-12);
      largest_noise = std::max(largest_noise, std::sqrt(x.variance));
    }
    INFO("point " << i);
    CHECK(v.s > 0);
    CHECK_THAT(v.s, WithinRel(largest_noise, 1e-6));
    CHECK(v.s < 3 * v.e);  // (neighbouring fits share most of their data)
  }
}

TEST_CASE("systematic: unknown, not 0, where no alternative gives a number", "[systematic]") {
  CHECK(std::isnan(bounded_difference(std::nan(""), 1)));
  CHECK(std::isnan(bounded_difference(0.1, std::nan(""))));
  CHECK(bounded_difference(0, 0.04) == 0.2);
  const TeffAnalysis a = analysis_of(points_on([](double x) { return 0.5 - 0.6 * x; }, 3));
  // a quantity only the main group's method gives: no alternative has a number
  const GroupQuantity only_main = [&a](const TeffGroup& g, SlopeMethod) {
    return &g == &a.main ? Value{1, 0.1} : Value{std::nan(""), std::nan("")};
  };
  CHECK(std::isnan(with_systematic(a, SlopeMethod::model_free, only_main).s));
}

TEST_CASE("systematic: the excluded volume's length in a point's scaled units, unknown without the disks",
          "[systematic]") {
  std::vector<PointData> points = points_on([](double x) { return 0.5 - 0.6 * x; }, 0);
  PointData& p = points.front();
  p.summary["params"]["n"] = 420;
  p.summary["params"]["width"] = 70;
  p.summary["params"]["diameter"] = 1.0;
  // d + N pi d^2 / (2 W) = 1 + 420 pi / 140, over the unit length v_W^2 / g0 = 1600
  CHECK_THAT(excluded_length_star(p), WithinRel((1 + 420 * 3.14159265358979323846 / 140) / 1600, 1e-12));
  CHECK(std::isnan(excluded_length_star(points.back())));  // (no n, width, diameter)
  // with every point's disks given, the analysis carries the line: a shift of every L* moves
  // the slopes, so the systematic error is at least the difference it makes
  for (PointData& q : points) {
    q.summary["params"]["n"] = 420;
    q.summary["params"]["width"] = 70;
    q.summary["params"]["diameter"] = 1.0;
  }
  const TeffAnalysis a = analysis_of(points);
  REQUIRE_FALSE(a.ideal.points.empty());
  const std::vector<Difference> diffs = differences(a, SlopeMethod::model_free, slope_at(4));
  REQUIRE(!diffs.empty());
  CHECK(diffs.back().variance == 0);
  CHECK(diffs.back().physical);
  // another bias than the derivative's: added to the largest of the derivative's lines
  double derivative = 0;
  for (std::size_t i = 0; i + 1 < diffs.size(); ++i) derivative = std::max(derivative, diffs[i].bound());
  CHECK_THAT(with_systematic(a, SlopeMethod::model_free, slope_at(4)).s,
             WithinRel(derivative + std::fabs(diffs.back().d), 1e-12));
}

TEST_CASE("systematic: the derivative's lines give their largest, each physical line adds to it", "[systematic]") {
  const Difference fits{0.03, 0.0, "local fits"}, law{-0.04, 0.0009, "the fitted law"};  // bound 0.05
  const Difference volume = excluded_volume_line(-0.02), unknown{std::nan(""), 0.0, "a stand-in"};
  CHECK_THAT(systematic_of({fits, law}), WithinRel(0.05, 1e-12));
  CHECK_THAT(systematic_of({fits, law, volume}), WithinRel(0.07, 1e-12));
  CHECK_THAT(systematic_of({fits, unknown}), WithinRel(0.03, 1e-12));  // (a line with no number adds nothing)
  CHECK_THAT(systematic_of({volume}), WithinRel(0.02, 1e-12));
  CHECK(std::isnan(systematic_of({})));
  CHECK(std::isnan(systematic_of({unknown})));
}
