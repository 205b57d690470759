// Quantities derived from a plan's points: ratios with propagated errors, the effective
// temperature and compressibility of an (alpha, alpha_P) group from the fitted law
// L* = A ln(1 + B m/M), and the plateau of T_eff/T_P.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/research/fit.hpp"
#include "core/research/sweep_data.hpp"

namespace vp {

struct Value {
  double v = 0, e = 0;
};

Value ratio(Value a, Value b);  // a / b, relative errors in quadrature

// Effective temperature and compressibility of one (alpha, alpha_P) group: the fit
// L* = A ln(1 + B m/M) and, at each point, T_eff/T_unit = sigma*^2 / (-dL*/dmu) and
// kappa = -(1/L*) dL*/dmu, with errors from sigma* and from the fit's covariance.
struct TeffPoint {
  const PointData* p;
  double mu;
  Value L_star, sigma_star, slope, teff, kappa, TP, TL;  // temperatures in the point's unit
};

struct TeffGroup {
  std::string label;
  double alpha = 0, alpha_p = 0;
  FitResult fit;
  bool ok = false;
  std::vector<TeffPoint> points;
};

TeffGroup teff_group(const std::vector<const PointData*>& g, const std::string& label);
std::string fit_text(const TeffGroup& g);  // the fit's parameters, correlation and chi2/dof, as a line
nlohmann::json fit_json(const TeffGroup& g);
nlohmann::json ve(Value v);  // {"value": ..., "error": ...}
// The plateau b of T_eff/T_P over M/m >= plateau_mass_ratio: weighted mean, its error
// inflated by sqrt(chi2/dof) when the points scatter more than their errors.
Value plateau(const TeffGroup& tg, double from_mass_ratio);

// "v ± e" with 6 and 2 significant digits.
std::string pm(double v, double e);

}  // namespace vp
