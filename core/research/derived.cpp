#include "core/research/derived.hpp"

#include <algorithm>
#include <cmath>

#include "core/engine/format.hpp"

namespace vp {

std::string pm(double v, double e) {
  return format_number(v, 6) + " ± " + format_number(e, 2);
}

Value ratio(Value a, Value b) {
  const double r = a.v / b.v;
  return {r, std::abs(r) * std::hypot(a.e / a.v, b.e / b.v)};
}

TeffGroup teff_group(const std::vector<const PointData*>& g, const std::string& label) {
  TeffGroup tg;
  tg.label = label;
  tg.alpha = g.front()->param("alpha");
  tg.alpha_p = g.front()->param("alpha_p");
  std::vector<double> mu, y, e;
  for (const auto* p : g) {
    const ScaledUnits u = units_of(*p);
    TeffPoint t{p, p->param("mass_ratio"), {}, {}, {}, {}, {}, {}, {}};
    t.L_star = {p->value("piston", "L") / u.length, p->error("piston", "L") / u.length};
    t.sigma_star = {p->value("piston", "sigma") / u.length, p->error("piston", "sigma") / u.length};
    t.TP = {p->value("piston", "T_P") / u.temperature, p->error("piston", "T_P") / u.temperature};
    if (p->has("gas", "T_L")) t.TL = {p->value("gas", "T_L") / u.temperature, p->error("gas", "T_L") / u.temperature};
    mu.push_back(t.mu);
    y.push_back(t.L_star.v);
    e.push_back(std::max(t.L_star.e, 1e-12 * t.L_star.v));
    tg.points.push_back(t);
  }
  if (mu.size() < 3) return tg;
  tg.fit = fit_log_law(mu, y, e);
  tg.ok = tg.fit.converged;
  // A reduced chi-square above 1 says the law does not fit within the errors: the slope's
  // error is scaled by sqrt(chi2/dof) (the PDG convention) rather than trusted as is.
  const double scale = tg.fit.dof > 0 ? std::sqrt(std::max(1.0, tg.fit.reduced_chi2())) : 1.0;
  for (auto& t : tg.points) {
    auto s = log_law_slope(tg.fit, t.mu);
    s[1] *= scale;
    t.slope = {s[0], s[1]};
    const double s2 = t.sigma_star.v * t.sigma_star.v;
    t.teff.v = s2 / -s[0];
    t.teff.e = std::abs(t.teff.v) * std::hypot(2 * t.sigma_star.e / t.sigma_star.v, s[1] / s[0]);
    t.kappa.v = -s[0] / t.L_star.v;
    t.kappa.e = std::abs(t.kappa.v) * std::hypot(s[1] / s[0], t.L_star.e / t.L_star.v);
  }
  return tg;
}

std::string fit_text(const TeffGroup& g) {
  if (!g.ok) return "fit of L* = A ln(1 + B m/M) failed or has fewer than 3 masses";
  const auto& f = g.fit;
  const double corr = f.covariance[0][1] / (f.error(0) * f.error(1));
  return "L* = A ln(1 + B m/M): A = " + pm(f.params[0], f.error(0)) + ", B = " + pm(f.params[1], f.error(1)) +
         ", corr(A, B) = " + format_number(corr, 3) + ", chi2/dof = " + format_number(f.chi2, 4) + "/" +
         std::to_string(f.dof) + " = " + format_number(f.reduced_chi2(), 3);
}

nlohmann::json fit_json(const TeffGroup& g) {
  nlohmann::json j;
  j["alpha"] = g.alpha;
  j["alpha_p"] = g.alpha_p;
  j["converged"] = g.ok;
  if (g.ok) {
    j["A"] = {{"value", g.fit.params[0]}, {"error", g.fit.error(0)}};
    j["B"] = {{"value", g.fit.params[1]}, {"error", g.fit.error(1)}};
    j["covariance"] = g.fit.covariance;
    j["chi2"] = g.fit.chi2;
    j["dof"] = g.fit.dof;
    j["reduced_chi2"] = g.fit.reduced_chi2();
  }
  return j;
}

nlohmann::json ve(Value v) {
  return {{"value", v.v}, {"error", v.e}};
}

// The plateau b of T_eff/T_P over M/m >= plateau_mass_ratio: weighted mean, its error
// inflated by sqrt(chi2/dof) when the points scatter more than their errors.
Value plateau(const TeffGroup& tg, double from_mass_ratio) {
  std::vector<double> y, e;
  for (const auto& t : tg.points)
    if (t.mu >= from_mass_ratio) {
      const Value r = ratio(t.teff, t.TP);
      y.push_back(r.v);
      e.push_back(r.e);
    }
  if (y.empty()) return {std::nan(""), std::nan("")};
  const auto m = weighted_mean(y, e);
  const double scale = y.size() > 1 ? std::max(1.0, std::sqrt(m[2] / (y.size() - 1))) : 1.0;
  return {m[0], m[1] * scale};
}

}  // namespace vp
