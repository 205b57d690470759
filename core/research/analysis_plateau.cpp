// fig9 (the research's Fig. 8): each group's plateau b of T_eff/T_P, and per alpha_P b's
// straight line in 1 - alpha^2 with its curvature. It first computes its numbers
// (plateau_figure_numbers), then writes them (CSV, report, JSON, plot).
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

// The research's claim (its Fig. 8): b against 1 - alpha^2 "with a straight-line fit". Tested as
// stated for each plateau threshold (b moves with it): the b's on a line, its curvature 0.

// b's straight line and its curvature for one alpha_P and method, from the groups' b.
struct PlateauLine {
  Value intercept, slope, curvature;  // curvature: the parabola's largest departure from its chord / mean b
  FitResult line;                     // (main groups)
  Verdict verdict;                    // curvature = 0, on the total error
  Verdict line_test;                  // the b's on a line: chi-square with each b's total error
  int alphas = 0;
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
  out.alphas = static_cast<int>(x.size());
  out.verdict = test_value(out.curvature.v, out.curvature.e, out.curvature.s, 0);
  // the line through the b's with their total errors (statistical and systematic)
  std::vector<double> xt, yt, et;
  for (const TeffAnalysis& a : groups) {
    const Value b = plateau_of(a, m, from);
    xt.push_back(1 - a.main.alpha * a.main.alpha), yt.push_back(b.v), et.push_back(b.total());
  }
  const bool known = std::all_of(et.begin(), et.end(), [](double v) { return std::isfinite(v) && v > 0; }) &&
                     std::all_of(yt.begin(), yt.end(), [](double v) { return std::isfinite(v); });
  if (known && xt.size() >= 3) {
    const FitResult f = fit_line(xt, yt, et);
    out.line_test = test_form(f.chi2, f.dof);
  } else {
    out.line_test = test_form(std::nan(""), 0);
  }
  return out;
}

// fig9.csv: a row per group with a plateau.
struct PlateauRow {
  const TeffGroup& tg;
  double one_minus_alpha2;
  const std::array<Value, 2>& b;  // by method: fit, model-free
};
const std::vector<CsvColumn<PlateauRow>> kPlateauColumns = with_group_columns<PlateauRow>({
    {"one_minus_alpha2", "", [](const PlateauRow& x) { return x.one_minus_alpha2; }},
    {"b", "", [](const PlateauRow& x) { return x.b[0].v; }},
    {"b_error", "", [](const PlateauRow& x) { return x.b[0].e; }},
    {"b_model_free", "", [](const PlateauRow& x) { return x.b[1].v; }},
    {"b_model_free_error", "", [](const PlateauRow& x) { return x.b[1].e; }},
    {"b_systematic", "", [](const PlateauRow& x) { return x.b[0].s; }},
    {"b_model_free_systematic", "", [](const PlateauRow& x) { return x.b[1].s; }},
});
// fig9's numbers: each group's plateau b by method, the groups with one per alpha_P, and per
// alpha_P b's straight line by method.
struct PlateauFigure {
  std::vector<TeffAnalysis> analyses;
  struct Group {
    const TeffAnalysis* analysis;
    std::array<Value, 2> b;  // by method
  };
  std::vector<Group> with_plateau;                                   // in the analyses' order
  std::map<double, std::vector<TeffAnalysis>> by_alpha_p;            // groups with a plateau
  std::map<double, std::vector<std::array<Value, 2>>> b_by_alpha_p;  // and their b
  std::map<double, std::array<PlateauLine, 2>> lines;                // per alpha_P, by method
  // The same lines with the plateau over M/m >= each threshold of kThresholds.
  std::vector<std::pair<double, std::map<double, std::array<PlateauLine, 2>>>> lines_by_threshold;
  std::string resting;  // which derivative each group's b rests on (the method check)

  PlateauFigure() = default;
  PlateauFigure(PlateauFigure&&) = default;
  PlateauFigure(const PlateauFigure&) = delete;  // (with_plateau would point into the original)
};

PlateauFigure plateau_figure_numbers(const SweepData& d, double from, FigureOutput& out) {
  PlateauFigure f;
  f.analyses = analyses_of(d, out);
  for (const TeffAnalysis& a : f.analyses) {
    const TeffGroup& tg = a.main;
    if (!tg.ok) out.warnings.push_back("fig9: " + tg.label + ": " + fit_text(tg));
    const std::array<Value, 2> b = by_method([&](SlopeMethod m) { return plateau_of(a, m, from); });
    if (!std::isfinite(b[0].v) && !std::isfinite(b[1].v)) continue;
    f.with_plateau.push_back({&a, b});
    f.by_alpha_p[tg.alpha_p].push_back(a);
    f.b_by_alpha_p[tg.alpha_p].push_back(b);
    f.resting += " " + tg.label + ": " + resting_text(method_check_of(d, tg, out), &StandInCheck::plateau) + ".";
  }
  for (const auto& [ap, groups] : f.by_alpha_p)
    for (SlopeMethod m : kSlopeMethods) f.lines[ap][method_index(m)] = plateau_line(groups, m, from);
  for (double threshold : kThresholds) {
    std::map<double, std::array<PlateauLine, 2>> lines;
    for (const auto& [ap, groups] : f.by_alpha_p)
      for (SlopeMethod m : kSlopeMethods) lines[ap][method_index(m)] = plateau_line(groups, m, threshold);
    f.lines_by_threshold.push_back({threshold, lines});
  }
  return f;
}

// b against 1 - alpha^2 per alpha_P and method, with each converged line (fig9_plateau.png).
Plot plateau_plot(const PlateauFigure& f) {
  Plot p("fig9_plateau.png", "plateau b of T_{eff}/T_P against 1 - α^2 (bars: stat, stat + sys)", "1 - α^2", "b");
  int c = 0;
  for (SlopeMethod m : kSlopeMethods) {
    for (const auto& [ap, groups] : f.by_alpha_p) {
      Plot::Series s{method_title("α_P = " + format_number(ap, 6), m), {}}, st{s.label + ", stat + sys", {}, true};
      for (std::size_t g = 0; g < groups.size(); ++g) {
        const Value& b = f.b_by_alpha_p.at(ap)[g][method_index(m)];
        const double x = 1 - groups[g].main.alpha * groups[g].main.alpha;
        if (!std::isfinite(b.v)) continue;
        s.points.push_back({x, b.v, b.e});
        if (std::isfinite(b.total())) st.points.push_back({x, b.v, b.total()});
      }
      std::sort(s.points.begin(), s.points.end());
      std::sort(st.points.begin(), st.points.end());
      p.series.insert(p.series.end(), {s, st});
      ++c;
      const FitResult& line = f.lines.at(ap)[method_index(m)].line;
      if (!line.converged) continue;
      p.functions.push_back(format_number(line.params[0], 10) + "+" + format_number(line.params[1], 10) +
                            "*x with lines dt 2 lc " + std::to_string(c) + " title " +
                            gp_quote(method_title("line, α_P = " + format_number(ap, 6), m)));
    }
  }
  return p;
}

nlohmann::json line_json(double ap, const std::array<PlateauLine, 2>& by_method) {
  nlohmann::json line = {{"alpha_p", ap}};
  for (SlopeMethod m : kSlopeMethods) {
    const PlateauLine& pl = by_method[method_index(m)];
    if (!pl.line.converged) continue;
    const char* key = slope_method_key(m);
    line["intercept"][key] = vst(pl.intercept);
    line["slope"][key] = vst(pl.slope);
    line["covariance"][key] = pl.line.covariance;
    line["chi2"][key] = pl.line.chi2;
    line["dof"][key] = pl.line.dof;
    line["curvature"][key] = vst(pl.curvature);
    line["verdict"][key] = verdict_json(pl.verdict);
    line["line_test"][key] = verdict_json(pl.line_test);
  }
  return line;
}

// The lines' report lines and JSON.
void write_plateau_lines(const PlateauFigure& f, FigureOutput& out) {
  for (SlopeMethod m : kSlopeMethods)
    for (const auto& [ap, by_method] : f.lines) {
      const PlateauLine& pl = by_method[method_index(m)];
      if (!pl.line.converged) continue;
      out.markdown +=
          "- straight line, α_P = " + format_number(ap, 6) + ", " + slope_method_label(m) +
          ": b = c0 + c1 (1 - α²) with c0 = " + derived_text(pl.intercept) + ", c1 = " + derived_text(pl.slope) +
          ", chi2/dof = " + format_number(pl.line.chi2, 4) + "/" + std::to_string(pl.line.dof) +
          " (statistical errors); the parabola's departure from it / mean b = " + derived_text(pl.curvature) + "\n";
    }
  for (const auto& [ap, by_method] : f.lines) out.numbers["line_fits"].push_back(line_json(ap, by_method));
  for (const auto& [threshold, lines] : f.lines_by_threshold)
    for (const auto& [ap, by_method] : lines) {
      nlohmann::json j = line_json(ap, by_method);
      j["from_mass_ratio"] = threshold;
      out.numbers["line_fits_by_threshold"].push_back(j);
    }
}

// The claim measured: per alpha_P, derivative and threshold, the line, its chi-square and its
// curvature's test against 0.
std::string plateau_claims(const PlateauFigure& f) {
  std::string table;
  for (const auto& [ap, groups] : f.by_alpha_p)
    for (SlopeMethod m : kSlopeMethods)
      for (const auto& [threshold, lines] : f.lines_by_threshold) {
        const PlateauLine& pl = lines.at(ap)[method_index(m)];
        if (!pl.line.converged) continue;
        table += "| " + format_number(ap, 6) + " | " + slope_method_label(m) + " | " + format_number(threshold, 6) +
                 " | " + std::to_string(pl.alphas) + " | " + derived_text(pl.intercept) + " | " +
                 derived_text(pl.slope) + " | " + verdict_text(pl.line_test) + " | " + derived_text(pl.curvature) +
                 ": " + verdict_text(pl.verdict) + " |\n";
      }
  if (table.empty()) return "";
  return "\n**The research's claim, b linear in 1 - α²** (its Fig. 8, b against 1 - α² \"with a straight-line "
         "fit\"). Tested as stated, at 95%, for each plateau threshold M/m >= 30, 60, 90, 150 (b moves with it): "
         "the b's on a straight line b = c0 + c1 (1 - α²) (its chi-square with each b's total error), and the "
         "parabola's departure from the line (its largest departure from its chord, relative to the mean b) equal "
         "to 0 (on the total error).\n\n"
         "| α_P | derivative | M/m >= | α's | c0 | c1 | a straight line | curvature / mean b, and = 0 |\n"
         "|---|---|---|---|---|---|---|---|\n" +
         table + "\nThe b's, and so their line, rest on:" + f.resting + "\n";
}

}  // namespace

void figure_plateau(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  const PlateauFigure f = plateau_figure_numbers(d, from, out);
  for (const TeffAnalysis& a : f.analyses) out.numbers["fits"].push_back(fit_json(a.main));
  std::ostringstream csv;
  csv << csv_header(kPlateauColumns);
  for (const PlateauFigure::Group& g : f.with_plateau) {
    const TeffGroup& tg = g.analysis->main;
    csv << csv_row(kPlateauColumns, PlateauRow{tg, 1 - tg.alpha * tg.alpha, g.b});
    out.numbers["plateaus"].push_back({{"alpha", tg.alpha}, {"alpha_p", tg.alpha_p}, {"b", both_json(g.b[0], g.b[1])}});
    out.markdown += "- " + tg.label + ": b = " + derived_text(g.b[0]) + " (fit), " + derived_text(g.b[1]) +
                    " (model-free), M/m >= " + format_number(from, 6) + "; " + fit_text(tg) + "\n";
  }
  write_plateau_lines(f, out);
  out.claims = plateau_claims(f);
  add_plot_files(out, csv.str(), {plateau_plot(f)});
  out.numbers["csv_columns"] = csv_columns_json(kPlateauColumns);
}

}  // namespace vp
