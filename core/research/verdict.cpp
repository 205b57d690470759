#include "core/research/verdict.hpp"

#include <cmath>
#include <limits>

#include "core/engine/format.hpp"
#include "core/research/fit.hpp"

namespace vp {

namespace {
nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
}  // namespace

Verdict test_value(double value, double statistical, double systematic, double claimed) {
  Verdict v;
  v.value = value;
  v.statistical = statistical;
  v.systematic = systematic;
  v.claimed = claimed;
  v.total = std::hypot(statistical, systematic);  // NaN if either is
  v.distance = (value - claimed) / v.total;
  if (std::isfinite(v.distance))
    v.kind = std::fabs(v.distance) <= kExclusionZ ? VerdictKind::holds : VerdictKind::does_not_hold;
  return v;
}

Verdict test_form(double chi2, int dof) {
  Verdict v;
  v.form = true;
  v.chi2 = chi2;
  v.dof = dof;
  v.p = chi2_p_value(chi2, dof);
  if (std::isfinite(v.p)) v.kind = v.p >= 1 - kExclusionLevel ? VerdictKind::holds : VerdictKind::does_not_hold;
  return v;
}

const char* verdict_key(VerdictKind k) {
  return name_of(kVerdictKeys, k);
}

std::string verdict_text(const Verdict& v) {
  const bool form = v.form;
  if (v.kind == VerdictKind::undecided) {
    if (form) return "undecided (no chi-square)";
    if (!std::isfinite(v.value)) return "undecided (no value)";
    return "undecided (the systematic error cannot be estimated)";
  }
  const std::string how = v.kind == VerdictKind::holds ? "holds (" : "excluded at 95% (";
  if (form)
    return how + "chi2 " + format_number(v.chi2, 3) + " over " + std::to_string(v.dof) + ", p " +
           (v.p > 0 ? "= " + format_number(v.p, 2) : std::string("< 1e-300")) + ")";
  return how + format_number(std::fabs(v.distance), 2) + " total errors from " + format_number(v.claimed, 6) + ")";
}

nlohmann::json verdict_json(const Verdict& v) {
  if (v.form) return {{"verdict", verdict_key(v.kind)}, {"chi2", number(v.chi2)}, {"dof", v.dof}, {"p", number(v.p)}};
  return {{"verdict", verdict_key(v.kind)},      {"value", number(v.value)}, {"statistical", number(v.statistical)},
          {"systematic", number(v.systematic)},  {"total", number(v.total)}, {"claimed", v.claimed},
          {"distance_total", number(v.distance)}};
}

}  // namespace vp
