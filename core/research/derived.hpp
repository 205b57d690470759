// Quantities derived from a plan's points: ratios with propagated errors, and per (alpha,
// alpha_P) group the effective temperature T_eff = sigma*^2 / (-dL*/dmu), the
// compressibility kappa = -(1/L*) dL*/dmu, the plateau b of T_eff/T_P and the power law of
// kappa, each from two derivatives dL*/dmu side by side: the fitted law's (the research's
// method) and the model-free local slopes (core/research/derivative.hpp).
#pragma once

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/research/derivative.hpp"
#include "core/research/fit.hpp"
#include "core/research/sweep_data.hpp"

namespace vp {

// A value, its standard error and (derived quantities) its systematic error
// (core/research/systematic.hpp); an error that cannot be estimated is NaN (never zero).
struct Value {
  double v = 0, e = 0;
  double s = std::numeric_limits<double>::quiet_NaN();
  double total() const { return std::hypot(e, s); }  // NaN where either is
};

Value ratio(Value a, Value b);  // a / b, relative errors in quadrature

// Where dL*/dmu comes from.
enum class SlopeMethod { fit, model_free };
constexpr SlopeMethod kSlopeMethods[] = {SlopeMethod::fit, SlopeMethod::model_free};
// The method's place in arrays indexed by method (fit first, as kSlopeMethods has them).
constexpr int method_index(SlopeMethod m) {
  return m == SlopeMethod::fit ? 0 : 1;
}
const char* slope_method_key(SlopeMethod m);    // "fit", "model_free" (JSON keys, CSV suffixes)
const char* slope_method_label(SlopeMethod m);  // "fit", "model-free" (legends, reports)

// What one method's dL*/dmu gives at a point; temperatures in the point's unit.
struct Derived {
  Value slope, teff, kappa;
};

struct TeffPoint {
  const PointData* p;
  double mu;
  Value L_star, sigma_star, TP, TL;
  Derived fit, model_free;
  const Derived& by(SlopeMethod m) const { return m == SlopeMethod::fit ? fit : model_free; }
};

struct TeffGroup {
  std::string label;
  double alpha = 0, alpha_p = 0;
  MassLaw law = MassLaw::log;
  FitResult fit;
  bool ok = false;  // the law's fit converged
  LocalSlopes local;
  std::vector<TeffPoint> points;      // by M/m; points without an error of L* or sigma* are left out
  std::vector<std::string> warnings;  // points left out, a poor fit, the two T_eff at odds
  // The slopes' covariance by method (the fit's from its parameters, inflated like its errors).
  std::vector<std::vector<double>> slope_covariance[2];
  bool has(SlopeMethod m) const { return m == SlopeMethod::fit ? ok : local.ok; }
  const std::vector<std::vector<double>>& covariance(SlopeMethod m) const {
    return slope_covariance[m == SlopeMethod::fit ? 0 : 1];
  }
};

// A reduced chi-square of the law above this: model error likely (analyze warns).
constexpr double kPoorFitChi2 = 3;
// The two T_eff of a point differing by more than this many combined standard errors: warned.
constexpr double kMethodsApartSe = 2;

TeffGroup teff_group(const std::vector<const PointData*>& g, const std::string& label, MassLaw law = MassLaw::log,
                     LocalSlopeMethod local = {});
// The group's fit, local slopes and derived numbers (again) from its points' L*, sigma*, T_P and
// T_L as they now are (the systematic errors move them one at a time), appending warnings.
void derive_slopes(TeffGroup& tg, LocalSlopeMethod local);
std::string fit_text(const TeffGroup& g);  // the fit's parameters, correlation and chi2/dof, as a line
nlohmann::json fit_json(const TeffGroup& g);
nlohmann::json ve(Value v);  // {"value": ..., "error": ...}; null where not finite
// A derived quantity: {"value", "error" (statistical), "systematic", "total"}; null where not finite.
nlohmann::json vst(Value v);
// {"fit": vst(..), "model_free": vst(..)}
nlohmann::json both_json(Value fit, Value model_free);

// The plateau b of T_eff/T_P over M/m >= plateau_mass_ratio: the equal-weight mean over the
// group's points, its error from their full covariance (their slopes are correlated). Equal
// weights, as for the slopes below: a mean weighted by each method's own covariance is a
// different quantity per method wherever T_eff/T_P is not exactly flat. NaN if no point
// qualifies.
Value plateau(const TeffGroup& tg, double from_mass_ratio, SlopeMethod m);
// T_eff/T_P = a + s ln(M/m) over M/m >= from_mass_ratio: the research finds it flat (s = 0)
// for large M/m. By equal-weight least squares, errors from the points' full covariance, as
// kappa's slope below and for the same reason: weighted by each method's own covariance, the
// two methods would estimate different slopes of a curve that is no straight line.
// Not converged with fewer than three points.
FitResult teff_over_tp_trend(const TeffGroup& tg, SlopeMethod m, double from_mass_ratio = 0);
// T_eff/T_P at the points of M/m >= from where method m gives a temperature: their indices,
// values and statistical covariance (the slope term shared between points, the sigma* and T_P
// terms each point's own).
struct TeffOverTp {
  std::vector<std::size_t> idx;
  std::vector<double> r;
  std::vector<std::vector<double>> cov;
};
TeffOverTp teff_over_tp_points(const TeffGroup& tg, SlopeMethod m, double from_mass_ratio);
// The statistical covariance of the points' T_eff by method m (the slopes' covariance and each
// point's own sigma*); NaN where the method gives none.
std::vector<std::vector<double>> teff_covariance(const TeffGroup& tg, SlopeMethod m);
// The 95% quantile of chi-square with `dof` degrees of freedom (Wilson-Hilferty, within 1%).
double chi2_quantile_95(int dof);
// ln kappa = a + s ln(M/m) by equal-weight least squares over the group's masses in
// [from, to] (the research: s = -3/4), errors from the method's covariance of ln kappa; not
// converged with fewer than two points. Kappa is no exact power law (chi2 far above its dof
// at the settle profile's precision), so its "slope" depends on how the masses are weighted:
// generalised least squares weighted them by each method's own covariance, and the two
// methods then estimated different slopes (-0.737 and -0.660 on the quick profile's fig10,
// where the same weights give both about -0.68: core/research/method_check.hpp). Equal
// weights make it one quantity, the mean log-log slope over the masses; over two neighbouring
// masses it is the local exponent between them.
FitResult kappa_power_law(const TeffGroup& tg, SlopeMethod m, double from = 0,
                          double to = std::numeric_limits<double>::infinity());
// The masses kappa_power_law uses over [from, to], and the statistical covariance of their ln kappa.
std::vector<std::size_t> kappa_points(const TeffGroup& tg, SlopeMethod m, double from = 0,
                                      double to = std::numeric_limits<double>::infinity());
std::vector<std::vector<double>> ln_kappa_covariance(const TeffGroup& tg, SlopeMethod m,
                                                     const std::vector<std::size_t>& idx);

}  // namespace vp
