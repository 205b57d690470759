#include "core/research/derivative.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace vp {

double LocalSlopes::error(int i) const {
  return std::sqrt(std::max(0.0, covariance[i][i]));
}

namespace {

// Weighted least squares of ln L* against a polynomial in t = ln(mu / mu_at) over the points
// `rows` (errors of ln L*: err/L*). solve maps the whitened targets to the coefficients.
struct LogFit {
  Eigen::MatrixXd solve;
  Eigen::VectorXd coefficients;
  double chi2 = 0;
};

LogFit log_fit(const std::vector<double>& mu, const std::vector<double>& y, const std::vector<double>& err,
               const std::vector<int>& rows, double mu_at, int degree) {
  const int count = static_cast<int>(rows.size()), coefficients = degree + 1;
  Eigen::MatrixXd design(count, coefficients);
  Eigen::VectorXd target(count);
  for (int r = 0; r < count; ++r) {
    const int j = rows[r];
    const double t = std::log(mu[j] / mu_at), rel = err[j] / y[j];
    double power = 1 / rel;  // rows whitened by the errors
    for (int c = 0; c < coefficients; ++c, power *= t) design(r, c) = power;
    target[r] = std::log(y[j]) / rel;
  }
  LogFit f;
  f.solve = (design.transpose() * design).ldlt().solve(design.transpose());
  f.coefficients = f.solve * target;
  f.chi2 = (design * f.coefficients - target).squaredNorm();
  return f;
}

}  // namespace

LocalSlopes local_slopes(const std::vector<double>& mu, const std::vector<double>& y, const std::vector<double>& err,
                         LocalSlopeMethod method) {
  const int n = static_cast<int>(mu.size());
  if (y.size() != mu.size() || err.size() != mu.size()) throw std::invalid_argument("local_slopes: sizes differ");
  for (int k = 0; k < n; ++k)
    if (!(err[k] > 0) || !std::isfinite(err[k]) || !(y[k] > 0))
      throw std::invalid_argument("local_slopes: heights and errors must be positive and finite");
  // The points in order of ln mu; each local fit takes a run of `window` of them, centred on
  // its point where the ends allow.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return mu[a] < mu[b]; });
  for (int k = 1; k < n; ++k)
    if (!(mu[order[k]] > mu[order[k - 1]])) throw std::invalid_argument("local_slopes: repeated mass ratio");
  LocalSlopes out;
  if (n < 3) return out;  // two points give a chord, not a derivative at either
  // At most n - 2: the fit over the whole group keeps a degree of freedom (it smooths).
  const int degree = std::max(1, std::min(method.degree, n - 2));
  const int window = method.window > 0 ? std::clamp(method.window, degree + 1, n) : n;
  out.degree = degree;
  out.window = window;
  out.slope.assign(n, 0);
  out.weight.assign(n, std::vector<double>(n, 0));
  for (int rank = 0; rank < n; ++rank) {
    const int i = order[rank];
    const int first = std::clamp(rank - window / 2, 0, n - window);
    const std::vector<int> rows(order.begin() + first, order.begin() + first + window);
    // The coefficients c0, c1 are ln L* and d ln L*/d ln mu at the point: dL*/dmu = exp(c0) c1 / mu_i.
    const LogFit f = log_fit(mu, y, err, rows, mu[i], degree);
    const double height = std::exp(f.coefficients[0]), c1 = f.coefficients[1];
    out.slope[i] = height * c1 / mu[i];
    // The linear map to first order in the errors: d slope / d L*_j.
    for (int r = 0; r < window; ++r) {
      const int j = rows[r];
      const double to_target = 1 / (err[j] / y[j]) / y[j];  // d(whitened ln L*_j) / d L*_j
      out.weight[i][j] = height * (c1 * f.solve(0, r) + f.solve(1, r)) * to_target / mu[i];
    }
    if (window == n && rank == 0) {
      out.chi2 = f.chi2;
      out.dof = n - degree - 1;
    }
  }
  out.covariance.assign(n, std::vector<double>(n, 0));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int j = 0; j < n; ++j) out.covariance[a][b] += out.weight[a][j] * out.weight[b][j] * err[j] * err[j];
  out.ok = true;
  for (double s : out.slope) out.ok = out.ok && std::isfinite(s);
  return out;
}

}  // namespace vp
