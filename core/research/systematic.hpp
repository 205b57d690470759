// Systematic errors of the derived quantities: what the data can tell about the error of
// each derivative dL*/dmu beyond its statistics. Each method's number is compared with
// alternatives computed from the same points:
//   the model-free slopes with the neighbouring windows and degrees of the local fits, and the
//     fitted law where that law fits (chi2 within its 95% quantile; a law the data reject is
//     no reference);
//   the fitted law against the model-free slopes (its model error where it fits poorly).
// The systematic error is the largest of the differences beyond what their statistics
// explain: sqrt(max(0, d^2 - |e_a^2 - e_b^2|)), the variance of a difference of two estimators
// of the same data being at least |e_a^2 - e_b^2| (equality when one is efficient, Hausman's
// result), so the part above it cannot be noise. NaN where no alternative gives a number.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/research/derived.hpp"

namespace vp {

// One (alpha, alpha_P) group's derivatives, with the alternatives its systematic errors come from.
struct TeffAnalysis {
  TeffGroup main;                // the plan's law and local-slope method
  std::vector<TeffGroup> local;  // model-free with the neighbouring windows and degrees
  bool fit_acceptable() const;   // the law converged and chi2 is within its 95% quantile
};

// The local-slope methods next to `m`: one degree fewer with one point fewer, one point more,
// one degree more (those the points allow).
std::vector<LocalSlopeMethod> neighbouring_methods(LocalSlopeMethod m, int points);

TeffAnalysis teff_analysis(const std::vector<const PointData*>& g, const std::string& label, MassLaw law,
                           LocalSlopeMethod local);

// The part of the difference of two estimates of the same data that their statistics cannot
// explain (see above); NaN if either is not finite.
double excess_difference(Value a, Value b);

// A quantity computed from a group by one method (a point's T_eff, the plateau b, ...).
using GroupQuantity = std::function<Value(const TeffGroup&, SlopeMethod)>;
// The quantity by method m on the main group, with its systematic error (Value::s).
Value with_systematic(const TeffAnalysis& a, SlopeMethod m, const GroupQuantity& q);

// The same for a quantity built from several groups at once (b's line across alpha): `q`
// gets one group per analysis, the main ones or the k-th alternative of each.
using GroupsQuantity = std::function<Value(const std::vector<const TeffGroup*>&, SlopeMethod)>;
Value with_systematic(const std::vector<TeffAnalysis>& a, SlopeMethod m, const GroupsQuantity& q);

}  // namespace vp
