// core/research/verdict.hpp: the three verdicts of an equivalence test at two total errors.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/research/verdict.hpp"

using namespace vp;

TEST_CASE("verdict: holds, does not hold, undecided, on the total error", "[verdict]") {
  // claim -0.75 within 0.05
  CHECK(judge(-0.74, 0.006, 0.008, -0.75, 0.05).kind == VerdictKind::holds);          // 0.01 + 2 * 0.01 < 0.05
  CHECK(judge(-0.66, 0.006, 0.008, -0.75, 0.05).kind == VerdictKind::does_not_hold);  // 0.09 - 0.02 > 0.05
  // the statistical error alone would decide; the systematic one does not let it
  const Verdict v = judge(-0.66, 0.006, 0.03, -0.75, 0.05);
  CHECK(judge(-0.66, 0.006, 0, -0.75, 0.05).kind == VerdictKind::does_not_hold);
  CHECK(v.kind == VerdictKind::undecided);
  CHECK(v.systematic_dominates);
  CHECK(v.total == Approx(std::hypot(0.006, 0.03)));
  CHECK(v.needed_total == Approx(0.02));  // (0.09 - 0.05) / 2
  CHECK(verdict_text(v) ==
        "undecided at this precision (needs a total error below 0.02; the systematic error dominates)");
  // statistical error dominating, inside the margin
  const Verdict w = judge(-0.76, 0.03, 0.001, -0.75, 0.05);
  CHECK(w.kind == VerdictKind::undecided);
  CHECK_FALSE(w.systematic_dominates);
  CHECK(w.needed_total == Approx(0.02));
}

TEST_CASE("verdict: an error that cannot be estimated never decides", "[verdict]") {
  const double nan = std::nan("");
  CHECK(judge(-0.75, 0.001, nan, -0.75, 0.05).kind == VerdictKind::undecided);
  CHECK(judge(-0.75, nan, 0.001, -0.75, 0.05).kind == VerdictKind::undecided);
  CHECK(judge(nan, 0.001, 0.001, -0.75, 0.05).kind == VerdictKind::undecided);
  CHECK(verdict_text(judge(-0.75, 0.001, nan, -0.75, 0.05)) == "undecided (the systematic error cannot be estimated)");
  const nlohmann::json j = verdict_json(judge(-0.75, 0.001, nan, -0.75, 0.05));
  CHECK(j["verdict"] == "undecided");
  CHECK(j["systematic"].is_null());
  CHECK(j["total"].is_null());
}
