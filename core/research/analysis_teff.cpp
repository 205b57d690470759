// fig8 (the research's Figs. 6 and 7): each group's T_eff by both derivatives of L*(M/m)
// with statistical and systematic errors (core/research/systematic.hpp), against T_L and T_P,
// and the research's plateau of T_eff/T_P at large M/m measured: for each threshold, a
// constant's chi-square, the slope against ln(M/m) and the curvature relative to the plateau.
// It first computes its numbers (teff_figure_numbers), then writes them (CSV, report, JSON, plots).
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

// The research's claim (its Figs. 6 and 7): T_eff/T_P reaches a plateau b at large M/m, which
// says no more than where "large" begins; so at every threshold of kThresholds it is tested as
// stated (a constant over M/m >= threshold, a slope of 0), and how the answer moves is the result.
// fig8.csv: a row per point of a group.
struct TeffRow {
  const TeffGroup& tg;
  const PointNumbers& r;
};
const std::vector<CsvColumn<TeffRow>> kTeffColumns = with_group_columns<TeffRow>({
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
});

}  // namespace

namespace {

// fig8's numbers for one group: its points' derived values, the trend of T_eff/T_P above the
// plateau's threshold with its verdict, by method, and the method check.
// T_eff/T_P over M/m >= a threshold, by method.
struct Constancy {
  double from;
  std::array<int, 2> points;
  std::array<Value, 2> plateau, slope;  // slope against ln(M/m)
  std::array<Value, 2> curvature;       // the parabola's largest departure from its chord, over b
  std::array<Verdict, 2> constant;      // a constant's chi-square (statistical covariance + systematic errors)
  std::array<Verdict, 2> flat;          // slope = 0 on the total error
};

struct TeffFigureGroup : AnalysedGroup {
  std::array<Value, 2> trend;  // at the plan's plateau threshold
  std::array<Verdict, 2> verdict;
  std::vector<Constancy> constancy;  // per threshold of kThresholds
  std::array<Value, 2> plateau;      // b at the plan's threshold
  std::array<std::vector<Difference>, 2> plateau_budget;
  MethodBias check;  // (only for a group with points)
};

// T_eff/T_P in ln(M/m) over M/m >= from: the quadratic term of a parabola (weights from the
// statistical variances), as the parabola's largest departure from its chord over the mean.
Value curvature_of(const TeffGroup& g, SlopeMethod k, double from) {
  if (!g.has(k)) return kNoValue;
  const TeffOverTp p = teff_over_tp_points(g, k, from);
  if (p.idx.size() < 4) return kNoValue;  // (one degree of freedom left)
  std::vector<double> x, err;
  double mean = 0;
  for (std::size_t a = 0; a < p.idx.size(); ++a) {
    x.push_back(std::log(g.points[p.idx[a]].mu));
    err.push_back(std::sqrt(p.cov[a][a]));
    mean += p.r[a] / static_cast<double>(p.idx.size());
  }
  const FitResult f = fit_parabola(x, p.r, err);
  if (!f.converged) return kNoValue;
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double span2 = (*hi - *lo) * (*hi - *lo) / 4;
  return {f.params[2] * span2 / std::abs(mean), f.error(2) * span2 / std::abs(mean)};
}

// A constant through T_eff/T_P over M/m >= from: the chi-square about the generalised mean with
// the statistical covariance and, on the diagonal, each point's systematic error.
Verdict constant_test(const TeffFigureGroup& g, SlopeMethod m, double from) {
  const TeffGroup& tg = g.analysis.main;
  if (!tg.has(m)) return test_form(std::nan(""), 0);
  TeffOverTp p = teff_over_tp_points(tg, m, from);
  if (p.idx.size() < 2) return test_form(std::nan(""), 0);
  for (std::size_t a = 0; a < p.idx.size(); ++a)
    p.cov[a][a] += std::pow(g.rows[p.idx[a]].over_TP[method_index(m)].s, 2);
  for (const auto& row : p.cov)
    for (double c : row)
      if (!std::isfinite(c)) return test_form(std::nan(""), 0);
  return test_form(correlated_mean(p.r, p.cov)[2], static_cast<int>(p.idx.size()) - 1);
}

Constancy constancy_of(const TeffFigureGroup& g, double from) {
  Constancy c{from, {}, {}, {}, {}, {}, {}};
  for (SlopeMethod m : kSlopeMethods) {
    const int k = method_index(m);
    c.points[k] =
        g.analysis.main.has(m) ? static_cast<int>(teff_over_tp_points(g.analysis.main, m, from).idx.size()) : 0;
    c.plateau[k] = plateau_of(g.analysis, m, from);
    c.slope[k] = trend_of(g.analysis, m, from);
    c.curvature[k] = with_systematic(g.analysis, m,
                                     [from](const TeffGroup& tg, SlopeMethod x) { return curvature_of(tg, x, from); });
    c.constant[k] = constant_test(g, m, from);
    c.flat[k] = test_value(c.slope[k].v, c.slope[k].e, c.slope[k].s, 0);
  }
  return c;
}

std::vector<TeffFigureGroup> teff_figure_numbers(const SweepData& d, double from, FigureOutput& out) {
  return figure_groups<TeffFigureGroup>(d, out, [&](TeffFigureGroup& g) {
    if (!g.rows.empty()) g.check = method_check_of(d, g.analysis.main, out);
    add_point_stand_in_biases(g.check, g.analysis, g.rows);
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      std::vector<Difference> trend_budget;
      g.trend[k] =
          with_stand_in_biases(g.analysis, m, trend_quantity(from), g.check, &StandInCheck::trend, trend_budget);
      g.verdict[k] = test_value(g.trend[k].v, g.trend[k].e, g.trend[k].s, 0);
    }
    for (double threshold : kThresholds) g.constancy.push_back(constancy_of(g, threshold));
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      g.plateau[k] = with_stand_in_biases(g.analysis, m, plateau_quantity(from), g.check, &StandInCheck::plateau,
                                          g.plateau_budget[k]);
      // (the thresholds' table carries the same line at the plan's threshold)
      for (Constancy& c : g.constancy)
        if (c.from == from) c.plateau[k] = g.plateau[k];
    }
  });
}

// L* with the fitted law, T_eff/T_L and T_eff/T_P against M/m (fig8_*.png).
std::vector<Plot> teff_plots(const std::vector<TeffFigureGroup>& groups) {
  Plot pL("fig8_fit.png", "L* and the fitted law", "M/m", "L*");
  pL.logx = true;
  Plot pTL("fig8_Teff_over_TL.png", "T_{eff}/T_L against M/m (fit and model-free dL/dM; bars: stat, stat + sys)", "M/m",
           "T_{eff}/T_L");
  pTL.logx = true;
  Plot pTP("fig8_Teff_over_TP.png", "T_{eff}/T_P against M/m (fit and model-free dL/dM; bars: stat, stat + sys)", "M/m",
           "T_{eff}/T_P");
  pTP.logx = true;
  int c = 0;
  for (const TeffFigureGroup& g : groups) {
    const TeffGroup& tg = g.analysis.main;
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
    if (g.rows.empty()) continue;
    for (SlopeMethod m : kSlopeMethods) {
      if (!tg.has(m)) continue;
      const int k = method_index(m);
      Plot::Series stl{method_title(tg.label, m), {}}, stp{method_title(tg.label, m), {}};
      Plot::Series ttl{method_title(tg.label, m) + ", stat + sys", {}, true}, ttp = ttl;
      for (const PointNumbers& r : g.rows) {
        if (std::isfinite(r.over_TL[k].v)) stl.points.push_back({r.t->mu, r.over_TL[k].v, r.over_TL[k].e});
        if (std::isfinite(r.over_TP[k].v)) stp.points.push_back({r.t->mu, r.over_TP[k].v, r.over_TP[k].e});
        if (std::isfinite(r.over_TL[k].total())) ttl.points.push_back({r.t->mu, r.over_TL[k].v, r.over_TL[k].total()});
        if (std::isfinite(r.over_TP[k].total())) ttp.points.push_back({r.t->mu, r.over_TP[k].v, r.over_TP[k].total()});
      }
      pTL.series.insert(pTL.series.end(), {stl, ttl});
      pTP.series.insert(pTP.series.end(), {stp, ttp});
    }
  }
  return {pL, pTL, pTP};
}

nlohmann::json constancy_json(const TeffFigureGroup& g) {
  nlohmann::json all = nlohmann::json::array();
  for (const Constancy& c : g.constancy) {
    nlohmann::json j = {{"from_mass_ratio", c.from}};
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      const char* key = slope_method_key(m);
      j["points"][key] = c.points[k];
      j["plateau"][key] = vst(c.plateau[k]);
      j["slope"][key] = vst(c.slope[k]);
      j["curvature_over_plateau"][key] = vst(c.curvature[k]);
      j["constant_test"][key] = verdict_json(c.constant[k]);
      j["zero_slope_test"][key] = verdict_json(c.flat[k]);
    }
    all.push_back(j);
  }
  return all;
}

// One group's lines of the report, its CSV rows and JSON.
void write_teff_group(const TeffFigureGroup& g, double from, std::ostringstream& csv, FigureOutput& out) {
  const TeffGroup& tg = g.analysis.main;
  out.markdown += "- " + tg.label + ": " + fit_text(tg) + "\n";
  out.numbers["fits"].push_back(fit_json(tg));
  if (g.rows.empty()) return;
  out.markdown +=
      "\n  | M/m | T_eff/T_L (fit) | T_eff/T_L (model-free) | T_eff/T_P (fit) | T_eff/T_P (model-free) |\n"
      "  |---|---|---|---|---|\n";
  for (const PointNumbers& r : g.rows) {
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
  for (SlopeMethod m : kSlopeMethods) {
    const int k = method_index(m);
    if (!std::isfinite(g.trend[k].v)) continue;
    const char* key = slope_method_key(m);
    trend_json["slope"][key] = vst(g.trend[k]);
    trend_json["deviation_total"][key] = finite_or_null(g.trend[k].v / g.trend[k].total());
    trend_json["verdict"][key] = verdict_json(g.verdict[k]);
  }
  trend_json["thresholds"] = constancy_json(g);
  if (trend_json.contains("slope")) out.numbers["trends"].push_back(trend_json);
  out.markdown += "  - " + teff_bias_text(g.check) + "\n";
}

// The claim measured: per group, derivative and threshold, the plateau, a constant's test,
// the slope (and its test against 0) and the curvature, both relative to the plateau.
std::string teff_claims(const std::vector<TeffFigureGroup>& groups, double from) {
  std::string table, resting, budget;
  for (const TeffFigureGroup& g : groups) {
    const TeffGroup& tg = g.analysis.main;
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      if (!tg.has(m)) continue;
      for (const Constancy& c : g.constancy) {
        if (c.points[k] < 2) continue;
        const Value rel_slope = {c.slope[k].v / c.plateau[k].v, c.slope[k].e / c.plateau[k].v,
                                 c.slope[k].s / c.plateau[k].v};
        table += "| " + tg.label + " | " + slope_method_label(m) + " | " + format_number(c.from, 6) + " | " +
                 std::to_string(c.points[k]) + " | " + derived_text(c.plateau[k]) + " | " +
                 verdict_text(c.constant[k]) + " | " + derived_text(rel_slope) + ": " + verdict_text(c.flat[k]) +
                 " | " + (std::isfinite(c.curvature[k].v) ? derived_text(c.curvature[k]) : std::string("n/a")) + " |\n";
      }
    }
    for (SlopeMethod m : kSlopeMethods)
      if (tg.has(m) && std::isfinite(g.plateau[method_index(m)].v))
        budget += "- " + method_title(tg.label, m) + ": b = " + derived_text(g.plateau[method_index(m)]) + "; " +
                  budget_text(g.plateau[method_index(m)], g.plateau_budget[method_index(m)]) + "\n";
    if (!g.rows.empty())
      resting += "- " + tg.label + ": the result rests on " + resting_text(g.check, &StandInCheck::trend) + ".\n";
  }
  if (table.empty()) return "";
  return "\n**The research's claim, T_eff/T_P reaches a plateau b at large M/m** (its Figs. 6 and 7). The research "
         "does not say where \"large\" begins, so each threshold below is tested as stated, at 95%: a constant "
         "through T_eff/T_P over M/m >= threshold (its chi-square with the statistical covariance and each point's "
         "systematic error), and a slope of 0 against ln(M/m) (on the total error). The plateau b, the slope "
         "(per unit of ln(M/m), relative to b) and the curvature (the parabola's largest departure from its chord, "
         "relative to b) are the measurement.\n\n"
         "| group | derivative | M/m >= | points | plateau b | a constant | slope / b, and slope = 0 | curvature / b "
         "|\n|---|---|---|---|---|---|---|---|\n" +
         table + "\nThe plateau's error budget at M/m >= " + format_number(from, 6) + " (" + kBudgetRule +
         "; the threshold's effect is the table's):\n\n" + budget + "\n" + resting;
}

}  // namespace

void figure_teff(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  const std::vector<TeffFigureGroup> groups = teff_figure_numbers(d, from, out);
  std::ostringstream csv;
  csv << csv_header(kTeffColumns);
  for (const TeffFigureGroup& g : groups) write_teff_group(g, from, csv, out);
  out.claims = teff_claims(groups, from);
  add_plot_files(out, csv.str(), teff_plots(groups));
  out.numbers["csv_columns"] = csv_columns_json(kTeffColumns);
}

}  // namespace vp
