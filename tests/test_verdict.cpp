// Tests of the research's claims as stated (core/research/verdict.hpp): a value within 1.96
// total errors of the claimed one holds, outside it is excluded, with an unknown systematic
// error undecided; a form's chi-square by its p-value, exact against known quantiles.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/research/fit.hpp"
#include "core/research/verdict.hpp"

using namespace vp;

TEST_CASE("verdict: a value is tested against the claimed one on its total error, no margin", "[verdict]") {
  const Verdict near = test_value(-0.74, 0.006, 0.008, -0.75);  // 0.01 from it, total 0.01
  CHECK(near.kind == VerdictKind::holds);
  CHECK(near.distance == Approx(1.0));
  CHECK(verdict_text(near) == "holds (1 total errors from -0.75)");
  const Verdict far = test_value(-0.66, 0.006, 0.008, -0.75);  // 9 total errors
  CHECK(far.kind == VerdictKind::does_not_hold);
  CHECK(verdict_text(far) == "excluded at 95% (9 total errors from -0.75)");
  // the systematic error decides: on the statistical error alone this would be excluded
  CHECK(test_value(-0.70, 0.006, 0.03, -0.75).kind == VerdictKind::holds);
  CHECK(test_value(-0.70, 0.006, 0, -0.75).kind == VerdictKind::does_not_hold);
  // just inside and just outside 1.96
  CHECK(test_value(1.959, 1, 0, 0).kind == VerdictKind::holds);
  CHECK(test_value(1.961, 1, 0, 0).kind == VerdictKind::does_not_hold);
}

TEST_CASE("verdict: undecided where the total error or the value is unknown, never on the statistics alone",
          "[verdict]") {
  const double nan = std::nan("");
  CHECK(test_value(-0.75, 0.001, nan, -0.75).kind == VerdictKind::undecided);
  CHECK(test_value(-0.75, nan, 0.001, -0.75).kind == VerdictKind::undecided);
  CHECK(test_value(nan, 0.001, 0.001, -0.75).kind == VerdictKind::undecided);
  CHECK(verdict_text(test_value(-0.75, 0.001, nan, -0.75)) == "undecided (the systematic error cannot be estimated)");
  const nlohmann::json j = verdict_json(test_value(-0.75, 0.001, nan, -0.75));
  CHECK(j["verdict"] == "undecided");
  CHECK(j["systematic"].is_null());
  CHECK(j["total"].is_null());
  CHECK(j["distance_total"].is_null());
}

TEST_CASE("verdict: a form's chi-square by its exact p-value", "[verdict]") {
  CHECK(chi2_p_value(3.841458820694124, 1) == Approx(0.05).epsilon(1e-9));  // the 95% quantiles
  CHECK(chi2_p_value(18.307038053275146, 10) == Approx(0.05).epsilon(1e-9));
  CHECK(chi2_p_value(4, 2) == Approx(std::exp(-2.0)).epsilon(1e-12));  // two dof: exactly exp(-chi2/2)
  CHECK(chi2_p_value(0, 3) == 1);
  CHECK(std::isnan(chi2_p_value(1, 0)));
  CHECK(std::isnan(chi2_p_value(std::nan(""), 3)));
  const Verdict fits = test_form(4.1, 5);
  CHECK(fits.kind == VerdictKind::holds);
  CHECK(verdict_text(fits) == "holds (chi2 4.1 over 5, p = 0.54)");
  const Verdict misfit = test_form(641, 6);
  CHECK(misfit.kind == VerdictKind::does_not_hold);
  CHECK(misfit.p < 1e-100);
  CHECK(verdict_text(misfit).rfind("excluded at 95% (chi2 641 over 6, p = ", 0) == 0);
  const nlohmann::json j = verdict_json(misfit);
  CHECK(j["verdict"] == "does_not_hold");
  CHECK(j["dof"] == 6);
  CHECK(test_form(std::nan(""), 0).kind == VerdictKind::undecided);
}
