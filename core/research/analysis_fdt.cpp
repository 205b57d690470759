// The exact equilibrium check (fdt): in equilibrium T_eff = T_w at every M/m, by both
// derivatives point by point, averaged over the masses, and jointly (chi2 with the points'
// covariance after each stand-in law's signed biases are removed), with the method check
// saying which derivative the check rests on.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/engine/format.hpp"
#include "core/measure/run_output.hpp"
#include "core/research/figures.hpp"
#include "core/research/fit.hpp"
#include "core/research/teff_figure_parts.hpp"

namespace vp {

namespace {

// The equilibrium check's joint test of T_eff/T_w = 1 at every mass by one method, with the
// derivative's signed bias on one stand-in law (the method check's, mass by mass) removed: the
// chi-square of the corrected deviations with their statistical covariance and, on the
// diagonal, each mass's systematic error and the bias's own error (as every form test of the
// claims: no test rests on the statistical errors alone), against its 95% quantile.
struct JointCheck {
  std::string stand_in;
  double chi2 = std::nan(""), limit = std::nan(""), p = std::nan("");
  int dof = 0;
  bool pass = false;
};

// One test per stand-in law that fits (none where none does).
std::vector<JointCheck> joint_checks(const TeffGroup& tg, const std::vector<PointNumbers>& rows,
                                     const MethodBias& check, SlopeMethod m) {
  std::vector<JointCheck> out;
  const int k = method_index(m);
  if (!tg.has(m)) return out;
  const std::vector<std::vector<double>> stat = teff_covariance(tg, m);
  for (const StandInCheck& c : check.checks) {
    JointCheck j;
    j.stand_in = c.law.formula;
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < tg.points.size() && i < c.slope_bias.size(); ++i)
      if (std::isfinite(rows[i].teff[k].v) && std::isfinite(rows[i].teff[k].s) && std::isfinite(c.slope_bias[i][k].v))
        idx.push_back(i);
    std::vector<double> r;
    std::vector<std::vector<double>> cov(idx.size(), std::vector<double>(idx.size()));
    for (std::size_t a = 0; a < idx.size(); ++a) {
      // T_eff = sigma*^2 / (-slope): a slope off by a relative bias s gives T_eff / (1 + s)
      const double teff = tg.points[idx[a]].by(m).teff.v;
      const Value bias = c.slope_bias[idx[a]][k];
      r.push_back(teff * (1 + bias.v) - 1);
      for (std::size_t b = 0; b < idx.size(); ++b) cov[a][b] = stat[idx[a]][idx[b]];
      cov[a][a] += std::pow(teff * bias.e, 2) + std::pow(rows[idx[a]].teff[k].s, 2);
    }
    if (!idx.empty()) {
      const auto [chi2, rank] = chi2_correlated(r, cov);
      j.chi2 = chi2;
      j.dof = rank;
      j.limit = chi2_quantile_95(rank);
      j.p = chi2_p_value(chi2, rank);
      j.pass = rank > 0 && chi2 <= j.limit;
    }
    out.push_back(j);
  }
  return out;
}

// T_eff/T_w averaged over the masses by one method: weights 1/e^2 from the statistical errors,
// the statistical error from the full covariance, the systematic one the same weights on each
// point's systematic error added linearly (a bias shared by the masses adds up; this bounds
// it whatever the correlation).
Value mean_over_masses(const TeffGroup& tg, const std::vector<PointNumbers>& rows, SlopeMethod m) {
  const int k = method_index(m);
  if (!tg.has(m)) return kNoValue;
  const std::vector<std::vector<double>> stat = teff_covariance(tg, m);
  std::vector<double> w(rows.size(), 0);
  double sum = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (std::isfinite(rows[i].teff[k].v) && rows[i].teff[k].e > 0) sum += w[i] = 1 / std::pow(rows[i].teff[k].e, 2);
  if (!(sum > 0)) return kNoValue;
  Value mean{0, 0, 0};
  double variance = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (w[i] == 0) continue;
    mean.v += w[i] / sum * rows[i].teff[k].v;
    mean.s += w[i] / sum * rows[i].teff[k].s;  // (NaN where any is unknown)
    for (std::size_t j = 0; j < rows.size(); ++j)
      if (w[j] != 0) variance += w[i] * w[j] / (sum * sum) * stat[i][j];
  }
  mean.e = std::sqrt(variance);
  return mean;
}

}  // namespace

namespace {

// fdt.csv: a row per mass; temperatures in units of T_w.
struct FdtRow {
  const TeffGroup& tg;
  const PointNumbers& r;
  const double* deviation;  // (T_eff/T_w - 1) in statistical errors, by method
};
const std::vector<CsvColumn<FdtRow>> kFdtColumns = with_group_columns<FdtRow>({
    {"mass_ratio", "", [](const FdtRow& x) { return x.r.t->mu; }},
    {"Teff_over_Tw", "", [](const FdtRow& x) { return x.r.teff[0].v; }},
    {"Teff_error", "", [](const FdtRow& x) { return x.r.teff[0].e; }},
    {"TP_over_Tw", "", [](const FdtRow& x) { return x.r.t->TP.v; }},
    {"TP_error", "", [](const FdtRow& x) { return x.r.t->TP.e; }},
    {"TL_over_Tw", "", [](const FdtRow& x) { return x.r.t->TL.v; }},
    {"TL_error", "", [](const FdtRow& x) { return x.r.t->TL.e; }},
    {"deviation_se", "statistical errors", [](const FdtRow& x) { return x.deviation[0]; }},
    {"Teff_over_Tw_model_free", "", [](const FdtRow& x) { return x.r.teff[1].v; }},
    {"Teff_model_free_error", "", [](const FdtRow& x) { return x.r.teff[1].e; }},
    {"deviation_se_model_free", "statistical errors", [](const FdtRow& x) { return x.deviation[1]; }},
    {"Teff_systematic", "", [](const FdtRow& x) { return x.r.teff[0].s; }},
    {"Teff_model_free_systematic", "", [](const FdtRow& x) { return x.r.teff[1].s; }},
});

}  // namespace

namespace {

// One point's deviation of T_eff/T_w from 1, by method.
struct FdtDeviation {
  double in_stat[2];   // (T_eff/T_w - 1) in statistical errors
  double in_total[2];  // in total errors
  bool pass[2];        // within 3 total errors, with a statistical error under 5% (false for NaN)
};

// The equilibrium check's numbers for one group: each point's deviation, the joint test, and
// the method check.
struct FdtGroup : AnalysedGroup {
  std::vector<FdtDeviation> deviations;
  std::array<std::vector<JointCheck>, 2> joint;  // by method, per stand-in
  std::array<Value, 2> mean;                     // T_eff/T_w over the masses
  std::array<Verdict, 2> mean_test;              // = 1 on the total error
  MethodBias check;
  bool joint_pass(int k) const {
    return !joint[k].empty() &&
           std::all_of(joint[k].begin(), joint[k].end(), [](const JointCheck& j) { return j.pass; });
  }
};

FdtDeviation fdt_deviation(const PointNumbers& r) {
  FdtDeviation dev;
  for (SlopeMethod m : kSlopeMethods) {
    const int k = method_index(m);
    const Value te = r.teff[k];
    dev.in_stat[k] = (te.v - 1) / te.e;
    dev.in_total[k] = (te.v - 1) / te.total();
    dev.pass[k] = std::abs(dev.in_total[k]) < 3 && te.e < 0.05;
  }
  return dev;
}

std::vector<FdtGroup> fdt_numbers(const SweepData& d, FigureOutput& out) {
  return figure_groups<FdtGroup>(d, out, [&](FdtGroup& g) {
    for (const PointNumbers& r : g.rows) g.deviations.push_back(fdt_deviation(r));
    g.check = method_check_of(d, g.analysis.main, out);
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      g.joint[k] = joint_checks(g.analysis.main, g.rows, g.check, m);
      g.mean[k] = mean_over_masses(g.analysis.main, g.rows, m);
      g.mean_test[k] = test_value(g.mean[k].v, g.mean[k].e, g.mean[k].s, 1);
    }
  });
}

// T_eff/T_w by both methods, T_P/T_w and T_L/T_w against M/m (the last group's; fdt_Teff.png).
Plot fdt_plot(const std::vector<FdtGroup>& groups) {
  Plot p("fdt_Teff.png", "equilibrium: T_{eff}/T_w, T_P/T_w, T_L/T_w (all 1; bars: stat, stat + sys)", "M/m",
         "temperature / T_w");
  p.logx = true;
  p.functions = {"1 with lines dt 2 lc rgb 'black' title 'T_w'"};
  for (const FdtGroup& g : groups) {
    Plot::Series se[2] = {{"T_{eff}/T_w (fit)", {}}, {"T_{eff}/T_w (model-free)", {}}},
                 st[2] = {{"T_{eff}/T_w (fit), stat + sys", {}, true},
                          {"T_{eff}/T_w (model-free), stat + sys", {}, true}},
                 sp{"T_P/T_w", {}}, sl{"T_L/T_w", {}};
    for (const PointNumbers& r : g.rows) {
      const TeffPoint& t = *r.t;
      for (int k = 0; k < 2; ++k) {
        const Value te = r.teff[k];
        if (std::isfinite(te.v)) se[k].points.push_back({t.mu, te.v, te.e});
        if (std::isfinite(te.total())) st[k].points.push_back({t.mu, te.v, te.total()});
      }
      sp.points.push_back({t.mu, t.TP.v, t.TP.e});
      sl.points.push_back({t.mu, t.TL.v, t.TL.e});
    }
    p.series = {se[0], st[0], se[1], st[1], sp, sl};
  }
  return p;
}

// One group's table, CSV rows, JSON and joint tests.
void write_fdt_group(const FdtGroup& g, std::ostringstream& csv, FigureOutput& out) {
  const TeffGroup& tg = g.analysis.main;
  out.markdown += "- " + fit_text(tg) + "\n";
  out.numbers["fits"].push_back(fit_json(tg));
  out.markdown +=
      "\n| M/m | T_eff/T_w (fit) | dev/total | T_eff/T_w (model-free) | dev/total | T_P/T_w | T_L/T_w "
      "|\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < g.rows.size(); ++i) {
    const PointNumbers& r = g.rows[i];
    const FdtDeviation& dev = g.deviations[i];
    const TeffPoint& t = *r.t;
    std::string cells;
    for (int k = 0; k < 2; ++k) cells += " | " + derived_text(r.teff[k]) + " | " + format_number(dev.in_total[k], 2);
    csv << csv_row(kFdtColumns, FdtRow{tg, r, dev.in_stat});
    out.markdown += "| " + format_number(t.mu, 6) + cells + " | " + format_value_error(t.TP.v, t.TP.e) + " | " +
                    format_value_error(t.TL.v, t.TL.e) + " |\n";
    out.numbers[t.p->name] = {
        {"Teff_over_Tw", both_json(r.teff[0], r.teff[1])},
        {"deviation_se", {{"fit", finite_or_null(dev.in_stat[0])}, {"model_free", finite_or_null(dev.in_stat[1])}}},
        {"deviation_total",
         {{"fit", finite_or_null(dev.in_total[0])}, {"model_free", finite_or_null(dev.in_total[1])}}},
        {"TP_over_Tw", ve(t.TP)},
        {"TL_over_Tw", ve(t.TL)},
        {"pass", {{"fit", dev.pass[0]}, {"model_free", dev.pass[1]}}}};
  }
  for (SlopeMethod m : kSlopeMethods) {
    const int k = method_index(m);
    for (const JointCheck& j : g.joint[k])
      out.numbers["joint"].push_back({{"alpha", tg.alpha},
                                      {"alpha_p", tg.alpha_p},
                                      {"method", slope_method_key(m)},
                                      {"stand_in", j.stand_in},
                                      {"chi2", finite_or_null(j.chi2)},
                                      {"dof", j.dof},
                                      {"limit_95", finite_or_null(j.limit)},
                                      {"p", finite_or_null(j.p)},
                                      {"pass", j.pass}});
    out.numbers["mean"].push_back({{"alpha", tg.alpha},
                                   {"alpha_p", tg.alpha_p},
                                   {"method", slope_method_key(m)},
                                   {"Teff_over_Tw", vst(g.mean[k])},
                                   {"test", verdict_json(g.mean_test[k])}});
  }
  out.markdown += "\n" + teff_bias_text(g.check) + "\n";
}

// The exact result measured: T_eff/T_w averaged over the masses, and the joint tests with each
// stand-in's signed biases removed, by method.
std::string fdt_claims(const std::vector<FdtGroup>& groups) {
  std::string text;
  for (const FdtGroup& g : groups)
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      if (!g.analysis.main.has(m)) continue;
      text += "- " + method_title(g.analysis.main.label, m) + ": T_eff/T_w over the masses " + derived_text(g.mean[k]) +
              ", = 1: " + verdict_text(g.mean_test[k]) + ".";
      if (g.joint[k].empty())
        text += " Joint test: n/a (no stand-in law fits, so the derivative's signed bias is unknown).";
      for (const JointCheck& j : g.joint[k])
        text += " Joint test with its bias on " + j.stand_in + " removed: " + verdict_text(test_form(j.chi2, j.dof)) +
                (j.pass ? "" : " (FAIL)") + ".";
      text += "\n";
    }
  if (text.empty()) return "";
  return "\n**The exact result, T_eff = T_w at every M/m** (docs/MODEL.md section 4). The headline is T_eff/T_w "
         "averaged over the masses (weights from the statistical errors, the statistical error from the full "
         "covariance, the systematic one the same weights on each mass's systematic error added linearly), tested "
         "against 1 on its total error at 95%; then jointly over the masses: the chi-square of T_eff/T_w - 1 after "
         "the derivative's signed bias on each stand-in law that fits (the method check's, mass by mass) is removed, "
         "with the statistical covariance and, on the diagonal, each mass's systematic error and the bias's own "
         "error.\n\n" +
         text;
}

}  // namespace

void figure_fdt(const SweepData& d, FigureOutput& out) {
  const std::vector<FdtGroup> groups = fdt_numbers(d, out);
  std::ostringstream csv;
  csv << csv_header(kFdtColumns);
  bool all_ok[2] = {true, true};
  bool decided[2] = {true, true};  // every point's total error known (the method check gives the systematic)
  std::string resting;             // which derivative the check rests on (the method check)
  for (const FdtGroup& g : groups) {
    write_fdt_group(g, csv, out);
    for (int k = 0; k < 2; ++k) {
      all_ok[k] &= g.analysis.main.has(kSlopeMethods[k]) && g.joint_pass(k);
      for (std::size_t i = 0; i < g.rows.size(); ++i) {
        all_ok[k] = all_ok[k] && g.deviations[i].pass[k];
        decided[k] = decided[k] && std::isfinite(g.rows[i].teff[k].total());
      }
    }
    resting += " " + g.analysis.main.label + ": " + teff_resting_text(g.check) + ".";
  }
  out.numbers["pass"] = {{"fit", all_ok[0]}, {"model_free", all_ok[1]}};
  out.numbers["decided"] = {{"fit", decided[0]}, {"model_free", decided[1]}};
  // a derivative whose systematic errors are unknown somewhere can neither pass nor fail
  const auto verdict = [&](int k) {
    return std::string(!decided[k] ? "**undecided** (systematic errors unknown)" : all_ok[k] ? "**pass**" : "**FAIL**");
  };
  out.markdown +=
      "\nFluctuation-dissipation check of the program (|T_eff/T_w - 1| < 3 total errors and a statistical error < 5% "
      "at every M/m, and the joint tests with every stand-in's biases removed): fit-based " +
      verdict(0) + ", model-free " + verdict(1) + ". The check rests on" +
      (resting.empty() ? " neither derivative (no group)." : resting) + "\n";
  out.claims = fdt_claims(groups);
  add_plot_files(out, csv.str(), {fdt_plot(groups)});
  out.numbers["csv_columns"] = csv_columns_json(kFdtColumns);
}

}  // namespace vp
