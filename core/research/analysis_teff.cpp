// fig8 (the research's Figs. 6 and 7): each group's T_eff by both derivatives of L*(M/m)
// with statistical and systematic errors (core/research/systematic.hpp), against T_L and T_P,
// and the trend of T_eff/T_P at large M/m. It first computes its numbers
// (teff_figure_numbers), then writes them (CSV, report, JSON, plots).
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

// The research's claim: T_eff/T_P "independent of M/m" for large M/m. Its margin
// (docs/OUTPUT.md, "Verdicts"): the slope against ln(M/m) under 0.05 (5% per factor e of M/m).
constexpr double kFlatMargin = 0.05;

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

namespace {

// fig8's numbers for one group: its points' derived values, the trend of T_eff/T_P above the
// plateau's threshold with its verdict, by method, and the method check.
struct TeffFigureGroup : AnalysedGroup {
  std::array<Value, 2> trend;
  std::array<Verdict, 2> verdict;
  MethodBias check;  // (only for a group with points)
};

std::vector<TeffFigureGroup> teff_figure_numbers(const SweepData& d, double from, FigureOutput& out) {
  return figure_groups<TeffFigureGroup>(d, out, [&](TeffFigureGroup& g) {
    g.trend = by_method([&](SlopeMethod m) { return trend_of(g.analysis, m, from); });
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      g.verdict[k] = judge(g.trend[k].v, g.trend[k].e, g.trend[k].s, 0, kFlatMargin);
    }
    if (!g.rows.empty()) g.check = method_check_of(d, g.analysis.main, out);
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

// One group's lines of the report, its CSV rows and JSON; its part of the conclusion.
void write_teff_group(const TeffFigureGroup& g, double from, std::ostringstream& csv, std::string& conclusion,
                      FigureOutput& out) {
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
  std::string line = "  - T_eff/T_P against ln(M/m), M/m >= " + format_number(from, 6) + " (the research: flat):";
  for (SlopeMethod m : kSlopeMethods) {
    const int k = method_index(m);
    if (!std::isfinite(g.trend[k].v)) continue;
    const char* key = slope_method_key(m);
    trend_json["slope"][key] = vst(g.trend[k]);
    trend_json["deviation_se"][key] = g.trend[k].v / g.trend[k].e;
    trend_json["verdict"][key] = verdict_json(g.verdict[k]);
    line += std::string(" ") + slope_method_label(m) + " slope " + derived_text(g.trend[k]) + ": " +
            verdict_text(g.verdict[k]) + ";";
    conclusion += verdict_line(tg.label, m, g.trend[k], g.verdict[k]);
  }
  if (trend_json.contains("slope")) {
    out.numbers["trends"].push_back(trend_json);
    out.markdown += line + "\n";
  }
  out.markdown += "  - " + teff_bias_text(g.check) + "\n";
  if (trend_json.contains("slope"))
    conclusion += " " + tg.label + ": the result rests on " + resting_text(g.check, &StandInCheck::trend) + ".";
}

}  // namespace

void figure_teff(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  const std::vector<TeffFigureGroup> groups = teff_figure_numbers(d, from, out);
  std::ostringstream csv;
  csv << csv_header(kTeffColumns);
  std::string conclusion;
  for (const TeffFigureGroup& g : groups) write_teff_group(g, from, csv, conclusion, out);
  out.markdown += "\n**The research's conclusion, T_eff/T_P flat in M/m** (for M/m >= " + format_number(from, 6) +
                  ", as the research claims it for large M/m: the slope of T_eff/T_P against ln(M/m) within " +
                  format_number(kFlatMargin, 2) + " of 0 at two total errors):" + conclusion + "\n";
  add_plot_files(out, csv.str(), teff_plots(groups));
  out.numbers["csv_columns"] = csv_columns_json(kTeffColumns);
}
}  // namespace vp
