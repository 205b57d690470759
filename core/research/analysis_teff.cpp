// The effective temperature's figures (8-10) and the exact equilibrium check: each group's
// T_eff by both derivatives of L*(M/m) with statistical and systematic errors
// (core/research/systematic.hpp), its plateau b, kappa and kappa's slope, and the verdicts on
// the research's three derived conclusions (core/research/verdict.hpp). Each figure first
// computes its numbers (the *_numbers functions), then writes them (CSV, report, JSON, plots).
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "core/engine/format.hpp"
#include "core/measure/run_output.hpp"
#include "core/research/derived.hpp"
#include "core/research/figures.hpp"
#include "core/research/fit.hpp"
#include "core/research/gnuplot.hpp"
#include "core/research/method_check.hpp"
#include "core/research/sweep_data.hpp"
#include "core/research/systematic.hpp"
#include "core/research/verdict.hpp"

namespace vp {

namespace {

const Value kNone{std::nan(""), std::nan("")};

// The margins of the research's claims (docs/OUTPUT.md, "Verdicts"): what its figures could
// show. T_eff/T_P "independent of M/m" for large M/m: its slope against ln(M/m) under 0.05
// (5% per factor e of M/m); kappa ~ (M/m)^(-3/4) "as a guide for the eye" over a decade: the
// log-log slope within 0.1 of -3/4 (a factor 10^0.1 = 1.26 over the decade); b "linear" in
// 1 - alpha^2: the parabola through the b's departing from its chord by under 5% of the mean b.
constexpr double kFlatMargin = 0.05;
constexpr double kKappaMargin = 0.1;
constexpr double kKappaExponent = -0.75;
constexpr double kLineMargin = 0.05;
// Synthetic sweeps of the method check (core/research/method_check.hpp): the bias of kappa's
// slope to about a twentieth of one sweep's statistical spread.
constexpr int kMethodCheckDraws = 400;

double analysis_option(const SweepData& d, const std::string& key, double fallback) {
  if (d.plan.contains("analysis") && d.plan["analysis"].contains(key)) return d.plan["analysis"][key].get<double>();
  return fallback;
}

// An (alpha, alpha_P) group's analysis with the plan's law and local-slope options; its
// warnings go to the figure's.
struct SlopeOptions {
  MassLaw law = MassLaw::log;
  LocalSlopeMethod local;
};

SlopeOptions slope_options(const SweepData& d) {
  SlopeOptions o;
  if (d.plan.contains("analysis") && d.plan["analysis"].contains("law"))
    mass_law_from_key(d.plan["analysis"]["law"].get<std::string>(), o.law);
  o.local.window = static_cast<int>(analysis_option(d, "derivative_window", o.local.window));
  o.local.degree = static_cast<int>(analysis_option(d, "derivative_degree", o.local.degree));
  return o;
}

TeffAnalysis teff_analysis_of(const SweepData& d, const std::vector<const PointData*>& g, FigureOutput& out) {
  const SlopeOptions o = slope_options(d);
  TeffAnalysis a = teff_analysis(g, series_label(*g.front(), {"alpha", "alpha_p"}), o.law, o.local);
  for (const auto& w : a.main.warnings) out.warnings.push_back(out.id + ": " + w);
  if (!a.main.local.ok)
    out.warnings.push_back(out.id + ": " + a.main.label + ": " + std::to_string(a.main.points.size()) +
                           " masses with errors: a derivative dL*/dM needs at least 3");
  return a;
}

// Which derivative to believe: both on synthetic sweeps from laws that fit the group's data
// (core/research/method_check.hpp), recorded in the figure's "method_check".
MethodBias method_check_of(const SweepData& d, const TeffGroup& tg, FigureOutput& out) {
  std::vector<const PointData*> points;
  for (const TeffPoint& t : tg.points) points.push_back(t.p);
  const SlopeOptions o = slope_options(d);
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  const MethodBias check = check_methods(points, o.law, o.local, kMethodCheckDraws, 26, from);
  nlohmann::json j = method_check_json(check);
  j["alpha"] = tg.alpha;
  j["alpha_p"] = tg.alpha_p;
  out.numbers["method_check"].push_back(j);
  return check;
}

std::vector<TeffAnalysis> analyses_of(const SweepData& d, FigureOutput& out) {
  std::vector<TeffAnalysis> all;
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) all.push_back(teff_analysis_of(d, g, out));
  return all;
}

std::string method_title(const std::string& label, SlopeMethod m) {
  return label + " (" + slope_method_label(m) + ")";
}

// "0.040 ± 0.028 (stat) ± 0.010 (sys)"
std::string derived_text(Value v) {
  return format_value_errors(v.v, v.e, v.s);
}

// ---- computing ------------------------------------------------------------------------

// Point i's quantity f by method m (NaN where the group lacks the method or the point).
GroupQuantity at_point(std::size_t i, Value (*f)(const TeffPoint&, SlopeMethod)) {
  return
      [i, f](const TeffGroup& g, SlopeMethod m) { return g.has(m) && i < g.points.size() ? f(g.points[i], m) : kNone; };
}
Value slope_of(const TeffPoint& t, SlopeMethod m) {
  return t.by(m).slope;
}
Value teff_of(const TeffPoint& t, SlopeMethod m) {
  return t.by(m).teff;
}
Value over_TL_of(const TeffPoint& t, SlopeMethod m) {
  return ratio(t.by(m).teff, t.TL);
}
Value over_TP_of(const TeffPoint& t, SlopeMethod m) {
  return ratio(t.by(m).teff, t.TP);
}
Value kappa_of(const TeffPoint& t, SlopeMethod m) {
  return t.by(m).kappa;
}

// One point's derived numbers by method (index method_index), with systematic errors.
struct PointNumbers {
  const TeffPoint* t;
  std::array<Value, 2> slope, teff, over_TL, over_TP, kappa;
};

std::vector<PointNumbers> point_numbers(const TeffAnalysis& a) {
  std::vector<PointNumbers> rows;
  for (std::size_t i = 0; i < a.main.points.size(); ++i) {
    PointNumbers r{&a.main.points[i], {}, {}, {}, {}, {}};
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      r.slope[k] = with_systematic(a, m, at_point(i, slope_of));
      r.teff[k] = with_systematic(a, m, at_point(i, teff_of));
      r.over_TL[k] = with_systematic(a, m, at_point(i, over_TL_of));
      r.over_TP[k] = with_systematic(a, m, at_point(i, over_TP_of));
      r.kappa[k] = with_systematic(a, m, at_point(i, kappa_of));
    }
    rows.push_back(r);
  }
  return rows;
}

Value slope_param(const FitResult& f) {
  return f.converged ? Value{f.params[1], f.error(1)} : kNone;
}

// The claims' group quantities, with systematic errors.
Value trend_of(const TeffAnalysis& a, SlopeMethod m, double from) {
  return with_systematic(a, m, [from](const TeffGroup& g, SlopeMethod k) {
    return g.has(k) ? slope_param(teff_over_tp_trend(g, k, from)) : kNone;
  });
}
Value plateau_of(const TeffAnalysis& a, SlopeMethod m, double from) {
  return with_systematic(a, m,
                         [from](const TeffGroup& g, SlopeMethod k) { return g.has(k) ? plateau(g, from, k) : kNone; });
}
Value kappa_slope_of(const TeffAnalysis& a, SlopeMethod m) {
  return with_systematic(
      a, m, [](const TeffGroup& g, SlopeMethod k) { return g.has(k) ? slope_param(kappa_power_law(g, k)) : kNone; });
}

std::array<Value, 2> by_method(const std::function<Value(SlopeMethod)>& f) {
  return {f(SlopeMethod::fit), f(SlopeMethod::model_free)};
}

// "α = 0.9, α_P = 0.99, model-free: 0.010 ± 0.030 (stat) ± 0.012 (sys): holds;"
std::string verdict_line(const std::string& label, SlopeMethod m, Value x, const Verdict& v) {
  return " " + label + ", " + slope_method_label(m) + ": " + derived_text(x) + ": " + verdict_text(v) + ";";
}

}  // namespace

void figure_teff(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  Plot pL("fig8_fit.png", "L* and the fitted law", "M/m", "L*");
  pL.logx = true;
  Plot pTL("fig8_Teff_over_TL.png", "T_{eff}/T_L against M/m (fit and model-free dL/dM; bars: stat, stat + sys)", "M/m",
           "T_{eff}/T_L");
  pTL.logx = true;
  Plot pTP("fig8_Teff_over_TP.png", "T_{eff}/T_P against M/m (fit and model-free dL/dM; bars: stat, stat + sys)", "M/m",
           "T_{eff}/T_P");
  pTP.logx = true;
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,L_star,L_star_error,dLstar_dmu,dLstar_dmu_error,Teff_star,Teff_star_error,"
         "Teff_over_TL,Teff_over_TL_error,Teff_over_TP,Teff_over_TP_error,dLstar_dmu_model_free,"
         "dLstar_dmu_model_free_error,Teff_star_model_free,Teff_star_model_free_error,Teff_over_TL_model_free,"
         "Teff_over_TL_model_free_error,Teff_over_TP_model_free,Teff_over_TP_model_free_error,"
         "dLstar_dmu_systematic,Teff_star_systematic,Teff_over_TL_systematic,Teff_over_TP_systematic,"
         "dLstar_dmu_model_free_systematic,Teff_star_model_free_systematic,Teff_over_TL_model_free_systematic,"
         "Teff_over_TP_model_free_systematic\n";
  int c = 0;
  std::string conclusion;
  for (const TeffAnalysis& a : analyses_of(d, out)) {
    const TeffGroup& tg = a.main;
    const std::vector<PointNumbers> rows = point_numbers(a);
    const std::array<Value, 2> trend = by_method([&](SlopeMethod m) { return trend_of(a, m, from); });
    std::array<Verdict, 2> verdict;
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      verdict[k] = judge(trend[k].v, trend[k].e, trend[k].s, 0, kFlatMargin);
    }

    // writing
    out.markdown += "- " + tg.label + ": " + fit_text(tg) + "\n";
    out.numbers["fits"].push_back(fit_json(tg));
    Plot::Series sl{tg.label, {}};
    for (const auto& t : tg.points) sl.points.push_back({t.mu, t.L_star.v, t.L_star.e});
    pL.series.push_back(sl);
    ++c;
    if (tg.ok) {
      std::string law = format_number(tg.fit.params[0], 10) + "*log(1+" + format_number(tg.fit.params[1], 10) + "/x)";
      if (tg.law == MassLaw::log_corrected) law += "*(1+" + format_number(tg.fit.params[2], 10) + "/x)";
      pL.functions.push_back(law + " with lines dt 2 lc " + std::to_string(c) + " title 'fit'");
    }
    if (rows.empty()) continue;
    for (SlopeMethod m : kSlopeMethods) {
      if (!tg.has(m)) continue;
      const int k = method_index(m);
      Plot::Series stl{method_title(tg.label, m), {}}, stp{method_title(tg.label, m), {}};
      Plot::Series ttl{method_title(tg.label, m) + ", stat + sys", {}, true}, ttp = ttl;
      for (const PointNumbers& r : rows) {
        if (std::isfinite(r.over_TL[k].v)) stl.points.push_back({r.t->mu, r.over_TL[k].v, r.over_TL[k].e});
        if (std::isfinite(r.over_TP[k].v)) stp.points.push_back({r.t->mu, r.over_TP[k].v, r.over_TP[k].e});
        if (std::isfinite(r.over_TL[k].total())) ttl.points.push_back({r.t->mu, r.over_TL[k].v, r.over_TL[k].total()});
        if (std::isfinite(r.over_TP[k].total())) ttp.points.push_back({r.t->mu, r.over_TP[k].v, r.over_TP[k].total()});
      }
      pTL.series.insert(pTL.series.end(), {stl, ttl});
      pTP.series.insert(pTP.series.end(), {stp, ttp});
    }
    out.markdown +=
        "\n  | M/m | T_eff/T_L (fit) | T_eff/T_L (model-free) | T_eff/T_P (fit) | T_eff/T_P (model-free) |\n"
        "  |---|---|---|---|---|\n";
    for (const PointNumbers& r : rows) {
      const TeffPoint& t = *r.t;
      csv << csv_line({tg.alpha,       tg.alpha_p,     t.mu,           t.L_star.v,     t.L_star.e,     r.slope[0].v,
                       r.slope[0].e,   r.teff[0].v,    r.teff[0].e,    r.over_TL[0].v, r.over_TL[0].e, r.over_TP[0].v,
                       r.over_TP[0].e, r.slope[1].v,   r.slope[1].e,   r.teff[1].v,    r.teff[1].e,    r.over_TL[1].v,
                       r.over_TL[1].e, r.over_TP[1].v, r.over_TP[1].e, r.slope[0].s,   r.teff[0].s,    r.over_TL[0].s,
                       r.over_TP[0].s, r.slope[1].s,   r.teff[1].s,    r.over_TL[1].s, r.over_TP[1].s});
      out.numbers[t.p->name] = {{"dLstar_dmu", both_json(r.slope[0], r.slope[1])},
                                {"Teff_star", both_json(r.teff[0], r.teff[1])},
                                {"Teff_over_TL", both_json(r.over_TL[0], r.over_TL[1])},
                                {"Teff_over_TP", both_json(r.over_TP[0], r.over_TP[1])}};
      out.markdown += "  | " + format_number(t.mu, 6) + " | " + derived_text(r.over_TL[0]) + " | " +
                      derived_text(r.over_TL[1]) + " | " + derived_text(r.over_TP[0]) + " | " +
                      derived_text(r.over_TP[1]) + " |\n";
    }
    out.markdown += "\n";
    nlohmann::json trend_json = {{"alpha", tg.alpha}, {"alpha_p", tg.alpha_p}, {"from_mass_ratio", from}};
    std::string line = "  - T_eff/T_P against ln(M/m), M/m >= " + format_number(from, 6) + " (the research: flat):";
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      if (!std::isfinite(trend[k].v)) continue;
      const char* key = slope_method_key(m);
      trend_json["slope"][key] = vst(trend[k]);
      trend_json["deviation_se"][key] = trend[k].v / trend[k].e;
      trend_json["verdict"][key] = verdict_json(verdict[k]);
      line += std::string(" ") + slope_method_label(m) + " slope " + derived_text(trend[k]) + ": " +
              verdict_text(verdict[k]) + ";";
      conclusion += verdict_line(tg.label, m, trend[k], verdict[k]);
    }
    if (trend_json.contains("slope")) {
      out.numbers["trends"].push_back(trend_json);
      out.markdown += line + "\n";
    }
    const MethodBias check = method_check_of(d, tg, out);
    out.markdown += "  - " + teff_bias_text(check) + "\n";
    if (trend_json.contains("slope"))
      conclusion += " " + tg.label + ": the result rests on " + resting_text(check, &StandInCheck::trend) + ".";
  }
  out.markdown += "\n**The research's conclusion, T_eff/T_P flat in M/m** (for M/m >= " + format_number(from, 6) +
                  ", as the research claims it for large M/m: the slope of T_eff/T_P against ln(M/m) within " +
                  format_number(kFlatMargin, 2) + " of 0 at two total errors):" + conclusion + "\n";
  add_plot_files(out, csv.str(), {pL, pTL, pTP});
}

namespace {

// b's straight line and its curvature for one alpha_P and method, from the groups' b.
struct PlateauLine {
  Value intercept, slope, curvature;  // curvature: the parabola's largest departure from its chord / mean b
  FitResult line;                     // (main groups)
  Verdict verdict;
};

// b = c0 + c1 x (x = 1 - alpha^2) and, with three or more alphas, the parabola's departure.
PlateauLine plateau_line(const std::vector<TeffAnalysis>& groups, SlopeMethod m, double from) {
  const auto points = [from](const std::vector<const TeffGroup*>& gs, SlopeMethod k, std::vector<double>& x,
                             std::vector<double>& y, std::vector<double>& e) {
    for (const TeffGroup* g : gs) {
      const Value b = g->has(k) ? plateau(*g, from, k) : kNone;
      if (!(std::isfinite(b.v) && std::isfinite(b.e) && b.e > 0)) return false;
      x.push_back(1 - g->alpha * g->alpha), y.push_back(b.v), e.push_back(b.e);
    }
    return x.size() >= 2;
  };
  const auto parameter = [&](int which) -> GroupsQuantity {
    return [&, which](const std::vector<const TeffGroup*>& gs, SlopeMethod k) {
      std::vector<double> x, y, e;
      if (!points(gs, k, x, y, e)) return kNone;
      const FitResult f = inflated(fit_line(x, y, e));
      return Value{f.params[which], f.error(which)};
    };
  };
  const GroupsQuantity curvature = [&](const std::vector<const TeffGroup*>& gs, SlopeMethod k) {
    std::vector<double> x, y, e;
    if (!points(gs, k, x, y, e) || x.size() < 3) return kNone;
    const FitResult f = inflated(fit_parabola(x, y, e));
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    const double mid = (*lo + *hi) / 2, span2 = (*hi - *lo) * (*hi - *lo) / 4;
    const double mean_b = std::abs(f.params[0] + f.params[1] * mid + f.params[2] * mid * mid);
    return Value{f.params[2] * span2 / mean_b, f.error(2) * span2 / mean_b};
  };
  PlateauLine out;
  out.intercept = with_systematic(groups, m, parameter(0));
  out.slope = with_systematic(groups, m, parameter(1));
  out.curvature = with_systematic(groups, m, curvature);
  std::vector<const TeffGroup*> main;
  for (const TeffAnalysis& a : groups) main.push_back(&a.main);
  std::vector<double> x, y, e;
  if (points(main, m, x, y, e)) out.line = inflated(fit_line(x, y, e));
  out.verdict = judge(out.curvature.v, out.curvature.e, out.curvature.s, 0, kLineMargin);
  return out;
}

// " The verdict is the same with both derivatives (α_P = ...)." where it is: then it rests on
// neither alone, checked or not.
std::string same_verdicts(const std::map<double, std::vector<VerdictKind>>& verdicts) {
  std::string same;
  for (const auto& [ap, kinds] : verdicts)
    if (kinds.size() == 2 && kinds[0] == kinds[1])
      same += (same.empty() ? "" : ", ") + std::string("α_P = ") + format_number(ap, 6) + ": " + verdict_key(kinds[0]);
  return same.empty() ? ""
                      : " The verdict is the same with both derivatives (" + same + "), so it rests on neither alone.";
}

}  // namespace

void figure_plateau(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  std::ostringstream csv;
  csv << "alpha,alpha_p,one_minus_alpha2,b,b_error,b_model_free,b_model_free_error,b_systematic,"
         "b_model_free_systematic\n";
  const std::vector<TeffAnalysis> analyses = analyses_of(d, out);
  std::map<double, std::vector<TeffAnalysis>> by_alpha_p;            // groups with a plateau, per alpha_P
  std::map<double, std::vector<std::array<Value, 2>>> b_by_alpha_p;  // and their b, by method
  std::string resting;  // which derivative each group's b rests on (the method check)
  for (const TeffAnalysis& a : analyses) {
    const TeffGroup& tg = a.main;
    out.numbers["fits"].push_back(fit_json(tg));
    if (!tg.ok) out.warnings.push_back("fig9: " + tg.label + ": " + fit_text(tg));
    const std::array<Value, 2> b = by_method([&](SlopeMethod m) { return plateau_of(a, m, from); });
    if (!std::isfinite(b[0].v) && !std::isfinite(b[1].v)) continue;
    by_alpha_p[tg.alpha_p].push_back(a);
    b_by_alpha_p[tg.alpha_p].push_back(b);
    resting += " " + tg.label + ": " + resting_text(method_check_of(d, tg, out), &StandInCheck::plateau) + ".";
    const double x = 1 - tg.alpha * tg.alpha;
    csv << csv_line({tg.alpha, tg.alpha_p, x, b[0].v, b[0].e, b[1].v, b[1].e, b[0].s, b[1].s});
    out.numbers["plateaus"].push_back({{"alpha", tg.alpha}, {"alpha_p", tg.alpha_p}, {"b", both_json(b[0], b[1])}});
    out.markdown += "- " + tg.label + ": b = " + derived_text(b[0]) + " (fit), " + derived_text(b[1]) +
                    " (model-free), M/m >= " + format_number(from, 6) + "; " + fit_text(tg) + "\n";
  }
  Plot p("fig9_plateau.png", "plateau b of T_{eff}/T_P against 1 - α^2 (bars: stat, stat + sys)", "1 - α^2", "b");
  std::map<double, nlohmann::json> lines;               // per alpha_P
  std::map<double, std::vector<VerdictKind>> verdicts;  // per alpha_P, by method
  std::string conclusion;
  int c = 0;
  for (SlopeMethod m : kSlopeMethods) {
    for (const auto& [ap, groups] : by_alpha_p) {
      Plot::Series s{method_title("α_P = " + format_number(ap, 6), m), {}}, st{s.label + ", stat + sys", {}, true};
      for (std::size_t g = 0; g < groups.size(); ++g) {
        const Value& b = b_by_alpha_p[ap][g][method_index(m)];
        const double x = 1 - groups[g].main.alpha * groups[g].main.alpha;
        if (!std::isfinite(b.v)) continue;
        s.points.push_back({x, b.v, b.e});
        if (std::isfinite(b.total())) st.points.push_back({x, b.v, b.total()});
      }
      std::sort(s.points.begin(), s.points.end());
      std::sort(st.points.begin(), st.points.end());
      p.series.insert(p.series.end(), {s, st});
      ++c;
      const PlateauLine pl = plateau_line(groups, m, from);
      if (!pl.line.converged) continue;
      const FitResult& f = pl.line;
      p.functions.push_back(format_number(f.params[0], 10) + "+" + format_number(f.params[1], 10) +
                            "*x with lines dt 2 lc " + std::to_string(c) + " title " +
                            gp_quote(method_title("line, α_P = " + format_number(ap, 6), m)));
      out.markdown += "- straight line, α_P = " + format_number(ap, 6) + ", " + slope_method_label(m) +
                      ": b = c0 + c1 (1 - α²) with c0 = " + derived_text(pl.intercept) +
                      ", c1 = " + derived_text(pl.slope) + ", chi2/dof = " + format_number(f.chi2, 4) + "/" +
                      std::to_string(f.dof) +
                      "; the parabola's departure from it / mean b = " + derived_text(pl.curvature) + "\n";
      nlohmann::json& line = lines[ap];
      const char* key = slope_method_key(m);
      line["alpha_p"] = ap;
      line["intercept"][key] = vst(pl.intercept);
      line["slope"][key] = vst(pl.slope);
      line["covariance"][key] = f.covariance;
      line["chi2"][key] = f.chi2;
      line["dof"][key] = f.dof;
      line["curvature"][key] = vst(pl.curvature);
      line["verdict"][key] = verdict_json(pl.verdict);
      conclusion += verdict_line("α_P = " + format_number(ap, 6), m, pl.curvature, pl.verdict);
      verdicts[ap].push_back(pl.verdict.kind);
    }
  }
  if (!conclusion.empty())
    out.markdown +=
        "\n**The research's conclusion, b linear in 1 - α²** (the parabola through the b's departs from "
        "its chord by less than " +
        format_number(100 * kLineMargin, 2) + "% of the mean b, at two total errors):" + conclusion +
        "\n\nThe b's, and so their line, rest on:" + resting + same_verdicts(verdicts) + "\n";
  for (auto& [ap, line] : lines) out.numbers["line_fits"].push_back(line);
  add_plot_files(out, csv.str(), {p});
}

void figure_kappa(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  Plot pk("fig10_kappa.png", "κ = -(m/L) dL/dM against M/m (fit and model-free dL/dM; bars: stat, stat + sys)", "M/m",
          "κ");
  pk.logx = true;
  pk.logy = true;
  Plot pr("fig10_ratio.png", "σ_Z^2 m g_0/(L b T_P) against M/m", "M/m", "σ_Z^2 m g_0 / (L b T_P)");
  pr.logx = true;
  pr.logy = true;
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,kappa,kappa_error,scaled_variance,scaled_variance_error,b,kappa_model_free,"
         "kappa_model_free_error,scaled_variance_model_free,scaled_variance_model_free_error,b_model_free,"
         "kappa_systematic,kappa_model_free_systematic\n";
  int c = 0;
  bool reference_drawn = false;
  std::string conclusion, checks;
  for (const TeffAnalysis& a : analyses_of(d, out)) {
    const TeffGroup& tg = a.main;
    const std::vector<PointNumbers> rows = point_numbers(a);
    const std::array<Value, 2> b = by_method([&](SlopeMethod m) { return plateau_of(a, m, from); });
    const std::array<Value, 2> slope = by_method([&](SlopeMethod m) { return kappa_slope_of(a, m); });
    // sigma^2 m g0/(L b T_P) = sigma*^2 / (L* b T_P*) in scaled units (statistical errors)
    std::vector<std::array<Value, 2>> scaled(rows.size(), {kNone, kNone});
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (int k = 0; k < 2; ++k) {
        const TeffPoint& t = *rows[i].t;
        if (!std::isfinite(rows[i].kappa[k].v)) continue;
        const double v = t.sigma_star.v * t.sigma_star.v / (t.L_star.v * b[k].v * t.TP.v);
        const double e =
            v * std::sqrt(std::pow(2 * t.sigma_star.e / t.sigma_star.v, 2) + std::pow(t.L_star.e / t.L_star.v, 2) +
                          std::pow(t.TP.e / t.TP.v, 2) + std::pow(b[k].e / b[k].v, 2));
        scaled[i][k] = {v, e};
      }

    // writing
    out.numbers["fits"].push_back(fit_json(tg));
    out.markdown += "- " + tg.label + ": " + fit_text(tg) + "\n";
    nlohmann::json slope_json = {{"alpha", tg.alpha}, {"alpha_p", tg.alpha_p}};
    for (SlopeMethod m : kSlopeMethods) {
      if (!tg.has(m)) continue;
      const int k = method_index(m);
      Plot::Series sk{method_title(tg.label, m), {}}, st{method_title(tg.label, m) + ", stat + sys", {}, true},
          sr{method_title(tg.label, m), {}};
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const Value& kappa = rows[i].kappa[k];
        if (!std::isfinite(kappa.v)) continue;
        sk.points.push_back({rows[i].t->mu, kappa.v, kappa.e});
        if (std::isfinite(kappa.total())) st.points.push_back({rows[i].t->mu, kappa.v, kappa.total()});
        if (std::isfinite(scaled[i][k].v)) sr.points.push_back({rows[i].t->mu, scaled[i][k].v, scaled[i][k].e});
      }
      pk.series.insert(pk.series.end(), {sk, st});
      pr.series.push_back(sr);
      ++c;
      const FitResult f = kappa_power_law(tg, m);
      if (!f.converged) continue;
      const char* key = slope_method_key(m);
      const Verdict verdict = judge(slope[k].v, slope[k].e, slope[k].s, kKappaExponent, kKappaMargin);
      out.markdown += "  - log-log slope of κ against M/m (" + std::string(slope_method_label(m)) +
                      "): " + derived_text(slope[k]) + " (power law: -0.75), chi2/dof = " + format_number(f.chi2, 4) +
                      "/" + std::to_string(f.dof) + "\n";
      slope_json["slope"][key] = vst(slope[k]);
      slope_json["chi2"][key] = f.chi2;
      slope_json["dof"][key] = f.dof;
      slope_json["deviation_se_from_three_quarters"][key] = (slope[k].v - kKappaExponent) / slope[k].e;
      slope_json["verdict"][key] = verdict_json(verdict);
      conclusion += verdict_line(tg.label, m, slope[k], verdict);
      pk.functions.push_back(format_number(std::exp(f.params[0]), 10) + "*x**(" + format_number(f.params[1], 10) +
                             ") with lines dt 3 lc " + std::to_string(c) + " title " +
                             gp_quote(method_title("power law", m)));
    }
    if (slope_json.contains("slope")) out.numbers["kappa_slopes"].push_back(slope_json);
    const MethodBias check = method_check_of(d, tg, out);
    checks += "\n- " + tg.label + ": " + method_check_text(check);
    if (!conclusion.empty())
      conclusion += " " + tg.label + ": the result rests on " + resting_text(check, &StandInCheck::kappa_slope) + ".";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const PointNumbers& r = rows[i];
      const TeffPoint& t = *r.t;
      csv << csv_line({tg.alpha, tg.alpha_p, t.mu, r.kappa[0].v, r.kappa[0].e, scaled[i][0].v, scaled[i][0].e, b[0].v,
                       r.kappa[1].v, r.kappa[1].e, scaled[i][1].v, scaled[i][1].e, b[1].v, r.kappa[0].s, r.kappa[1].s});
      out.numbers[t.p->name] = {{"kappa", both_json(r.kappa[0], r.kappa[1])},
                                {"scaled_variance", {{"fit", ve(scaled[i][0])}, {"model_free", ve(scaled[i][1])}}}};
    }
    if (!reference_drawn && !rows.empty() && tg.local.ok) {
      const PointNumbers& mid = rows[rows.size() / 2];
      if (std::isfinite(mid.kappa[1].v)) {
        pk.functions.push_back(format_number(mid.kappa[1].v * std::pow(mid.t->mu, 0.75), 10) +
                               "*x**(-0.75) with lines dt 2 lc rgb 'black' title '(M/m)^{-3/4}'");
        reference_drawn = true;
      }
    }
  }
  if (!conclusion.empty())
    out.markdown +=
        "\n**The research's conclusion, κ ∝ (M/m)^(-3/4)** (as a guide for the eye over the plan's "
        "masses: the log-log slope within " +
        format_number(kKappaMargin, 2) + " of -3/4 at two total errors):" + conclusion + "\n";
  if (!checks.empty()) out.markdown += "\n" + checks.substr(1) + "\n";
  add_plot_files(out, csv.str(), {pk, pr});
}

namespace {

// The equilibrium check's joint test of T_eff/T_w = 1 at every mass by one method: chi2 of
// the deviations with their statistical covariance plus the systematic errors as one shift of
// every point (a derivative's bias moves them together), against its 95% quantile.
struct JointCheck {
  double chi2 = std::nan("");
  int dof = 0;
  double limit = std::nan("");
  bool pass = false;
};

JointCheck joint_check(const TeffGroup& tg, const std::vector<PointNumbers>& rows, SlopeMethod m) {
  JointCheck j;
  const int k = method_index(m);
  if (!tg.has(m)) return j;
  const std::vector<std::vector<double>> stat = teff_covariance(tg, m);
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (std::isfinite(rows[i].teff[k].v) && std::isfinite(rows[i].teff[k].s)) idx.push_back(i);
  if (idx.empty()) return j;
  std::vector<double> r;
  std::vector<std::vector<double>> cov(idx.size(), std::vector<double>(idx.size()));
  for (std::size_t a = 0; a < idx.size(); ++a) {
    r.push_back(rows[idx[a]].teff[k].v - 1);
    for (std::size_t b = 0; b < idx.size(); ++b)
      cov[a][b] = stat[idx[a]][idx[b]] + rows[idx[a]].teff[k].s * rows[idx[b]].teff[k].s;
  }
  const auto [chi2, rank] = chi2_correlated(r, cov);
  j.chi2 = chi2;
  j.dof = rank;
  j.limit = chi2_quantile_95(rank);
  j.pass = rank > 0 && chi2 <= j.limit;
  return j;
}

}  // namespace

void figure_fdt(const SweepData& d, FigureOutput& out) {
  Plot p("fdt_Teff.png", "equilibrium: T_{eff}/T_w, T_P/T_w, T_L/T_w (all 1; bars: stat, stat + sys)", "M/m",
         "temperature / T_w");
  p.logx = true;
  p.functions = {"1 with lines dt 2 lc rgb 'black' title 'T_w'"};
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,Teff_over_Tw,Teff_error,TP_over_Tw,TP_error,TL_over_Tw,TL_error,deviation_se,"
         "Teff_over_Tw_model_free,Teff_model_free_error,deviation_se_model_free,Teff_systematic,"
         "Teff_model_free_systematic\n";
  bool all_ok[2] = {true, true};
  std::string resting;  // which derivative the check rests on (the method check)
  for (const TeffAnalysis& a : analyses_of(d, out)) {
    const TeffGroup& tg = a.main;
    const std::vector<PointNumbers> rows = point_numbers(a);
    const JointCheck joint[2] = {joint_check(tg, rows, SlopeMethod::fit),
                                 joint_check(tg, rows, SlopeMethod::model_free)};

    // writing
    out.markdown += "- " + fit_text(tg) + "\n";
    out.numbers["fits"].push_back(fit_json(tg));
    for (SlopeMethod m : kSlopeMethods) all_ok[method_index(m)] &= tg.has(m) && joint[method_index(m)].pass;
    Plot::Series se[2] = {{"T_{eff}/T_w (fit)", {}}, {"T_{eff}/T_w (model-free)", {}}},
                 st[2] = {{"T_{eff}/T_w (fit), stat + sys", {}, true},
                          {"T_{eff}/T_w (model-free), stat + sys", {}, true}},
                 sp{"T_P/T_w", {}}, sl{"T_L/T_w", {}};
    out.markdown +=
        "\n| M/m | T_eff/T_w (fit) | dev/total | T_eff/T_w (model-free) | dev/total | T_P/T_w | T_L/T_w "
        "|\n|---|---|---|---|---|---|---|\n";
    for (const PointNumbers& r : rows) {
      const TeffPoint& t = *r.t;
      double dev[2], dev_total[2];
      bool ok[2];
      std::string cells;
      for (SlopeMethod m : kSlopeMethods) {
        const int k = method_index(m);
        const Value te = r.teff[k];
        dev[k] = (te.v - 1) / te.e;
        dev_total[k] = (te.v - 1) / te.total();
        ok[k] = std::abs(dev_total[k]) < 3 && te.e < 0.05;  // (false for NaN)
        all_ok[k] = all_ok[k] && ok[k];
        if (std::isfinite(te.v)) se[k].points.push_back({t.mu, te.v, te.e});
        if (std::isfinite(te.total())) st[k].points.push_back({t.mu, te.v, te.total()});
        cells += " | " + derived_text(te) + " | " + format_number(dev_total[k], 2);
      }
      sp.points.push_back({t.mu, t.TP.v, t.TP.e});
      sl.points.push_back({t.mu, t.TL.v, t.TL.e});
      csv << csv_line({tg.alpha, tg.alpha_p, t.mu, r.teff[0].v, r.teff[0].e, t.TP.v, t.TP.e, t.TL.v, t.TL.e, dev[0],
                       r.teff[1].v, r.teff[1].e, dev[1], r.teff[0].s, r.teff[1].s});
      out.markdown += "| " + format_number(t.mu, 6) + cells + " | " + format_value_error(t.TP.v, t.TP.e) + " | " +
                      format_value_error(t.TL.v, t.TL.e) + " |\n";
      out.numbers[t.p->name] = {
          {"Teff_over_Tw", both_json(r.teff[0], r.teff[1])},
          {"deviation_se", {{"fit", finite_or_null(dev[0])}, {"model_free", finite_or_null(dev[1])}}},
          {"deviation_total", {{"fit", finite_or_null(dev_total[0])}, {"model_free", finite_or_null(dev_total[1])}}},
          {"TP_over_Tw", ve(t.TP)},
          {"TL_over_Tw", ve(t.TL)},
          {"pass", {{"fit", ok[0]}, {"model_free", ok[1]}}}};
    }
    for (SlopeMethod m : kSlopeMethods) {
      const JointCheck& j = joint[method_index(m)];
      out.numbers["joint"].push_back({{"alpha", tg.alpha},
                                      {"alpha_p", tg.alpha_p},
                                      {"method", slope_method_key(m)},
                                      {"chi2", finite_or_null(j.chi2)},
                                      {"dof", j.dof},
                                      {"limit_95", finite_or_null(j.limit)},
                                      {"pass", j.pass}});
      out.markdown +=
          std::string("\nJoint test, ") + slope_method_label(m) + ": chi2 = " + format_number(j.chi2, 3) + " over " +
          std::to_string(j.dof) + " masses (95% limit " + format_number(j.limit, 3) +
          ", statistical covariance plus the systematic errors as one shift): " + (j.pass ? "pass" : "FAIL") + "\n";
    }
    p.series = {se[0], st[0], se[1], st[1], sp, sl};
    const MethodBias check = method_check_of(d, tg, out);
    out.markdown += "\n" + teff_bias_text(check) + "\n";
    resting += " " + tg.label + ": " + teff_resting_text(check) + ".";
  }
  out.numbers["pass"] = {{"fit", all_ok[0]}, {"model_free", all_ok[1]}};
  out.markdown +=
      "\nFluctuation-dissipation check (|T_eff/T_w - 1| < 3 total errors and a statistical error < 5% at every M/m, "
      "and the joint test): fit-based " +
      std::string(all_ok[0] ? "**pass**" : "**FAIL**") + ", model-free " + (all_ok[1] ? "**pass**" : "**FAIL**") +
      ". The check rests on" + (resting.empty() ? " neither derivative (no group)." : resting) + "\n";
  add_plot_files(out, csv.str(), {p});
}

}  // namespace vp
