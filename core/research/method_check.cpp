#include "core/research/method_check.hpp"

#include <cmath>

#include "core/engine/format.hpp"
#include "core/engine/rng.hpp"
#include "core/measure/exact_equilibrium.hpp"
#include "core/measure/run_output.hpp"
#include "core/research/fit.hpp"

namespace vp {

namespace {

// Kappa's log-log slope of a group by a method (NaN where it cannot be fitted).
double kappa_slope(const TeffGroup& g, SlopeMethod m) {
  if (!g.has(m)) return std::nan("");
  const FitResult f = kappa_power_law(g, m);
  return f.converged ? f.params[1] : std::nan("");
}

// The group with each point's kappa (by every method) replaced by the stand-in's exact kappa:
// its power law has the draw's own weights, so the truth is fitted as the data are.
TeffGroup with_exact_kappa(TeffGroup g, const StandIn& law) {
  for (TeffPoint& t : g.points) {
    const double exact = -law.slope(t.mu) / law.L(t.mu);
    t.fit.kappa.v = exact;
    t.model_free.kappa.v = exact;
  }
  return g;
}

struct Accumulator {
  double sum = 0, sum2 = 0;
  int n = 0;
  void add(double x) {
    if (!std::isfinite(x)) return;
    sum += x, sum2 += x * x, ++n;
  }
  double mean() const { return n > 0 ? sum / n : std::nan(""); }
  double spread() const { return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : std::nan(""); }
  Value mean_value() const { return {mean(), n > 1 ? spread() / std::sqrt(n) : std::nan("")}; }
};

// "Method check: TEXT (Not fitting: ...)", or that no stand-in fits.
std::string checked_text(const MethodBias& b, std::string text) {
  if (b.checks.empty()) text = "No stand-in law fits these data, so neither derivative can be checked on one.";
  if (!b.not_fitting.empty()) {
    std::string list;
    for (const auto& n : b.not_fitting) list += (list.empty() ? "" : "; ") + n;
    text += " (Not fitting: " + list + ".)";
  }
  return "Method check: " + text;
}

// A stand-in must fit, and with two degrees of freedom left: one nearly through every point
// would stand in for the noise as much as for the law.
bool fits(const FitResult& f) {
  return f.converged && f.dof >= 2 && f.chi2 <= chi2_quantile_95(f.dof);
}

std::string chi2_text(const FitResult& f) {
  return "chi2 " + format_number(f.chi2, 3) + " over " + std::to_string(f.dof);
}

// The trend of T_eff/T_P by a method (NaN where it cannot be fitted).
double trend_slope(const TeffGroup& g, SlopeMethod m, double from) {
  if (!g.has(m)) return std::nan("");
  const FitResult f = teff_over_tp_trend(g, m, from);
  return f.converged ? f.params[1] : std::nan("");
}

// The group with each point's T_eff as the stand-in's exact slope gives it (T_eff goes as
// 1/slope; sigma* and T_P stay the draw's), for the trend's truth with the draw's weights.
TeffGroup with_exact_teff(TeffGroup g, const StandIn& law) {
  for (TeffPoint& t : g.points) {
    const double truth = law.slope(t.mu);
    t.fit.teff.v *= t.fit.slope.v / truth;
    t.model_free.teff.v *= t.model_free.slope.v / truth;
  }
  return g;
}

// The plateau b by a method (NaN where it cannot be formed).
double plateau_value(const TeffGroup& g, SlopeMethod m, double from) {
  return g.has(m) ? plateau(g, from, m).v : std::nan("");
}

QuantityBias summary_of(const Accumulator (&a)[2]) {
  QuantityBias q;
  for (int k = 0; k < 2; ++k) {
    q.bias[k] = a[k].mean_value();
    q.spread[k] = a[k].spread();
  }
  return q;
}

StandInCheck check_one(const TeffGroup& real, const StandIn& law, MassLaw fit_law, LocalSlopeMethod local, int draws,
                       double trend_from, Rng& rng) {
  StandInCheck c;
  c.law = law;
  c.draws = draws;
  Accumulator kappa[2], trend[2], plateau_b[2];
  std::vector<std::array<Accumulator, 2>> slope(real.points.size());
  for (int draw = 0; draw < draws; ++draw) {
    // Each point's L at the stand-in plus noise of its own error; the rest of its summary as is.
    std::vector<PointData> copies;
    for (const TeffPoint& t : real.points) {
      PointData p = *t.p;
      const double length = p.value("piston", "L") / t.L_star.v;  // the point's unit of length
      p.summary["piston"]["L"]["value"] = (law.L(t.mu) + t.L_star.e * rng.normal()) * length;
      copies.push_back(std::move(p));
    }
    std::vector<const PointData*> pointers;
    for (const auto& p : copies) pointers.push_back(&p);
    const TeffGroup g = teff_group(pointers, "draw", fit_law, local);
    if (g.points.size() != real.points.size()) continue;
    const TeffGroup exact = with_exact_kappa(g, law), exact_teff = with_exact_teff(g, law);
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      kappa[k].add(kappa_slope(g, m) - kappa_slope(exact, m));
      trend[k].add(trend_slope(g, m, trend_from) - trend_slope(exact_teff, m, trend_from));
      plateau_b[k].add(plateau_value(g, m, trend_from) - plateau_value(exact_teff, m, trend_from));
      if (!g.has(m)) continue;
      for (std::size_t i = 0; i < g.points.size(); ++i)
        slope[i][k].add(g.points[i].by(m).slope.v / law.slope(g.points[i].mu) - 1);
    }
  }
  c.kappa_slope = summary_of(kappa);
  c.trend = summary_of(trend);
  c.plateau = summary_of(plateau_b);
  for (auto& s : slope) c.slope_bias.push_back({s[0].mean_value(), s[1].mean_value()});
  return c;
}

// The exact equilibrium law of point particles in the thermal wall's units, psi(N + 1 + mu) -
// psi(mu) (docs/MODEL.md section 5), plus a free offset: the disks' excluded volume adds
// d + N B2/W to L to first order in density, the same at every mass (at the plans' dilute
// columns the next order is some 1e-5 of L*, below any error). The scale is exact (T_w), so an
// engine off the law would show as a misfit.
void add_equilibrium_law(const EquilibriumColumn& column, const std::vector<double>& mu, const std::vector<double>& y,
                         const std::vector<double>& err, std::vector<StandIn>& out,
                         std::vector<std::string>& not_fitting) {
  const int n = column.n;
  const auto shape = [n](double m) { return exact::polygamma(0, n + 1 + m) - exact::polygamma(0, m); };
  const auto shape_slope = [n](double m) { return exact::polygamma(1, n + 1 + m) - exact::polygamma(1, m); };
  std::vector<double> excess;
  for (std::size_t i = 0; i < mu.size(); ++i) excess.push_back(y[i] - shape(mu[i]));
  const FitResult f = fit_polynomial(mu, excess, err, 0);
  const std::string formula =
      "L* = c + psi(N + 1 + M/m) - psi(M/m) (the exact equilibrium law, N = " + std::to_string(n) + ")";
  if (!fits(f)) {
    not_fitting.push_back(formula + " (" + chi2_text(f) + ")");
    return;
  }
  const double offset = f.params[0];
  out.push_back({formula + ", c = " + format_value_error(offset, f.error(0)) +
                     " (first order in density: " + format_number(column.excluded_length, 4) + ")",
                 f.chi2, f.dof, [=](double m) { return offset + shape(m); }, [=](double m) { return shape_slope(m); }});
}

// The group's column where every point is in equilibrium (thermal wall, elastic disks and
// piston, one N), else n = 0.
EquilibriumColumn equilibrium_column(const std::vector<const PointData*>& group) {
  if (group.empty()) return {};
  const PointData& first = *group.front();
  for (const PointData* p : group)
    for (const char* key :
         {"n", "width", "diameter", "wall_temperature", "mass", "gravity", "wall", "alpha", "alpha_p"})
      if (!p->summary.contains("params") || !p->summary.at("params").contains(key)) return {};  // (synthetic summaries)
  for (const PointData* p : group)
    if (p->param_text("wall") != "thermal" || p->param("alpha") != 1 || p->param("alpha_p") != 1 ||
        p->param("n") != first.param("n") || p->param("width") != first.param("width"))
      return {};
  const double n = first.param("n"), d = first.param("diameter"), width = first.param("width");
  const double unit = first.param("wall_temperature") / (first.param("mass") * first.param("gravity"));
  return {static_cast<int>(n), (d + n * exact::hard_disk_b2(d) / width) / unit};
}

}  // namespace

double QuantityBias::yardstick() const {
  return std::max(spread[0], spread[1]);
}

bool QuantityBias::biased(int k) const {
  const Value& v = bias[k];
  return std::fabs(v.v) > 3 * v.e && std::fabs(v.v) > yardstick();
}

namespace {

// A law whose kappa's exponent drifts as the data's does: ln kappa a cubic in ln(M/m),
// L* = L0 exp(-integral of kappa dmu) from the first mass, fitted to the L* directly (the cubic
// through the model-free kappa its start). Neither estimator's family: the research's law has
// a nearly constant exponent over a decade, and the local fits of ln L* cannot follow the
// integral exactly.
void add_drift_law(const std::vector<double>& mu, const std::vector<double>& y, const std::vector<double>& err,
                   const std::vector<double>& kappa, std::vector<StandIn>& out, std::vector<std::string>& not_fitting) {
  const std::string formula = "L* with kappa's exponent drifting as the data's (ln kappa a cubic in ln(M/m))";
  std::vector<double> x, lk, le;
  for (std::size_t i = 0; i < mu.size(); ++i) {
    if (!(i < kappa.size() && kappa[i] > 0)) {
      not_fitting.push_back(formula + " (no model-free kappa at every mass)");
      return;
    }
    x.push_back(std::log(mu[i]));
    lk.push_back(std::log(kappa[i]));
    le.push_back(1.0);
  }
  const FitResult shape = fit_polynomial(x, lk, le, 3);
  if (!shape.converged) {
    not_fitting.push_back(formula + " (no cubic through kappa)");
    return;
  }
  const double from = mu.front();
  // params: ln L0, then the cubic's c0 .. c3; L* at mu = exp(t) by Simpson's rule in ln mu
  const auto law = [from](const std::vector<double>& p, double m) {
    const auto kappa_at = [&p](double t) { return std::exp(p[1] + t * (p[2] + t * (p[3] + t * p[4]))); };
    const int steps = 400;
    const double a = std::log(from), h = (std::log(m) - a) / steps;
    double sum = 0;
    for (int i = 0; i <= steps; ++i) {
      const double t = a + i * h, w = (i == 0 || i == steps) ? 1 : (i % 2 ? 4 : 2);
      sum += w * kappa_at(t) * std::exp(t);
    }
    return std::exp(p[0] - sum * h / 3);
  };
  // (L* at the first mass is L0: the integral starts there)
  const std::vector<double> start = {std::log(y.front()), shape.params[0], shape.params[1], shape.params[2],
                                     shape.params[3]};
  const FitResult f = fit_model(law, start, mu, y, err);
  if (!fits(f)) {
    not_fitting.push_back(formula + " (" + chi2_text(f) + ")");
    return;
  }
  const std::vector<double> p = f.params;
  const auto L = [law, p](double m) { return law(p, m); };
  const auto kappa_at = [p](double m) {
    const double t = std::log(m);
    return std::exp(p[1] + t * (p[2] + t * (p[3] + t * p[4])));
  };
  out.push_back({formula, f.chi2, f.dof, L, [L, kappa_at](double m) { return -kappa_at(m) * L(m); }});
}

}  // namespace

std::vector<StandIn> stand_ins(const std::vector<double>& mu, const std::vector<double>& y,
                               const std::vector<double>& err, std::vector<std::string>& not_fitting,
                               const EquilibriumColumn& equilibrium, const std::vector<double>& kappa) {
  std::vector<StandIn> out;
  if (equilibrium.n > 0) add_equilibrium_law(equilibrium, mu, y, err, out, not_fitting);
  if (!kappa.empty()) add_drift_law(mu, y, err, kappa, out, not_fitting);
  const FitResult corrected = fit_mass_law(MassLaw::log_corrected, mu, y, err);
  const std::string corrected_formula = mass_law_formula(MassLaw::log_corrected);
  if (fits(corrected))
    out.push_back({corrected_formula, corrected.chi2, corrected.dof,
                   [corrected](double m) { return mass_law(MassLaw::log_corrected, corrected, m); },
                   [corrected](double m) { return mass_law_slope(MassLaw::log_corrected, corrected, m); }});
  else
    not_fitting.push_back(corrected_formula + " (" + chi2_text(corrected) + ")");
  std::vector<double> x, ly, le;
  for (std::size_t i = 0; i < mu.size(); ++i) {
    x.push_back(std::log(mu[i]));
    ly.push_back(std::log(y[i]));
    le.push_back(err[i] / y[i]);
  }
  for (int degree : {4, 5}) {
    const std::string formula = "ln L* = a polynomial of degree " + std::to_string(degree) + " in ln(M/m)";
    if (static_cast<int>(mu.size()) < degree + 3) {
      not_fitting.push_back(formula + " (too few points)");
      continue;
    }
    const FitResult f = fit_polynomial(x, ly, le, degree);
    if (!fits(f)) {
      not_fitting.push_back(formula + " (" + chi2_text(f) + ")");
      continue;
    }
    const auto poly = [f](double t, bool derivative) {
      double v = 0, power = 1;
      for (std::size_t k = derivative ? 1 : 0; k < f.params.size(); ++k) {
        v += (derivative ? static_cast<double>(k) : 1.0) * f.params[k] * power;
        power *= t;
      }
      return v;
    };
    out.push_back({formula, f.chi2, f.dof, [poly](double m) { return std::exp(poly(std::log(m), false)); },
                   [poly](double m) { return std::exp(poly(std::log(m), false)) * poly(std::log(m), true) / m; }});
  }
  return out;
}

MethodBias check_methods(const std::vector<const PointData*>& group, MassLaw law, LocalSlopeMethod local, int draws,
                         std::uint64_t seed, double trend_from) {
  MethodBias out;
  const TeffGroup real = teff_group(group, "check", law, local);
  std::vector<double> y, e;
  for (const TeffPoint& t : real.points) {
    out.mu.push_back(t.mu);
    y.push_back(t.L_star.v);
    e.push_back(t.L_star.e);
  }
  if (out.mu.size() < 5) {
    out.not_fitting.push_back("every stand-in (fewer than 5 points)");
    return out;
  }
  Rng rng(seed, 0);
  std::vector<double> kappa;  // the data's model-free kappa, for the stand-in with its drift
  if (real.local.ok)
    for (const TeffPoint& t : real.points) kappa.push_back(t.model_free.kappa.v);
  for (const StandIn& s : stand_ins(out.mu, y, e, out.not_fitting, equilibrium_column(group), kappa))
    out.checks.push_back(check_one(real, s, law, local, draws, trend_from, rng));
  return out;
}

nlohmann::json method_check_json(const MethodBias& b) {
  nlohmann::json j;
  j["stand_ins"] = nlohmann::json::array();
  const char* keys[2] = {"fit", "model_free"};
  for (const StandInCheck& c : b.checks) {
    nlohmann::json s{{"formula", c.law.formula}, {"chi2", c.law.chi2}, {"dof", c.law.dof}, {"draws", c.draws}};
    for (int k = 0; k < 2; ++k) {
      for (const auto& [name, q] : {std::pair<const char*, const QuantityBias*>{"kappa_slope_bias", &c.kappa_slope},
                                    {"trend_bias", &c.trend},
                                    {"plateau_bias", &c.plateau}})
        s[name][keys[k]] = {{"bias", finite_or_null(q->bias[k].v)},
                            {"error", finite_or_null(q->bias[k].e)},
                            {"spread", finite_or_null(q->spread[k])},
                            {"biased", q->biased(k)}};
    }
    for (std::size_t i = 0; i < b.mu.size(); ++i) {
      nlohmann::json row{{"mass_ratio", b.mu[i]}};
      for (int k = 0; k < 2; ++k) row[keys[k]] = ve(c.slope_bias[i][k]);
      s["slope_bias"].push_back(row);
    }
    j["stand_ins"].push_back(s);
  }
  j["not_fitting"] = b.not_fitting;
  return j;
}

std::string teff_bias_text(const MethodBias& b) {
  std::string text;
  for (const StandInCheck& c : b.checks) {
    text += (text.empty() ? "" : " ") + std::string("On ") + std::to_string(c.draws) + " synthetic sweeps from " +
            c.law.formula + " (chi2 " + format_number(c.law.chi2, 3) + " over " + std::to_string(c.law.dof) +
            "), T_eff's relative bias from the derivative alone (fit, model-free):";
    for (std::size_t i = 0; i < b.mu.size(); ++i) {
      const auto percent = [&](int k) { return format_number(-100 * c.slope_bias[i][k].v, 2) + "%"; };
      text += std::string(i ? "," : "") + " M/m " + format_number(b.mu[i], 6) + ": " + percent(0) + ", " + percent(1);
    }
    text += ".";
  }
  return checked_text(b, text);
}

std::string resting_text(const MethodBias& b, QuantityBias StandInCheck::*of) {
  if (b.checks.empty()) return "neither derivative could be checked (no stand-in law fits the data)";
  // On every stand-in: is a method biased, and is it the much (3 times) more biased one?
  bool biased[2] = {false, false}, worse[2] = {true, true};
  std::string off[2];
  for (const StandInCheck& c : b.checks)
    for (int k = 0; k < 2; ++k) {
      const QuantityBias& q = c.*of;
      biased[k] = biased[k] || q.biased(k);
      worse[k] = worse[k] && q.biased(k) && std::fabs(q.bias[k].v) > 3 * std::fabs(q.bias[1 - k].v);
      off[k] += (off[k].empty() ? "" : ", ") + format_number(q.bias[k].v, 2);
    }
  const std::string n = std::to_string(b.checks.size()) + (b.checks.size() == 1 ? " stand-in law" : " stand-in laws");
  const std::string offs = "on the " + n + " that fit the data the fit comes back off by " + off[0] +
                           ", the model-free derivative by " + off[1];
  if (!biased[0] && !biased[1]) return "either derivative: neither comes back biased (" + offs + ")";
  if (worse[0]) return "the model-free derivative, much the less biased: " + offs;
  if (worse[1]) return "the fit, much the less biased: " + offs;
  return "neither derivative alone: " + offs;
}

std::string teff_resting_text(const MethodBias& b) {
  if (b.checks.empty()) return "neither derivative could be checked (no stand-in law fits the data)";
  // each method's largest |relative bias of T_eff| over the masses, on each stand-in
  bool worse[2] = {true, true};
  std::string worst[2];
  for (const StandInCheck& c : b.checks) {
    double largest[2] = {0, 0};
    for (const auto& point : c.slope_bias)
      for (int k = 0; k < 2; ++k)
        if (std::isfinite(point[k].v)) largest[k] = std::max(largest[k], std::fabs(point[k].v));
    for (int k = 0; k < 2; ++k) {
      worse[k] = worse[k] && largest[k] > 3 * largest[1 - k];
      worst[k] += (worst[k].empty() ? "" : ", ") + format_number(100 * largest[k], 2) + "%";
    }
  }
  const std::string offs = "T_eff's largest bias over the masses on the " + std::to_string(b.checks.size()) +
                           " stand-in laws that fit is " + worst[0] + " with the fit, " + worst[1] +
                           " with the model-free derivative";
  if (worse[0]) return "the model-free derivative, much the less biased: " + offs;
  if (worse[1]) return "the fit, much the less biased: " + offs;
  return "either derivative alike: " + offs;
}

std::string method_check_text(const MethodBias& b) {
  std::string text;
  const char* names[2] = {"fit", "model-free"};
  for (const StandInCheck& c : b.checks) {
    text += (text.empty() ? "" : " ") + std::string("On ") + std::to_string(c.draws) + " synthetic sweeps from " +
            c.law.formula + " (which fits these data: chi2 " + format_number(c.law.chi2, 3) + " over " +
            std::to_string(c.law.dof) + ") with this grid and these errors, kappa's log-log slope comes back off by ";
    for (int k = 0; k < 2; ++k) {
      const Value& v = c.kappa_slope.bias[k];
      text += std::string(k ? ", " : "") + format_value_error(v.v, v.e) + " (" + names[k] + ", " +
              (c.kappa_slope.biased(k) ? "biased" : "unbiased") + ")";
    }
    text += ", where one sweep's statistical spread is " + format_number(c.kappa_slope.yardstick(), 2) + ".";
  }
  return checked_text(b, text);
}

}  // namespace vp
