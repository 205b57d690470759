#include "core/research/verdict.hpp"

#include <cmath>
#include <limits>

#include "core/engine/format.hpp"

namespace vp {

Verdict judge(double value, double statistical, double systematic, double claimed, double margin) {
  Verdict v;
  v.value = value;
  v.statistical = statistical;
  v.systematic = systematic;
  v.claimed = claimed;
  v.margin = margin;
  v.total = std::hypot(statistical, systematic);  // NaN if either is
  v.systematic_dominates = systematic > statistical;
  v.needed_total = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(value) || !std::isfinite(v.total)) return v;
  const double distance = std::fabs(value - claimed), reach = kVerdictCoverage * v.total;
  if (distance + reach < margin)
    v.kind = VerdictKind::holds;
  else if (distance - reach > margin)
    v.kind = VerdictKind::does_not_hold;
  else if (distance != margin)  // (exactly on the margin no precision decides)
    v.needed_total = std::fabs(margin - distance) / kVerdictCoverage;
  return v;
}

const char* verdict_key(VerdictKind k) {
  return name_of(kVerdictKeys, k);
}

std::string verdict_text(const Verdict& v) {
  switch (v.kind) {
    case VerdictKind::holds:
      return "holds";
    case VerdictKind::does_not_hold:
      return "does not hold";
    default:
      break;
  }
  if (!std::isfinite(v.value)) return "undecided (no value)";
  if (!std::isfinite(v.total)) return "undecided (the systematic error cannot be estimated)";
  std::string s = "undecided at this precision (";
  s += std::isfinite(v.needed_total) ? "needs a total error below " + format_number(v.needed_total, 2) + "; "
                                     : std::string("on the margin; ");
  return s + (v.systematic_dominates ? "the systematic error dominates)" : "the statistical error dominates)");
}

nlohmann::json verdict_json(const Verdict& v) {
  const auto number = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"verdict", verdict_key(v.kind)},
          {"value", number(v.value)},
          {"statistical", number(v.statistical)},
          {"systematic", number(v.systematic)},
          {"total", number(v.total)},
          {"claimed", v.claimed},
          {"margin", v.margin},
          {"needed_total", number(v.needed_total)},
          {"dominant", v.systematic_dominates ? "systematic" : "statistical"}};
}

}  // namespace vp
