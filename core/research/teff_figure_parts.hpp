// What the effective temperature's figures share (fig8-10: analysis_teff.cpp,
// analysis_plateau.cpp, analysis_kappa.cpp; analysis_fdt.cpp: the equilibrium check): each
// group's analysis with the plan's options, the method check recorded in the figure, each
// point's derived numbers with systematic errors, and the claims' group quantities.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/research/analysis.hpp"
#include "core/research/derived.hpp"
#include "core/research/figures.hpp"
#include "core/research/method_check.hpp"
#include "core/research/sweep_data.hpp"
#include "core/research/systematic.hpp"
#include "core/research/verdict.hpp"

namespace vp {

inline const Value kNoValue{std::nan(""), std::nan("")};

// The plateau thresholds the claims are measured at (M/m >= each): the research says only
// "large M/m", so how a result moves across these is part of it.
constexpr double kThresholds[] = {30, 60, 90, 150};

// The plan's `[analysis] key`, or `fallback`.
double analysis_option(const SweepData& d, const std::string& key, double fallback);
// Every (alpha, alpha_P) group's analysis with the plan's law and local-slope options; their
// warnings go to the figure's.
std::vector<TeffAnalysis> analyses_of(const SweepData& d, FigureOutput& out);
// Which derivative to believe: both on synthetic sweeps from laws that fit the group's data
// (core/research/method_check.hpp), recorded in the figure's "method_check".
MethodBias method_check_of(const SweepData& d, const TeffGroup& tg, FigureOutput& out);

std::string method_title(const std::string& label, SlopeMethod m);  // "LABEL (model-free)"
std::string derived_text(Value v);                                  // "0.040 ± 0.028 (stat) ± 0.010 (sys)"

// One point's derived numbers by method (index method_index), with systematic errors.
struct PointNumbers {
  const TeffPoint* t;
  std::array<Value, 2> slope, teff, over_TL, over_TP, kappa;
};
std::vector<PointNumbers> point_numbers(const TeffAnalysis& a);

// A table's columns after the group's own two (alpha, alpha_P), which every CSV of the
// effective temperature's figures starts with; `Row` has the group as `tg`.
template <class Row>
std::vector<CsvColumn<Row>> with_group_columns(const std::vector<CsvColumn<Row>>& rest) {
  std::vector<CsvColumn<Row>> all = {{"alpha", "", [](const Row& x) { return x.tg.alpha; }},
                                     {"alpha_p", "", [](const Row& x) { return x.tg.alpha_p; }}};
  all.insert(all.end(), rest.begin(), rest.end());
  return all;
}

// A group's analysis and its points' derived numbers: what each figure's numbers per group
// start from. Not copyable, since the rows point into the analysis.
struct AnalysedGroup {
  TeffAnalysis analysis;
  std::vector<PointNumbers> rows;

  AnalysedGroup() = default;
  AnalysedGroup(AnalysedGroup&&) = default;
  AnalysedGroup(const AnalysedGroup&) = delete;
};

// Every group of the sweep as a figure's G (an AnalysedGroup with the figure's own numbers),
// which `fill(G&)` computes once the analysis and rows are in place.
template <class G, class Fill>
std::vector<G> figure_groups(const SweepData& d, FigureOutput& out, Fill fill) {
  std::vector<TeffAnalysis> analyses = analyses_of(d, out);
  std::vector<G> groups(analyses.size());
  for (std::size_t i = 0; i < analyses.size(); ++i) {
    G& g = groups[i];
    g.analysis = std::move(analyses[i]);
    g.rows = point_numbers(g.analysis);
    fill(g);
  }
  return groups;
}

// The claims' group quantities, with systematic errors.
Value trend_of(const TeffAnalysis& a, SlopeMethod m, double from);
GroupQuantity trend_quantity(double from);  // T_eff/T_P's slope against ln(M/m) over M/m >= from
Value plateau_of(const TeffAnalysis& a, SlopeMethod m, double from);
GroupQuantity plateau_quantity(double from);  // the plateau b over M/m >= from, by a group's method
// kappa's log-log slope over the masses in [from, to] (kappa_power_law), as a quantity, its
// error budget (the alternatives' differences and the masses' own systematic errors, the
// rows' kappa's, through the slope) and with its systematic error.
GroupQuantity kappa_slope_quantity(double from = 0, double to = std::numeric_limits<double>::infinity());
std::vector<Difference> kappa_slope_budget(const TeffAnalysis& a, const std::vector<PointNumbers>& rows, SlopeMethod m,
                                           double from = 0, double to = std::numeric_limits<double>::infinity());
Value kappa_slope_of(const TeffAnalysis& a, const std::vector<PointNumbers>& rows, SlopeMethod m, double from = 0,
                     double to = std::numeric_limits<double>::infinity());
std::array<Value, 2> by_method(const std::function<Value(SlopeMethod)>& f);

// The method check's signed bias of one number (`of`, by method k) on each stand-in law that
// fits, as lines of its budget: the bias with the standard error of its mean over the draws
// ("the bias on stand-in law 2, -0.0012"), each also a candidate for the number's systematic
// error (systematic_of the budget), so a bias the estimators share on a law they cannot
// represent is carried, not only used to choose between them.
void add_stand_in_biases(const MethodBias& check, QuantityBias StandInCheck::*of, int k, Value& v,
                         std::vector<Difference>& budget);
// A group quantity by method m with its whole budget (`lines`): the alternatives' differences
// and the check's signed biases of it (`of`), its systematic error made from them.
Value with_stand_in_biases(const TeffAnalysis& a, SlopeMethod m, const GroupQuantity& q, const MethodBias& check,
                           QuantityBias StandInCheck::*of, std::vector<Difference>& lines);

// How a budget's lines make the systematic error, in the reports' words (systematic_of).
inline constexpr const char* kBudgetRule =
    "each line the bound on the bias it names; the systematic error: the largest of the derivative's lines plus the "
    "excluded volume's";

// The same for every point's derived numbers (slope, T_eff and its ratios, kappa), from the
// check's relative bias of dL*/dmu at that point on each stand-in that fits: their systematic
// errors made again with those lines (the figures whose per-point numbers are the result:
// fig8 and fig10; the equilibrium check removes the biases instead, in its joint test).
void add_point_stand_in_biases(const MethodBias& check, const TeffAnalysis& a, std::vector<PointNumbers>& rows);

// A number's error budget as a line: "statistical 0.0017; local fits of degree 2 over 5 masses
// 0.0031; ...; the excluded volume 0.0004; systematic 0.0072", each line the
// bound on the bias it names (systematic.hpp), each to two significant digits.
std::string budget_text(Value v, const std::vector<Difference>& lines);

}  // namespace vp
