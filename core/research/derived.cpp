#include "core/research/derived.hpp"

#include <algorithm>
#include <cmath>

#include "core/engine/format.hpp"
#include "core/measure/run_output.hpp"

namespace vp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool usable(Value x) {
  return std::isfinite(x.v) && std::isfinite(x.e) && x.e > 0;
}

// T_eff and kappa at a point from a slope s of error se, with var(ln kappa) given (it depends
// on how the slope and L* are correlated).
Derived derive(const TeffPoint& t, double s, double se, double ln_kappa_variance) {
  Derived d;
  d.slope = {s, se};
  if (!(s < 0)) {  // a height that does not fall with M/m: no temperature to speak of
    d.teff = d.kappa = {kNaN, kNaN};
    return d;
  }
  d.teff.v = t.sigma_star.v * t.sigma_star.v / -s;
  d.teff.e = d.teff.v * std::hypot(2 * t.sigma_star.e / t.sigma_star.v, se / s);
  d.kappa.v = -s / t.L_star.v;
  d.kappa.e = d.kappa.v * std::sqrt(ln_kappa_variance);
  return d;
}

// d ln kappa_i / d L*_j for the model-free slopes (a slope is a combination of the L*, so it
// is correlated with the point's own L*).
double ln_kappa_gradient(const TeffGroup& g, std::size_t i, std::size_t j) {
  const TeffPoint& t = g.points[i];
  return g.local.weight[i][j] / t.model_free.slope.v - (i == j ? 1 / t.L_star.v : 0.0);
}

// Var and covariances of ln kappa between points i and k, by method.
double ln_kappa_covariance(const TeffGroup& g, SlopeMethod m, std::size_t i, std::size_t k) {
  if (m == SlopeMethod::model_free) {
    double c = 0;
    for (std::size_t j = 0; j < g.points.size(); ++j)
      c += ln_kappa_gradient(g, i, j) * ln_kappa_gradient(g, k, j) * g.points[j].L_star.e * g.points[j].L_star.e;
    return c;
  }
  // The fit's slope depends on every point at once: its correlation with one L* is left out.
  const double si = g.points[i].fit.slope.v, sk = g.points[k].fit.slope.v;
  const double own = i == k ? std::pow(g.points[i].L_star.e / g.points[i].L_star.v, 2) : 0.0;
  return g.covariance(m)[i][k] / (si * sk) + own;
}

// The indices of the points where method m gives a temperature, with M/m >= from.
std::vector<std::size_t> with_temperature(const TeffGroup& g, SlopeMethod m, double from) {
  std::vector<std::size_t> idx;
  if (!g.has(m)) return idx;
  for (std::size_t i = 0; i < g.points.size(); ++i)
    if (g.points[i].mu >= from && std::isfinite(g.points[i].by(m).teff.v)) idx.push_back(i);
  return idx;
}

}  // namespace

const char* slope_method_key(SlopeMethod m) {
  return m == SlopeMethod::fit ? "fit" : "model_free";
}

const char* slope_method_label(SlopeMethod m) {
  return m == SlopeMethod::fit ? "fit" : "model-free";
}

Value ratio(Value a, Value b) {
  const double r = a.v / b.v;
  return {r, std::abs(r) * std::hypot(a.e / a.v, b.e / b.v)};
}

TeffGroup teff_group(const std::vector<const PointData*>& g, const std::string& label, MassLaw law,
                     LocalSlopeMethod local) {
  TeffGroup tg;
  tg.label = label;
  tg.law = law;
  tg.alpha = g.front()->param("alpha");
  tg.alpha_p = g.front()->param("alpha_p");
  for (const auto* p : g) {
    const ScaledUnits u = units_of(*p);
    TeffPoint t{p, p->param("mass_ratio"), {}, {}, {}, {}, {}, {}};
    t.L_star = {p->value("piston", "L") / u.length, p->error("piston", "L") / u.length};
    t.sigma_star = {p->value("piston", "sigma") / u.length, p->error("piston", "sigma") / u.length};
    t.TP = {p->value("piston", "T_P") / u.temperature, p->error("piston", "T_P") / u.temperature};
    if (p->has("gas", "T_L")) t.TL = {p->value("gas", "T_L") / u.temperature, p->error("gas", "T_L") / u.temperature};
    if (!usable(t.L_star) || !usable(t.sigma_star)) {
      tg.warnings.push_back(label + ": point " + p->name +
                            " left out: L* or sigma* has no error (too few blocks; run it longer)");
      continue;
    }
    tg.points.push_back(t);
  }
  derive_slopes(tg, local);
  return tg;
}

void derive_slopes(TeffGroup& tg, LocalSlopeMethod local) {
  const MassLaw law = tg.law;
  const std::string& label = tg.label;
  tg.fit = {};
  tg.ok = false;
  tg.local = {};
  for (auto& c : tg.slope_covariance) c.clear();
  std::vector<double> mu, y, e;
  for (TeffPoint& t : tg.points) {
    t.fit = t.model_free = Derived{};
    mu.push_back(t.mu);
    y.push_back(t.L_star.v);
    e.push_back(t.L_star.e);
  }
  const std::size_t n = tg.points.size(), params = mass_law_params(law).size();
  if (n >= std::max<std::size_t>(3, params)) {
    tg.fit = fit_mass_law(law, mu, y, e);
    tg.ok = tg.fit.converged;
  }
  if (n >= 3) tg.local = local_slopes(mu, y, e, local);
  // The fit's slopes: a reduced chi-square above 1 says the law does not fit within the
  // errors, so their covariance is scaled by chi2/dof (the PDG convention).
  if (tg.ok) {
    const double scale = tg.fit.dof > 0 ? std::max(1.0, tg.fit.reduced_chi2()) : 1.0;
    std::vector<std::vector<double>> grad(n);
    for (std::size_t i = 0; i < n; ++i) grad[i] = mass_law_slope_gradient(law, tg.fit, mu[i]);
    auto& cov = tg.slope_covariance[0];
    cov.assign(n, std::vector<double>(n, 0));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t a = 0; a < params; ++a)
          for (std::size_t b = 0; b < params; ++b)
            cov[i][k] += scale * grad[i][a] * tg.fit.covariance[a][b] * grad[k][b];
    for (std::size_t i = 0; i < n; ++i) {
      TeffPoint& t = tg.points[i];
      const double s = mass_law_slope(law, tg.fit, t.mu), se = std::sqrt(cov[i][i]);
      t.fit = derive(t, s, se, std::pow(se / s, 2) + std::pow(t.L_star.e / t.L_star.v, 2));
    }
    if (tg.fit.dof > 0 && tg.fit.reduced_chi2() > kPoorFitChi2)
      tg.warnings.push_back(label + ": " + mass_law_formula(law) + " fits poorly (chi2/dof " +
                            format_number(tg.fit.reduced_chi2(), 3) + " > " + format_number(kPoorFitChi2, 2) +
                            "): the fit-based T_eff, b and kappa likely carry a model error; see the model-free ones");
  }
  if (tg.local.ok) {
    tg.slope_covariance[1] = tg.local.covariance;
    for (std::size_t i = 0; i < n; ++i) {
      TeffPoint& t = tg.points[i];
      t.model_free = derive(t, tg.local.slope[i], tg.local.error(static_cast<int>(i)), 0);
    }
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(tg.points[i].model_free.kappa.v))
        tg.points[i].model_free.kappa.e =
            tg.points[i].model_free.kappa.v * std::sqrt(ln_kappa_covariance(tg, SlopeMethod::model_free, i, i));
  }
  for (const auto& t : tg.points) {
    for (SlopeMethod m : kSlopeMethods)
      if (tg.has(m) && !std::isfinite(t.by(m).teff.v))
        tg.warnings.push_back(label + ": point " + t.p->name + ": the " + slope_method_label(m) +
                              " dL*/dmu is not negative (" + format_number(t.by(m).slope.v, 3) + "): no T_eff there");
    if (!tg.ok || !tg.local.ok || !std::isfinite(t.fit.teff.v) || !std::isfinite(t.model_free.teff.v)) continue;
    const double apart = std::abs(t.fit.teff.v - t.model_free.teff.v) / std::hypot(t.fit.teff.e, t.model_free.teff.e);
    if (apart > kMethodsApartSe)
      tg.warnings.push_back(label + ": point " + t.p->name + ": T_eff from the fit (" +
                            format_value_error(t.fit.teff.v, t.fit.teff.e) + ") and model-free (" +
                            format_value_error(t.model_free.teff.v, t.model_free.teff.e) + ") differ by " +
                            format_number(apart, 3) + " combined SE");
  }
}

std::string fit_text(const TeffGroup& g) {
  if (!g.ok)
    return std::string("fit of ") + mass_law_formula(g.law) + " failed or has too few masses (" +
           std::to_string(g.points.size()) + ")";
  const auto& f = g.fit;
  const auto names = mass_law_params(g.law);
  std::string s = std::string(mass_law_formula(g.law)) + ":";
  for (std::size_t k = 0; k < names.size(); ++k)
    s += (k ? ", " : " ") + names[k] + " = " + format_value_error(f.params[k], f.error(static_cast<int>(k)));
  const double corr = f.covariance[0][1] / (f.error(0) * f.error(1));
  return s + ", corr(A, B) = " + format_number(corr, 3) + ", chi2/dof = " + format_number(f.chi2, 4) + "/" +
         std::to_string(f.dof) + " = " + format_number(f.reduced_chi2(), 3);
}

nlohmann::json fit_json(const TeffGroup& g) {
  nlohmann::json j;
  j["alpha"] = g.alpha;
  j["alpha_p"] = g.alpha_p;
  j["law"] = mass_law_key(g.law);
  j["formula"] = mass_law_formula(g.law);
  j["converged"] = g.ok;
  if (g.ok) {
    const auto names = mass_law_params(g.law);
    for (std::size_t k = 0; k < names.size(); ++k)
      j[names[k]] = ve({g.fit.params[k], g.fit.error(static_cast<int>(k))});
    j["covariance"] = g.fit.covariance;
    j["chi2"] = g.fit.chi2;
    j["dof"] = g.fit.dof;
    j["reduced_chi2"] = g.fit.reduced_chi2();
  }
  return j;
}

nlohmann::json ve(Value v) {
  return {{"value", finite_or_null(v.v)}, {"error", finite_or_null(v.e)}};
}

nlohmann::json vst(Value v) {
  return {{"value", finite_or_null(v.v)},
          {"error", finite_or_null(v.e)},
          {"systematic", finite_or_null(v.s)},
          {"total", finite_or_null(v.total())}};
}

nlohmann::json both_json(Value fit, Value model_free) {
  return {{"fit", vst(fit)}, {"model_free", vst(model_free)}};
}

namespace {

// T_eff/T_P at the points idx and their covariance: the slope term is shared between points,
// the sigma* and T_P terms are each point's own.
void teff_over_tp(const TeffGroup& tg, SlopeMethod m, const std::vector<std::size_t>& idx, std::vector<double>& r,
                  std::vector<std::vector<double>>& cov) {
  r.clear();
  cov.assign(idx.size(), std::vector<double>(idx.size()));
  for (std::size_t a = 0; a < idx.size(); ++a) {
    const TeffPoint& t = tg.points[idx[a]];
    r.push_back(t.by(m).teff.v / t.TP.v);
  }
  const auto& cs = tg.covariance(m);
  for (std::size_t a = 0; a < idx.size(); ++a)
    for (std::size_t b = 0; b < idx.size(); ++b) {
      const TeffPoint &ta = tg.points[idx[a]], &tb = tg.points[idx[b]];
      double c = cs[idx[a]][idx[b]] / (ta.by(m).slope.v * tb.by(m).slope.v);
      if (a == b) c += std::pow(2 * ta.sigma_star.e / ta.sigma_star.v, 2) + std::pow(ta.TP.e / ta.TP.v, 2);
      cov[a][b] = r[a] * r[b] * c;
    }
}

}  // namespace

TeffOverTp teff_over_tp_points(const TeffGroup& tg, SlopeMethod m, double from_mass_ratio) {
  TeffOverTp out;
  out.idx = with_temperature(tg, m, from_mass_ratio);
  teff_over_tp(tg, m, out.idx, out.r, out.cov);
  return out;
}

std::vector<std::vector<double>> teff_covariance(const TeffGroup& tg, SlopeMethod m) {
  const std::size_t n = tg.points.size();
  std::vector<std::vector<double>> cov(n, std::vector<double>(n, kNaN));
  if (!tg.has(m)) return cov;
  const auto& cs = tg.covariance(m);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const TeffPoint &ta = tg.points[a], &tb = tg.points[b];
      double c = cs[a][b] / (ta.by(m).slope.v * tb.by(m).slope.v);
      if (a == b) c += std::pow(2 * ta.sigma_star.e / ta.sigma_star.v, 2);
      cov[a][b] = ta.by(m).teff.v * tb.by(m).teff.v * c;
    }
  return cov;
}

Value plateau(const TeffGroup& tg, double from_mass_ratio, SlopeMethod m) {
  const std::vector<std::size_t> idx = with_temperature(tg, m, from_mass_ratio);
  if (idx.empty()) return {kNaN, kNaN};
  std::vector<double> r;
  std::vector<std::vector<double>> cov;
  teff_over_tp(tg, m, idx, r, cov);
  // the equal-weight mean, its variance the mean of the covariance's entries
  const double n = static_cast<double>(r.size());
  double mean = 0, var = 0;
  for (std::size_t a = 0; a < r.size(); ++a) {
    mean += r[a] / n;
    for (std::size_t b = 0; b < r.size(); ++b) var += cov[a][b] / (n * n);
  }
  return {mean, std::sqrt(std::max(0.0, var))};
}

FitResult teff_over_tp_trend(const TeffGroup& tg, SlopeMethod m, double from_mass_ratio) {
  const std::vector<std::size_t> idx = with_temperature(tg, m, from_mass_ratio);
  if (idx.size() < 3) return {};
  std::vector<double> x, r;
  std::vector<std::vector<double>> cov;
  teff_over_tp(tg, m, idx, r, cov);
  for (std::size_t i : idx) x.push_back(std::log(tg.points[i].mu));
  return fit_line_equal_weights(x, r, cov);
}

double chi2_quantile_95(int dof) {
  if (dof < 1) return kNaN;
  const double k = dof, z = 1.6448536269514722;
  return k * std::pow(1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k)), 3);
}

std::vector<std::size_t> kappa_points(const TeffGroup& tg, SlopeMethod m, double from, double to) {
  std::vector<std::size_t> idx;
  for (std::size_t i : with_temperature(tg, m, from))
    if (tg.points[i].mu <= to) idx.push_back(i);
  return idx;
}

std::vector<std::vector<double>> ln_kappa_covariance(const TeffGroup& tg, SlopeMethod m,
                                                     const std::vector<std::size_t>& idx) {
  std::vector<std::vector<double>> cov(idx.size(), std::vector<double>(idx.size()));
  for (std::size_t a = 0; a < idx.size(); ++a)
    for (std::size_t b = 0; b < idx.size(); ++b) cov[a][b] = ln_kappa_covariance(tg, m, idx[a], idx[b]);
  return cov;
}

FitResult kappa_power_law(const TeffGroup& tg, SlopeMethod m, double from, double to) {
  const std::vector<std::size_t> idx = kappa_points(tg, m, from, to);
  if (idx.size() < 2) return {};
  std::vector<double> x, y;
  for (std::size_t i : idx) {
    x.push_back(std::log(tg.points[i].mu));
    y.push_back(std::log(tg.points[i].by(m).kappa.v));
  }
  return fit_line_equal_weights(x, y, ln_kappa_covariance(tg, m, idx));
}

}  // namespace vp
