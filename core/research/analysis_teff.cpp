// The effective temperature's figures (8-10): each group's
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
#include "core/research/teff_figure_parts.hpp"
#include "core/research/verdict.hpp"

namespace vp {

namespace {

// The margins of the research's claims (docs/OUTPUT.md, "Verdicts"): what its figures could
// show. T_eff/T_P "independent of M/m" for large M/m: its slope against ln(M/m) under 0.05
// (5% per factor e of M/m); kappa ~ (M/m)^(-3/4) "as a guide for the eye" over a decade: the
// log-log slope within 0.1 of -3/4 (a factor 10^0.1 = 1.26 over the decade); b "linear" in
// 1 - alpha^2: the parabola through the b's departing from its chord by under 5% of the mean b.
constexpr double kFlatMargin = 0.05;
constexpr double kKappaMargin = 0.1;
constexpr double kKappaExponent = -0.75;
constexpr double kLineMargin = 0.05;
}  // namespace

namespace {

// fig8.csv: a row per point of a group.
struct TeffRow {
  const TeffGroup& tg;
  const PointNumbers& r;
};
const std::vector<CsvColumn<TeffRow>> kTeffColumns = {
    {"alpha", "", [](const TeffRow& x) { return x.tg.alpha; }},
    {"alpha_p", "", [](const TeffRow& x) { return x.tg.alpha_p; }},
    {"mass_ratio", "", [](const TeffRow& x) { return x.r.t->mu; }},
    {"L_star", "v_W^2/g0", [](const TeffRow& x) { return x.r.t->L_star.v; }},
    {"L_star_error", "v_W^2/g0", [](const TeffRow& x) { return x.r.t->L_star.e; }},
    {"dLstar_dmu", "v_W^2/g0", [](const TeffRow& x) { return x.r.slope[0].v; }},
    {"dLstar_dmu_error", "v_W^2/g0", [](const TeffRow& x) { return x.r.slope[0].e; }},
    {"Teff_star", "m v_W^2", [](const TeffRow& x) { return x.r.teff[0].v; }},
    {"Teff_star_error", "m v_W^2", [](const TeffRow& x) { return x.r.teff[0].e; }},
    {"Teff_over_TL", "", [](const TeffRow& x) { return x.r.over_TL[0].v; }},
    {"Teff_over_TL_error", "", [](const TeffRow& x) { return x.r.over_TL[0].e; }},
    {"Teff_over_TP", "", [](const TeffRow& x) { return x.r.over_TP[0].v; }},
    {"Teff_over_TP_error", "", [](const TeffRow& x) { return x.r.over_TP[0].e; }},
    {"dLstar_dmu_model_free", "v_W^2/g0", [](const TeffRow& x) { return x.r.slope[1].v; }},
    {"dLstar_dmu_model_free_error", "v_W^2/g0", [](const TeffRow& x) { return x.r.slope[1].e; }},
    {"Teff_star_model_free", "m v_W^2", [](const TeffRow& x) { return x.r.teff[1].v; }},
    {"Teff_star_model_free_error", "m v_W^2", [](const TeffRow& x) { return x.r.teff[1].e; }},
    {"Teff_over_TL_model_free", "", [](const TeffRow& x) { return x.r.over_TL[1].v; }},
    {"Teff_over_TL_model_free_error", "", [](const TeffRow& x) { return x.r.over_TL[1].e; }},
    {"Teff_over_TP_model_free", "", [](const TeffRow& x) { return x.r.over_TP[1].v; }},
    {"Teff_over_TP_model_free_error", "", [](const TeffRow& x) { return x.r.over_TP[1].e; }},
    {"dLstar_dmu_systematic", "v_W^2/g0", [](const TeffRow& x) { return x.r.slope[0].s; }},
    {"Teff_star_systematic", "m v_W^2", [](const TeffRow& x) { return x.r.teff[0].s; }},
    {"Teff_over_TL_systematic", "", [](const TeffRow& x) { return x.r.over_TL[0].s; }},
    {"Teff_over_TP_systematic", "", [](const TeffRow& x) { return x.r.over_TP[0].s; }},
    {"dLstar_dmu_model_free_systematic", "v_W^2/g0", [](const TeffRow& x) { return x.r.slope[1].s; }},
    {"Teff_star_model_free_systematic", "m v_W^2", [](const TeffRow& x) { return x.r.teff[1].s; }},
    {"Teff_over_TL_model_free_systematic", "", [](const TeffRow& x) { return x.r.over_TL[1].s; }},
    {"Teff_over_TP_model_free_systematic", "", [](const TeffRow& x) { return x.r.over_TP[1].s; }},
};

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
  csv << csv_header(kTeffColumns);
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
      pL.functions.push_back(law + " with lines dt 2 lc " + std::to_string(c) + " title " +
                             gp_quote("fit, " + tg.label));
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
      csv << csv_row(kTeffColumns, TeffRow{tg, r});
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
  out.numbers["csv_columns"] = csv_columns_json(kTeffColumns);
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
      const Value b = g->has(k) ? plateau(*g, from, k) : kNoValue;
      if (!(std::isfinite(b.v) && std::isfinite(b.e) && b.e > 0)) return false;
      x.push_back(1 - g->alpha * g->alpha), y.push_back(b.v), e.push_back(b.e);
    }
    return x.size() >= 2;
  };
  const auto parameter = [&](int which) -> GroupsQuantity {
    return [&, which](const std::vector<const TeffGroup*>& gs, SlopeMethod k) {
      std::vector<double> x, y, e;
      if (!points(gs, k, x, y, e)) return kNoValue;
      const FitResult f = inflated(fit_line(x, y, e));
      return Value{f.params[which], f.error(which)};
    };
  };
  const GroupsQuantity curvature = [&](const std::vector<const TeffGroup*>& gs, SlopeMethod k) {
    std::vector<double> x, y, e;
    if (!points(gs, k, x, y, e) || x.size() < 3) return kNoValue;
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

namespace {

// fig9.csv: a row per group with a plateau.
struct PlateauRow {
  const TeffGroup& tg;
  double one_minus_alpha2;
  const std::array<Value, 2>& b;  // by method: fit, model-free
};
const std::vector<CsvColumn<PlateauRow>> kPlateauColumns = {
    {"alpha", "", [](const PlateauRow& x) { return x.tg.alpha; }},
    {"alpha_p", "", [](const PlateauRow& x) { return x.tg.alpha_p; }},
    {"one_minus_alpha2", "", [](const PlateauRow& x) { return x.one_minus_alpha2; }},
    {"b", "", [](const PlateauRow& x) { return x.b[0].v; }},
    {"b_error", "", [](const PlateauRow& x) { return x.b[0].e; }},
    {"b_model_free", "", [](const PlateauRow& x) { return x.b[1].v; }},
    {"b_model_free_error", "", [](const PlateauRow& x) { return x.b[1].e; }},
    {"b_systematic", "", [](const PlateauRow& x) { return x.b[0].s; }},
    {"b_model_free_systematic", "", [](const PlateauRow& x) { return x.b[1].s; }},
};

// fig10.csv: a row per point of a group.
struct KappaRow {
  const TeffGroup& tg;
  const PointNumbers& r;
  const std::array<Value, 2>& scaled;  // sigma_Z^2 m g0/(L b T_P), by method
  const std::array<Value, 2>& b;
};
const std::vector<CsvColumn<KappaRow>> kKappaColumns = {
    {"alpha", "", [](const KappaRow& x) { return x.tg.alpha; }},
    {"alpha_p", "", [](const KappaRow& x) { return x.tg.alpha_p; }},
    {"mass_ratio", "", [](const KappaRow& x) { return x.r.t->mu; }},
    {"kappa", "", [](const KappaRow& x) { return x.r.kappa[0].v; }},
    {"kappa_error", "", [](const KappaRow& x) { return x.r.kappa[0].e; }},
    {"scaled_variance", "", [](const KappaRow& x) { return x.scaled[0].v; }},
    {"scaled_variance_error", "", [](const KappaRow& x) { return x.scaled[0].e; }},
    {"b", "", [](const KappaRow& x) { return x.b[0].v; }},
    {"kappa_model_free", "", [](const KappaRow& x) { return x.r.kappa[1].v; }},
    {"kappa_model_free_error", "", [](const KappaRow& x) { return x.r.kappa[1].e; }},
    {"scaled_variance_model_free", "", [](const KappaRow& x) { return x.scaled[1].v; }},
    {"scaled_variance_model_free_error", "", [](const KappaRow& x) { return x.scaled[1].e; }},
    {"b_model_free", "", [](const KappaRow& x) { return x.b[1].v; }},
    {"kappa_systematic", "", [](const KappaRow& x) { return x.r.kappa[0].s; }},
    {"kappa_model_free_systematic", "", [](const KappaRow& x) { return x.r.kappa[1].s; }},
};

}  // namespace

void figure_plateau(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  std::ostringstream csv;
  csv << csv_header(kPlateauColumns);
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
    csv << csv_row(kPlateauColumns, PlateauRow{tg, x, b});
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
  out.numbers["csv_columns"] = csv_columns_json(kPlateauColumns);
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
  csv << csv_header(kKappaColumns);
  int c = 0;
  bool reference_drawn = false;
  std::string conclusion, checks;
  for (const TeffAnalysis& a : analyses_of(d, out)) {
    const TeffGroup& tg = a.main;
    const std::vector<PointNumbers> rows = point_numbers(a);
    const std::array<Value, 2> b = by_method([&](SlopeMethod m) { return plateau_of(a, m, from); });
    const std::array<Value, 2> slope = by_method([&](SlopeMethod m) { return kappa_slope_of(a, m); });
    // sigma^2 m g0/(L b T_P) = sigma*^2 / (L* b T_P*) in scaled units (statistical errors)
    std::vector<std::array<Value, 2>> scaled(rows.size(), {kNoValue, kNoValue});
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
      csv << csv_row(kKappaColumns, KappaRow{tg, r, scaled[i], b});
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
  out.numbers["csv_columns"] = csv_columns_json(kKappaColumns);
}

}  // namespace vp
