// Verdicts on the research's claims, from a number with its statistical and systematic errors.
// A claim says a quantity equals `claimed` to within a margin: what the research's figure
// could show (e.g. a slope of -3/4 "as a guide for the eye" over a decade). The verdict is an
// equivalence test at two total errors (about 95%):
//   holds          the whole interval value +- 2 total lies within claimed +- margin;
//   does not hold  the whole interval lies outside it;
//   undecided      otherwise: the total error it would need is stated, and which term
//                  (statistical or systematic) dominates.
// A verdict never rests on the statistical error alone: total = hypot(statistical, systematic),
// and a systematic error that cannot be estimated (NaN) leaves the verdict undecided.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/engine/named_values.hpp"

namespace vp {

enum class VerdictKind { holds, does_not_hold, undecided };
constexpr std::array<NamedValue<VerdictKind>, 3> kVerdictKeys{{{VerdictKind::holds, "holds"},
                                                               {VerdictKind::does_not_hold, "does_not_hold"},
                                                               {VerdictKind::undecided, "undecided"}}};

constexpr double kVerdictCoverage = 2;  // total errors on each side of the value

struct Verdict {
  VerdictKind kind = VerdictKind::undecided;
  double value = 0, statistical = 0, systematic = 0, total = 0;
  double claimed = 0, margin = 0;
  double needed_total = 0;  // undecided: the total error that would decide it (NaN if none would)
  bool systematic_dominates = false;
};

Verdict judge(double value, double statistical, double systematic, double claimed, double margin);

const char* verdict_key(VerdictKind k);  // "holds", "does_not_hold", "undecided"
// "holds", "does not hold", "undecided at this precision (needs a total error below 0.012;
// the systematic error dominates)".
std::string verdict_text(const Verdict& v);
// {"verdict", "value", "statistical", "systematic", "total", "claimed", "margin",
//  "needed_total", "dominant"} (non-finite numbers as null).
nlohmann::json verdict_json(const Verdict& v);

}  // namespace vp
