// Systematic errors of the derived quantities: what the data can tell about the error of
// each derivative dL*/dmu beyond its statistics. Each method's number q_a is compared with
// alternatives q_b computed from the same points:
//   the model-free slopes with the neighbouring windows and degrees of the local fits, and the
//     fitted law where that law fits (chi2 within its 95% quantile; a law the data reject is
//     no reference);
//   the fitted law against the model-free slopes (its model error where it fits poorly).
// For each alternative, d = q_a - q_b differs from the two estimators' bias difference by
// noise of a variance var(d) that is computed, not assumed: both estimators are maps of the
// same inputs (each point's L*, sigma*, T_P, T_L), so var(d) is the sum over inputs of
// (dd/dinput x its error)^2, the derivatives from each input moved by +-kInputShift of its
// error (for the local fits, linear in the L*, exactly their stored weights). The derivative's
// systematic error is the largest sqrt(d^2 + var(d)): E[d^2] = bias^2 + var(d), so it bounds the bias
// difference on average whether the observed d is a fluctuation or not, and is never 0 (an
// alternative whose difference is within its noise leaves the noise's size as the bound).
// One more alternative is no estimator's: the disks' excluded volume shifts L by d + N B2/W
// (B2 = pi d^2/2) to first order in density, a different share of each point's scaled L* since
// each point has its own v_W; the numbers computed again from L* without it differ by d, carried
// as a line of the budget (its noise is the same in both: var(d) = 0) and added to the
// derivative's (another bias: systematic_of).
// NaN where no alternative gives a number.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/research/derived.hpp"

namespace vp {

// An input moved by this many of its errors to find an estimate's derivative on it.
constexpr double kInputShift = 0.25;

// A group's main analysis and its alternatives, with the local method each was made with.
struct GroupVariants {
  TeffGroup main;                // the plan's law and local-slope method
  std::vector<TeffGroup> local;  // model-free with the neighbouring windows and degrees
};

// One (alpha, alpha_P) group's derivatives, with the alternatives its systematic errors come
// from, and the same with each input of each point moved down and up (for var(d)).
struct TeffAnalysis : GroupVariants {
  std::vector<std::array<GroupVariants, 2>> shifted;  // per (point, input): moved by -h, +h
  TeffGroup ideal;              // the main group from L* without the excluded volume (if the summaries give N, W, d)
  bool fit_acceptable() const;  // the law converged and chi2 is within its 95% quantile
};

// The local-slope methods next to `m`: one degree fewer with one point fewer, one point more,
// one degree more (those the points allow).
std::vector<LocalSlopeMethod> neighbouring_methods(LocalSlopeMethod m, int points);

TeffAnalysis teff_analysis(const std::vector<const PointData*>& g, const std::string& label, MassLaw law,
                           LocalSlopeMethod local);

// A quantity computed from a group by one method (a point's T_eff, the plateau b, ...).
using GroupQuantity = std::function<Value(const TeffGroup&, SlopeMethod)>;
// The quantity by method m on the main group, with its systematic error (Value::s).
Value with_systematic(const TeffAnalysis& a, SlopeMethod m, const GroupQuantity& q);

// sqrt(d^2 + var(d)) for one difference and its noise's variance; NaN if either is not finite.
double bounded_difference(double d, double variance);

// The excluded-volume length d + N B2/W of a point, in its scaled units; NaN where its summary
// does not give the disks (n, width, diameter).
double excluded_length_star(const PointData& p);

// One line of a budget: an alternative's difference d = q_main - q_alternative and the
// variance of its noise, or (physical) a correction's size, a source of its own.
struct Difference {
  double d, variance;
  std::string source;     // "local fits of degree 2 over 5 masses", "the fitted law", "the excluded volume", ...
  bool physical = false;  // a bias of the model (the excluded volume), not of the derivative's estimate
  double bound() const { return bounded_difference(d, variance); }
};
// The systematic error the lines bound: the derivative's lines all measure one bias (how far
// the estimate can be from the true derivative), so the largest of them; each physical line
// is another, added linearly (|a + b| <= |a| + |b| whatever their signs). NaN if no line has a
// number.
double systematic_of(const std::vector<Difference>& lines);
// The excluded volume's line for a number that moves by d without it.
Difference excluded_volume_line(double d);
// Every alternative's, in order: the neighbouring local fits, then the law (model-free m); the
// model-free default (fit m); last the excluded volume's (both). Empty where the main group has
// no number by m.
std::vector<Difference> differences(const TeffAnalysis& a, SlopeMethod m, const GroupQuantity& q);

// The same for a quantity built from several groups at once (b's line across alpha): `q`
// gets one group per analysis, the main ones or the k-th alternative of each.
using GroupsQuantity = std::function<Value(const std::vector<const TeffGroup*>&, SlopeMethod)>;
Value with_systematic(const std::vector<TeffAnalysis>& a, SlopeMethod m, const GroupsQuantity& q);

}  // namespace vp
