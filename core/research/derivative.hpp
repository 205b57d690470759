// The derivative dL*/dmu of the piston's mean height against the mass ratio mu = M/m at every
// point of a group, without a physical law: weighted local cubics of ln L* in ln mu over the
// six nearest points, differentiated at each point. In logs L* is nearly a
// straight line (~ 1/mu for heavy pistons, slowly bending for light ones), where a polynomial
// of L* itself is not. The research fitted L* = A ln(1 + B/mu) only to smooth a noisy
// numerical derivative; where that law does not fit (chi2/dof of 5 to 100 at the quick
// profile's precision, 68 to 2560 at the settle profile's fig10 grid) its derivative carries a
// model error that its errors do not include.
//
// To first order in the errors (0.1-1% here) the estimate at every point is a linear
// combination of the points' L*, so its covariance follows from theirs (independent runs):
// slopes at different points share points and are correlated, which the quantities built
// from several slopes (the plateau b, the log-log slope of kappa) take into account.
// docs/OUTPUT.md says why this method (tests/test_derivative.cpp measures the candidates).
#pragma once

#include <vector>

namespace vp {

struct LocalSlopeMethod {
  int window = 6;  // points in each fit, the nearest in ln mu (0: all the group's points)
  int degree = 3;  // of the polynomial (at most n - 2 for n points: one degree of freedom left)
};

struct LocalSlopes {
  bool ok = false;             // false: fewer than 3 points
  int degree = 0, window = 0;  // as used
  double chi2 = 0;             // of the fit over all points (window = all), with its degrees of freedom
  int dof = 0;
  std::vector<double> slope;  // dL*/dmu at each point (the input order)
  // weight[i][j] = d slope[i] / d y[j]: the linear map from errors of the L* to the slopes
  std::vector<std::vector<double>> weight;
  std::vector<std::vector<double>> covariance;  // of the slopes, from the errors of the L*
  double error(int i) const;
};

// mu need not be sorted; y > 0, err > 0. Throws std::invalid_argument on repeated masses.
LocalSlopes local_slopes(const std::vector<double>& mu, const std::vector<double>& y, const std::vector<double>& err,
                         LocalSlopeMethod method = {});

}  // namespace vp
