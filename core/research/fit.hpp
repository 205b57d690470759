// Weighted least-squares fits used by the analysis: the logarithmic law L*(M/m) of the
// piston height, and straight lines. Each gives its parameters, their covariance and the
// reduced chi-square.
#pragma once

#include <array>
#include <vector>

namespace vp {

struct FitResult {
  std::vector<double> params;
  std::vector<std::vector<double>> covariance;
  double chi2 = 0;
  int dof = 0;
  bool converged = false;
  double reduced_chi2() const { return dof > 0 ? chi2 / dof : 0; }
  double error(int k) const;
};

// L* = A ln(1 + B / mu) by Levenberg-Marquardt (Eigen), weights 1/err^2; mu = M/m.
// The covariance is (J^T W J)^-1, not rescaled by the reduced chi-square.
FitResult fit_log_law(const std::vector<double>& mu, const std::vector<double>& y, const std::vector<double>& err);
double log_law(const FitResult& fit, double mu);
// dL*/dmu at mu, and its standard error from the parameter covariance.
std::array<double, 2> log_law_slope(const FitResult& fit, double mu);

// y = a + b x, weights 1/err^2 (params {a, b}).
FitResult fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err);

// Inverse-variance weighted mean {value, error, chi2 about it}.
std::array<double, 3> weighted_mean(const std::vector<double>& y, const std::vector<double>& err);

}  // namespace vp
