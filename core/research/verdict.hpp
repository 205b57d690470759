// Tests of the research's claims as it stated them, from numbers with their statistical and
// systematic errors. A sharp claim is tested as stated, with no margin of the program's own:
//   a value:  the quantity equals `claimed` exactly (an exponent of -3/4, a slope of 0, a
//             curvature of 0, T_eff = T_w): `holds` if claimed lies within 1.96 total
//             errors of the value (95%), `does_not_hold` (the data exclude it) otherwise;
//   a form:   numbers follow a form (a constant, a line, a power law): the chi-square of the
//             form's residuals with their covariance, `does_not_hold` if p < 0.05.
// `undecided` where the total error cannot be estimated (a systematic error that is NaN) or
// there is no number. Where the research's words are qualitative, no verdict is given: the
// number and how it moves with the choices are the result (core/research/claims.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/engine/named_values.hpp"

namespace vp {

enum class VerdictKind { holds, does_not_hold, undecided };
constexpr std::array<NamedValue<VerdictKind>, 3> kVerdictKeys{{{VerdictKind::holds, "holds"},
                                                               {VerdictKind::does_not_hold, "does_not_hold"},
                                                               {VerdictKind::undecided, "undecided"}}};

constexpr double kExclusionLevel = 0.95;           // of every test below
constexpr double kExclusionZ = 1.959963984540054;  // the two-sided 95% point of a Gaussian

struct Verdict {
  VerdictKind kind = VerdictKind::undecided;
  // a value's test
  double value = 0, statistical = 0, systematic = 0, total = 0, claimed = 0;
  double distance = 0;  // (value - claimed) / total
  // a form's test
  bool form = false;
  double chi2 = std::nan(""), p = std::nan("");
  int dof = 0;
};

// The quantity equals `claimed`: see above.
Verdict test_value(double value, double statistical, double systematic, double claimed);
// Residuals' chi-square over `dof` degrees of freedom follow the form: see above.
Verdict test_form(double chi2, int dof);

const char* verdict_key(VerdictKind k);  // "holds", "does_not_hold", "undecided"
// "holds (0.8 total errors from -0.75)", "excluded at 95% (7.1 total errors from -0.75)",
// "holds (chi2 4.1 over 5, p = 0.53)", "excluded at 95% (chi2 641 over 6, p = 1.2e-135)",
// "undecided (the systematic error cannot be estimated)".
std::string verdict_text(const Verdict& v);
// A value's: {"verdict", "value", "statistical", "systematic", "total", "claimed",
// "distance_total"}; a form's: {"verdict", "chi2", "dof", "p"} (non-finite numbers as null).
nlohmann::json verdict_json(const Verdict& v);

}  // namespace vp
