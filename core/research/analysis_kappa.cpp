// fig10 (the research's Fig. 9): each group's kappa = -(1/L*) dL*/dmu by both derivatives,
// the scaled variance sigma_Z^2 m g0/(L b T_P), and the research's claim that kappa follows
// (M/m)^(-3/4) measured: the exponent over the plan's masses, over each decade and between
// neighbouring masses, a single power law's chi-square. It first computes its numbers
// (kappa_figure_numbers), then writes them (CSV, report, JSON, plots).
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

// The research's claim (its text on Fig. 9): kappa "is accurately described by a power law of
// the form (M/m)^(-3/4)"; its caption calls the line "a guide for the eye". Tested as stated: one
// power law over the plan's masses, with the exponent -3/4.
constexpr double kKappaExponent = -0.75;

// kappa's log-log slope over a span of the grid's masses, by method.
struct ExponentSpan {
  double from, to;
  std::array<Value, 2> exponent;
};

// Spans about a decade wide: from each mass to the one nearest ten times it (a ratio between
// 8 and 12.5), with at least three masses in the span.
std::vector<std::pair<double, double>> decades_of(const std::vector<double>& masses) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < masses.size(); ++i) {
    std::size_t best = i;
    for (std::size_t j = i + 2; j < masses.size(); ++j) {
      const double ratio = masses[j] / masses[i];
      if (ratio >= 8 && ratio <= 12.5 &&
          (best == i || std::abs(std::log(ratio / 10)) < std::abs(std::log(masses[best] / masses[i] / 10))))
        best = j;
    }
    if (best != i) out.push_back({masses[i], masses[best]});
  }
  return out;
}

// fig10_exponent.csv: a row per pair of neighbouring masses of a group.
struct SpanRow {
  const TeffGroup& tg;
  const ExponentSpan& span;
};
const std::vector<CsvColumn<SpanRow>> kSpanColumns = with_group_columns<SpanRow>({
    {"mass_from", "", [](const SpanRow& x) { return x.span.from; }},
    {"mass_to", "", [](const SpanRow& x) { return x.span.to; }},
    {"mass_ratio", "geometric mean", [](const SpanRow& x) { return std::sqrt(x.span.from * x.span.to); }},
    {"exponent", "", [](const SpanRow& x) { return x.span.exponent[0].v; }},
    {"exponent_error", "", [](const SpanRow& x) { return x.span.exponent[0].e; }},
    {"exponent_systematic", "", [](const SpanRow& x) { return x.span.exponent[0].s; }},
    {"exponent_model_free", "", [](const SpanRow& x) { return x.span.exponent[1].v; }},
    {"exponent_model_free_error", "", [](const SpanRow& x) { return x.span.exponent[1].e; }},
    {"exponent_model_free_systematic", "", [](const SpanRow& x) { return x.span.exponent[1].s; }},
});

nlohmann::json span_json(const ExponentSpan& s) {
  return {{"from_mass_ratio", s.from}, {"to_mass_ratio", s.to}, {"exponent", both_json(s.exponent[0], s.exponent[1])}};
}

// fig10.csv: a row per point of a group.
struct KappaRow {
  const TeffGroup& tg;
  const PointNumbers& r;
  const std::array<Value, 2>& scaled;  // sigma_Z^2 m g0/(L b T_P), by method
  const std::array<Value, 2>& b;
};
const std::vector<CsvColumn<KappaRow>> kKappaColumns = with_group_columns<KappaRow>({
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
});

// fig10's numbers for one group: its points' kappa and scaled variance, its plateau b, the
// log-log slope of kappa with the power law's fit and the verdict, by method; the method check.
struct KappaFigureGroup : AnalysedGroup {
  std::vector<std::array<Value, 2>> scaled;  // sigma_Z^2 m g0/(L b T_P) per row, by method (stat errors)
  std::array<Value, 2> b, slope;             // slope: kappa's exponent over every mass
  std::array<FitResult, 2> power_law;
  std::array<Verdict, 2> exponent_test;   // slope = -3/4
  std::array<Verdict, 2> power_law_test;  // one power law over every mass
  std::vector<ExponentSpan> local;        // between neighbouring masses
  std::vector<ExponentSpan> decades;
  std::array<std::vector<Difference>, 2> budget;            // the exponent's, by method
  std::array<Value, 2> without_lightest, without_heaviest;  // the exponent with one end mass fewer
  MethodBias check;
};

// One power law through ln kappa over every mass: its residuals' chi-square with the
// statistical covariance and, on the diagonal, each point's systematic error (so that no
// form is rejected on the statistical errors alone).
Verdict power_law_test(const KappaFigureGroup& g, SlopeMethod m) {
  const int k = method_index(m);
  const FitResult& f = g.power_law[k];
  if (!f.converged) return test_form(std::nan(""), 0);
  const TeffGroup& tg = g.analysis.main;
  const std::vector<std::size_t> idx = kappa_points(tg, m);
  std::vector<std::vector<double>> cov = ln_kappa_covariance(tg, m, idx);
  std::vector<double> r;
  for (std::size_t a = 0; a < idx.size(); ++a) {
    const Value& kappa = g.rows[idx[a]].kappa[k];
    r.push_back(std::log(kappa.v) - (f.params[0] + f.params[1] * std::log(tg.points[idx[a]].mu)));
    cov[a][a] += std::pow(kappa.s / kappa.v, 2);
  }
  const auto [chi2, rank] = chi2_correlated(r, cov);
  return test_form(chi2, rank - 2);
}

// The exponent over each span, by method.
std::vector<ExponentSpan> spans_of(const TeffAnalysis& a, const std::vector<PointNumbers>& rows,
                                   const std::vector<std::pair<double, double>>& spans) {
  std::vector<ExponentSpan> out;
  for (const std::pair<double, double>& span : spans) {
    const double from = span.first, to = span.second;  // (no structured binding: clang 14 captures none)
    out.push_back({from, to, by_method([&](SlopeMethod m) { return kappa_slope_of(a, rows, m, from, to); })});
  }
  return out;
}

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
    // the check first: its biases at each mass are lines of the masses' budgets, and so of the
    // exponents' (through the slope)
    g.check = method_check_of(d, g.analysis.main, out);
    add_point_stand_in_biases(g.check, g.analysis, g.rows);
    g.b = by_method([&](SlopeMethod m) { return plateau_of(g.analysis, m, from); });
    g.slope = by_method([&](SlopeMethod m) { return kappa_slope_of(g.analysis, g.rows, m); });
    std::vector<double> masses;
    std::vector<std::pair<double, double>> neighbours;
    for (const TeffPoint& t : g.analysis.main.points) masses.push_back(t.mu);
    for (std::size_t i = 0; i + 1 < masses.size(); ++i) neighbours.push_back({masses[i], masses[i + 1]});
    g.local = spans_of(g.analysis, g.rows, neighbours);
    g.decades = spans_of(g.analysis, g.rows, decades_of(masses));
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      g.budget[k] = kappa_slope_budget(g.analysis, g.rows, m);
      if (masses.size() < 4) continue;
      g.without_lightest[k] = kappa_slope_of(g.analysis, g.rows, m, masses[1]);
      g.without_heaviest[k] = kappa_slope_of(g.analysis, g.rows, m, 0, masses[masses.size() - 2]);
    }
    g.scaled.assign(g.rows.size(), {kNoValue, kNoValue});
    for (std::size_t r = 0; r < g.rows.size(); ++r)
      for (int k = 0; k < 2; ++k)
        if (std::isfinite(g.rows[r].kappa[k].v)) g.scaled[r][k] = scaled_variance(*g.rows[r].t, g.b[k]);
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      add_stand_in_biases(g.check, &StandInCheck::kappa_slope, k, g.slope[k], g.budget[k]);
      if (!g.analysis.main.has(m)) continue;
      g.power_law[k] = kappa_power_law(g.analysis.main, m);
      g.exponent_test[k] = test_value(g.slope[k].v, g.slope[k].e, g.slope[k].s, kKappaExponent);
      g.power_law_test[k] = power_law_test(g, m);
    }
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

// The local exponent between neighbouring masses against M/m, with -3/4 (fig10_exponent.png).
Plot exponent_plot(const std::vector<KappaFigureGroup>& groups) {
  Plot p("fig10_exponent.png", "local exponent d ln κ / d ln(M/m) between neighbouring masses (bars: stat, stat + sys)",
         "M/m", "d ln κ / d ln(M/m)");
  p.logx = true;
  p.functions = {"-0.75 with lines dt 2 lc rgb 'black' title '-3/4'"};
  for (const KappaFigureGroup& g : groups)
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      Plot::Series s{method_title(g.analysis.main.label, m), {}}, st{s.label + ", stat + sys", {}, true};
      for (const ExponentSpan& span : g.local) {
        const Value& x = span.exponent[k];
        const double at = std::sqrt(span.from * span.to);
        if (std::isfinite(x.v)) s.points.push_back({at, x.v, x.e});
        if (std::isfinite(x.total())) st.points.push_back({at, x.v, x.total()});
      }
      p.series.insert(p.series.end(), {s, st});
    }
  return p;
}

// One group's lines of the report, its CSV rows and JSON.
void write_kappa_group(const KappaFigureGroup& g, std::ostringstream& csv, std::ostringstream& spans_csv,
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
                    "): " + derived_text(g.slope[k]) +
                    "; with the statistical errors alone, chi2/dof = " + format_number(f.chi2, 4) + "/" +
                    std::to_string(f.dof) + "\n";
    slope_json["slope"][key] = vst(g.slope[k]);
    slope_json["chi2"][key] = f.chi2;
    slope_json["dof"][key] = f.dof;
    slope_json["exponent_test"][key] = verdict_json(g.exponent_test[k]);
    slope_json["power_law_test"][key] = verdict_json(g.power_law_test[k]);
  }
  for (const ExponentSpan& span : g.decades) slope_json["decades"].push_back(span_json(span));
  for (const ExponentSpan& span : g.local) {
    slope_json["local"].push_back(span_json(span));
    spans_csv << csv_row(kSpanColumns, SpanRow{tg, span});
  }
  if (slope_json.contains("slope")) out.numbers["kappa_slopes"].push_back(slope_json);
  out.markdown += "  - " + method_check_text(g.check) + "\n";
  for (std::size_t i = 0; i < g.rows.size(); ++i) {
    const PointNumbers& r = g.rows[i];
    csv << csv_row(kKappaColumns, KappaRow{tg, r, g.scaled[i], g.b});
    out.numbers[r.t->p->name] = {
        {"kappa", both_json(r.kappa[0], r.kappa[1])},
        {"scaled_variance", {{"fit", ve(g.scaled[i][0])}, {"model_free", ve(g.scaled[i][1])}}}};
  }
}

// "10-90: -0.63 ± 0.01 (stat) ± 0.02 (sys); 15-150: ..." for one method.
std::string spans_text(const std::vector<ExponentSpan>& spans, int k) {
  std::string text;
  for (const ExponentSpan& s : spans)
    if (std::isfinite(s.exponent[k].v))
      text += (text.empty() ? "" : "; ") + format_number(s.from, 6) + "-" + format_number(s.to, 6) + ": " +
              derived_text(s.exponent[k]);
  return text.empty() ? "none (fewer than three masses a decade apart)" : text;
}

// The claim measured: per group and derivative, the exponent over every mass, its test against
// -3/4, one power law's chi-square, the exponents the data allow; the exponent per decade.
std::string kappa_claims(const std::vector<KappaFigureGroup>& groups) {
  std::string table, decades, budget;
  for (const KappaFigureGroup& g : groups) {
    const TeffGroup& tg = g.analysis.main;
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      if (!tg.has(m) || !g.power_law[k].converged) continue;
      const Value& x = g.slope[k];
      const std::string allowed = std::isfinite(x.total()) ? format_number(x.v - kExclusionZ * x.total(), 3) + " to " +
                                                                 format_number(x.v + kExclusionZ * x.total(), 3)
                                                           : std::string("n/a");
      table += "| " + tg.label + " | " + slope_method_label(m) + " | " + format_number(tg.points.front().mu, 6) + "-" +
               format_number(tg.points.back().mu, 6) + " | " + derived_text(x) + " | " +
               verdict_text(g.exponent_test[k]) + " | " + verdict_text(g.power_law_test[k]) + " | " + allowed + " |\n";
      decades += "- " + method_title(tg.label, m) + ": " + spans_text(g.decades, k) + "\n";
      budget += "- " + method_title(tg.label, m) + ": " + budget_text(x, g.budget[k]) +
                ". The choice of masses: " + "without M/m " + format_number(tg.points.front().mu, 6) + " " +
                derived_text(g.without_lightest[k]) + ", without M/m " + format_number(tg.points.back().mu, 6) + " " +
                derived_text(g.without_heaviest[k]) + "\n";
    }
    decades += "- " + tg.label + ": the result rests on " + resting_text(g.check, &StandInCheck::kappa_slope) + ".\n";
  }
  if (table.empty()) return "";
  return "\n**The research's claim, κ ∝ (M/m)^(-3/4)** (its Fig. 9; its text: the compressibility \"is accurately "
         "described by a power law of the form (M/m)^(-3/4)\", its caption: \"a guide for the eye\"). Tested as "
         "stated: one power law over the plan's masses (the chi-square of ln κ about it, with the statistical "
         "covariance and each point's systematic error), and its exponent equal to -3/4 (on the total error), each "
         "at 95%. How the exponent moves with the masses chosen is the measurement: over each decade of the grid "
         "below, and between neighbouring masses in fig10_exponent.png (data: fig10_exponent.csv).\n\n"
         "| group | derivative | masses M/m | exponent | exponent = -3/4 | one power law | exponents the data allow "
         "(95%) |\n|---|---|---|---|---|---|---|\n" +
         table + "\nThe exponent over each decade of the grid (κ ∝ (M/m)^s fitted over the decade):\n\n" + decades +
         "\nThe exponent's error budget over every mass (" + kBudgetRule +
         "; docs/OUTPUT.md \"Systematic errors\"), and how it moves with the masses chosen (a choice, not an error: "
         "not added):\n\n" +
         budget;
}

}  // namespace

void figure_kappa(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  const std::vector<KappaFigureGroup> groups = kappa_figure_numbers(d, from, out);
  std::ostringstream csv, spans_csv;
  csv << csv_header(kKappaColumns);
  spans_csv << csv_header(kSpanColumns);
  for (const KappaFigureGroup& g : groups) write_kappa_group(g, csv, spans_csv, out);
  out.claims = kappa_claims(groups);
  std::vector<Plot> plots = kappa_plots(groups);
  plots.push_back(exponent_plot(groups));
  add_plot_files(out, csv.str(), plots);
  out.files.push_back({"fig10_exponent.csv", spans_csv.str()});
  out.numbers["csv_columns"] = csv_columns_json(kKappaColumns);
  out.numbers["exponent_csv_columns"] = csv_columns_json(kSpanColumns);
}

}  // namespace vp
