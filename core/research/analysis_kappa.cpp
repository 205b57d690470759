// fig10 (the research's Fig. 9): each group's kappa = -(1/L*) dL*/dmu by both derivatives,
// the scaled variance sigma_Z^2 m g0/(L b T_P), and kappa's log-log slope. It first computes
// its numbers (kappa_figure_numbers), then writes them (CSV, report, JSON, plots).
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

// The research's claim: kappa ~ (M/m)^(-3/4) "as a guide for the eye". Its margin
// (docs/OUTPUT.md, "Verdicts"): over a decade, the log-log slope within 0.1 of -3/4 (a factor
// 10^0.1 = 1.26 over the decade).
constexpr double kKappaMargin = 0.1;
constexpr double kKappaExponent = -0.75;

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

// fig10's numbers for one group: its points' kappa and scaled variance, its plateau b, the
// log-log slope of kappa with the power law's fit and the verdict, by method; the method check.
struct KappaFigureGroup : AnalysedGroup {
  std::vector<std::array<Value, 2>> scaled;  // sigma_Z^2 m g0/(L b T_P) per row, by method (stat errors)
  std::array<Value, 2> b, slope;
  std::array<FitResult, 2> power_law;
  std::array<Verdict, 2> verdict;
  MethodBias check;
};

// sigma^2 m g0/(L b T_P) = sigma*^2 / (L* b T_P*) in scaled units, with its statistical error.
Value scaled_variance(const TeffPoint& t, const Value& b) {
  const double v = t.sigma_star.v * t.sigma_star.v / (t.L_star.v * b.v * t.TP.v);
  const double e =
      v * std::sqrt(std::pow(2 * t.sigma_star.e / t.sigma_star.v, 2) + std::pow(t.L_star.e / t.L_star.v, 2) +
                    std::pow(t.TP.e / t.TP.v, 2) + std::pow(b.e / b.v, 2));
  return {v, e};
}

std::vector<KappaFigureGroup> kappa_figure_numbers(const SweepData& d, double from, FigureOutput& out) {
  return figure_groups<KappaFigureGroup>(d, out, [&](KappaFigureGroup& g) {
    g.b = by_method([&](SlopeMethod m) { return plateau_of(g.analysis, m, from); });
    g.slope = by_method([&](SlopeMethod m) { return kappa_slope_of(g.analysis, m); });
    g.scaled.assign(g.rows.size(), {kNoValue, kNoValue});
    for (std::size_t r = 0; r < g.rows.size(); ++r)
      for (int k = 0; k < 2; ++k)
        if (std::isfinite(g.rows[r].kappa[k].v)) g.scaled[r][k] = scaled_variance(*g.rows[r].t, g.b[k]);
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      if (!g.analysis.main.has(m)) continue;
      g.power_law[k] = kappa_power_law(g.analysis.main, m);
      g.verdict[k] = judge(g.slope[k].v, g.slope[k].e, g.slope[k].s, kKappaExponent, kKappaMargin);
    }
    g.check = method_check_of(d, g.analysis.main, out);
  });
}

// kappa and the scaled variance against M/m, with the power laws and a (M/m)^(-3/4) line
// through the first group's middle point (fig10_*.png).
std::vector<Plot> kappa_plots(const std::vector<KappaFigureGroup>& groups) {
  Plot pk("fig10_kappa.png", "κ = -(m/L) dL/dM against M/m (fit and model-free dL/dM; bars: stat, stat + sys)", "M/m",
          "κ");
  pk.logx = true;
  pk.logy = true;
  Plot pr("fig10_ratio.png", "σ_Z^2 m g_0/(L b T_P) against M/m", "M/m", "σ_Z^2 m g_0 / (L b T_P)");
  pr.logx = true;
  pr.logy = true;
  int c = 0;
  bool reference_drawn = false;
  for (const KappaFigureGroup& g : groups) {
    const TeffGroup& tg = g.analysis.main;
    for (SlopeMethod m : kSlopeMethods) {
      if (!tg.has(m)) continue;
      const int k = method_index(m);
      Plot::Series sk{method_title(tg.label, m), {}}, st{method_title(tg.label, m) + ", stat + sys", {}, true},
          sr{method_title(tg.label, m), {}};
      for (std::size_t i = 0; i < g.rows.size(); ++i) {
        const Value& kappa = g.rows[i].kappa[k];
        if (!std::isfinite(kappa.v)) continue;
        sk.points.push_back({g.rows[i].t->mu, kappa.v, kappa.e});
        if (std::isfinite(kappa.total())) st.points.push_back({g.rows[i].t->mu, kappa.v, kappa.total()});
        if (std::isfinite(g.scaled[i][k].v)) sr.points.push_back({g.rows[i].t->mu, g.scaled[i][k].v, g.scaled[i][k].e});
      }
      pk.series.insert(pk.series.end(), {sk, st});
      pr.series.push_back(sr);
      ++c;
      const FitResult& f = g.power_law[k];
      if (!f.converged) continue;
      pk.functions.push_back(format_number(std::exp(f.params[0]), 10) + "*x**(" + format_number(f.params[1], 10) +
                             ") with lines dt 3 lc " + std::to_string(c) + " title " +
                             gp_quote(method_title("power law", m)));
    }
    if (!reference_drawn && !g.rows.empty() && tg.local.ok) {
      const PointNumbers& mid = g.rows[g.rows.size() / 2];
      if (std::isfinite(mid.kappa[1].v)) {
        pk.functions.push_back(format_number(mid.kappa[1].v * std::pow(mid.t->mu, 0.75), 10) +
                               "*x**(-0.75) with lines dt 2 lc rgb 'black' title '(M/m)^{-3/4}'");
        reference_drawn = true;
      }
    }
  }
  return {pk, pr};
}

// One group's lines of the report, its CSV rows and JSON; its parts of the conclusion and checks.
void write_kappa_group(const KappaFigureGroup& g, std::ostringstream& csv, std::string& conclusion, std::string& checks,
                       FigureOutput& out) {
  const TeffGroup& tg = g.analysis.main;
  out.numbers["fits"].push_back(fit_json(tg));
  out.markdown += "- " + tg.label + ": " + fit_text(tg) + "\n";
  nlohmann::json slope_json = {{"alpha", tg.alpha}, {"alpha_p", tg.alpha_p}};
  for (SlopeMethod m : kSlopeMethods) {
    const int k = method_index(m);
    const FitResult& f = g.power_law[k];
    if (!tg.has(m) || !f.converged) continue;
    const char* key = slope_method_key(m);
    out.markdown += "  - log-log slope of κ against M/m (" + std::string(slope_method_label(m)) +
                    "): " + derived_text(g.slope[k]) + " (power law: -0.75), chi2/dof = " + format_number(f.chi2, 4) +
                    "/" + std::to_string(f.dof) + "\n";
    slope_json["slope"][key] = vst(g.slope[k]);
    slope_json["chi2"][key] = f.chi2;
    slope_json["dof"][key] = f.dof;
    slope_json["deviation_se_from_three_quarters"][key] = (g.slope[k].v - kKappaExponent) / g.slope[k].e;
    slope_json["verdict"][key] = verdict_json(g.verdict[k]);
    conclusion += verdict_line(tg.label, m, g.slope[k], g.verdict[k]);
  }
  if (slope_json.contains("slope")) out.numbers["kappa_slopes"].push_back(slope_json);
  checks += "\n- " + tg.label + ": " + method_check_text(g.check);
  if (!conclusion.empty())
    conclusion += " " + tg.label + ": the result rests on " + resting_text(g.check, &StandInCheck::kappa_slope) + ".";
  for (std::size_t i = 0; i < g.rows.size(); ++i) {
    const PointNumbers& r = g.rows[i];
    csv << csv_row(kKappaColumns, KappaRow{tg, r, g.scaled[i], g.b});
    out.numbers[r.t->p->name] = {
        {"kappa", both_json(r.kappa[0], r.kappa[1])},
        {"scaled_variance", {{"fit", ve(g.scaled[i][0])}, {"model_free", ve(g.scaled[i][1])}}}};
  }
}

}  // namespace

void figure_kappa(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  const std::vector<KappaFigureGroup> groups = kappa_figure_numbers(d, from, out);
  std::ostringstream csv;
  csv << csv_header(kKappaColumns);
  std::string conclusion, checks;
  for (const KappaFigureGroup& g : groups) write_kappa_group(g, csv, conclusion, checks, out);
  if (!conclusion.empty())
    out.markdown +=
        "\n**The research's conclusion, κ ∝ (M/m)^(-3/4)** (as a guide for the eye over the plan's "
        "masses: the log-log slope within " +
        format_number(kKappaMargin, 2) + " of -3/4 at two total errors):" + conclusion + "\n";
  if (!checks.empty()) out.markdown += "\n" + checks.substr(1) + "\n";
  add_plot_files(out, csv.str(), kappa_plots(groups));
  out.numbers["csv_columns"] = csv_columns_json(kKappaColumns);
}

}  // namespace vp
