// Weighted least-squares fits used by the analysis: the laws L*(M/m) of the piston height,
// straight lines and means (correlated or not). Each gives its parameters, their covariance and the
// reduced chi-square.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <utility>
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

// The laws L*(mu) of the piston's mean height against mu = M/m that a plan may fit
// (`[analysis] law`): the research's, and one with a correction of first order in m/M for
// data the research's law does not fit.
enum class MassLaw {
  log,            // L* = A ln(1 + B/mu)                (params A, B)
  log_corrected,  // L* = A ln(1 + B/mu) (1 + C/mu)     (params A, B, C)
};
const char* mass_law_key(MassLaw law);                  // "log", "log_corrected"
const char* mass_law_formula(MassLaw law);              // "L* = A ln(1 + B m/M)", ...
std::vector<std::string> mass_law_params(MassLaw law);  // "A", "B"[, "C"]
// The law named by `key`; false if there is none.
bool mass_law_from_key(const std::string& key, MassLaw& law);

// The law fitted by Levenberg-Marquardt (Eigen), weights 1/err^2. The covariance is
// (J^T W J)^-1, not rescaled by the reduced chi-square.
FitResult fit_mass_law(MassLaw law, const std::vector<double>& mu, const std::vector<double>& y,
                       const std::vector<double>& err);
double mass_law(MassLaw law, const FitResult& fit, double mu);
// dL*/dmu at mu.
double mass_law_slope(MassLaw law, const FitResult& fit, double mu);
// The gradient of dL*/dmu at mu with respect to the parameters: the slopes' covariance at
// two masses is gradient(mu1)^T C gradient(mu2).
std::vector<double> mass_law_slope_gradient(MassLaw law, const FitResult& fit, double mu);

// The research's law (MassLaw::log), as above.
FitResult fit_log_law(const std::vector<double>& mu, const std::vector<double>& y, const std::vector<double>& err);
double log_law(const FitResult& fit, double mu);
// dL*/dmu at mu, and its standard error from the parameter covariance.
std::array<double, 2> log_law_slope(const FitResult& fit, double mu);

// Any model y = model(params, x) through (x, y, err) by Levenberg-Marquardt with numerical
// derivatives, from `start`: its parameters, their covariance ((J^T J)^-1) and chi2.
using Model = std::function<double(const std::vector<double>& params, double x)>;
FitResult fit_model(const Model& model, const std::vector<double>& start, const std::vector<double>& x,
                    const std::vector<double>& y, const std::vector<double>& err);

// y = a + b x, weights 1/err^2 (params {a, b}).
// y = sum_k c_k x^k, k = 0 .. degree, weights 1/err^2 (params c_0 .. c_degree).
FitResult fit_polynomial(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err,
                         int degree);
FitResult fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err);

// y = a + b x + c x^2, weights 1/err^2 (params {a, b, c}).
FitResult fit_parabola(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err);

// y = a + b x for correlated y (covariance `cov`), params {a, b}: generalised least squares;
// for a singular covariance, weighted by the variances with the full covariance propagated
// (chi2 from its pseudo-inverse, dof = its rank - 2).
FitResult fit_line_correlated(const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<std::vector<double>>& cov);
// The line by ordinary (equal-weight) least squares, its parameters' covariance carried
// through from `cov`, chi2 of its residuals with `cov`: a slope whose meaning does not depend
// on the errors, where generalised least squares weights masses by how well each is measured.
FitResult fit_line_equal_weights(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<std::vector<double>>& cov);

// The fit with its covariance scaled by chi2/dof where that exceeds 1 (the PDG convention:
// points that scatter more than their errors say the line or law is only approximate).
FitResult inflated(FitResult f);

// r^T C^-1 r for residuals r with covariance C (a pseudo-inverse where C is singular), and
// the rank of C (the chi-square's degrees of freedom).
std::pair<double, int> chi2_correlated(const std::vector<double>& r, const std::vector<std::vector<double>>& cov);

// P(a chi-square with `dof` degrees of freedom exceeds chi2): the complemented incomplete gamma
// function Q(dof/2, chi2/2) (Eigen's); NaN for dof < 1 or a chi2 that is not a number >= 0.
double chi2_p_value(double chi2, int dof);

// Inverse-variance weighted mean {value, error, chi2 about it}.
std::array<double, 3> weighted_mean(const std::vector<double>& y, const std::vector<double>& err);
// The generalised least-squares mean of correlated values {value, error, chi2 about it}.
std::array<double, 3> correlated_mean(const std::vector<double>& y, const std::vector<std::vector<double>>& cov);

}  // namespace vp
