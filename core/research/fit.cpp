#include "core/research/fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace vp {

double FitResult::error(int k) const {
  return std::sqrt(std::max(0.0, covariance[k][k]));
}

namespace {

// Residuals r_k = (A ln(1 + B/mu_k) - y_k) / err_k, with B fitted as exp(b) so it stays positive.
struct LogLawFunctor : Eigen::DenseFunctor<double> {
  const std::vector<double>& mu;
  const std::vector<double>& y;
  const std::vector<double>& err;
  LogLawFunctor(const std::vector<double>& m, const std::vector<double>& yy, const std::vector<double>& e)
      : Eigen::DenseFunctor<double>(2, static_cast<int>(m.size())), mu(m), y(yy), err(e) {}
  int operator()(const InputType& p, ValueType& r) const {
    const double B = std::exp(p[1]);
    for (std::size_t k = 0; k < mu.size(); ++k) r[k] = (p[0] * std::log1p(B / mu[k]) - y[k]) / err[k];
    return 0;
  }
  int df(const InputType& p, JacobianType& J) const {
    const double B = std::exp(p[1]);
    for (std::size_t k = 0; k < mu.size(); ++k) {
      J(k, 0) = std::log1p(B / mu[k]) / err[k];
      J(k, 1) = p[0] * (B / (mu[k] + B)) / err[k];  // d/d(ln B)
    }
    return 0;
  }
};

FitResult linear_least_squares(const Eigen::MatrixXd& design, const Eigen::VectorXd& y, const Eigen::VectorXd& err) {
  const Eigen::VectorXd w = err.cwiseInverse();
  const Eigen::MatrixXd A = w.asDiagonal() * design;
  const Eigen::VectorXd b = w.asDiagonal() * y;
  const Eigen::MatrixXd normal = A.transpose() * A;
  const Eigen::MatrixXd cov = normal.inverse();
  const Eigen::VectorXd p = cov * (A.transpose() * b);
  FitResult f;
  f.params.assign(p.data(), p.data() + p.size());
  f.covariance.assign(p.size(), std::vector<double>(p.size()));
  for (int i = 0; i < p.size(); ++i)
    for (int j = 0; j < p.size(); ++j) f.covariance[i][j] = cov(i, j);
  f.chi2 = (A * p - b).squaredNorm();
  f.dof = static_cast<int>(y.size() - p.size());
  f.converged = std::isfinite(f.chi2);
  return f;
}

void check_inputs(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err,
                  std::size_t min_points) {
  if (x.size() != y.size() || y.size() != err.size()) throw std::invalid_argument("fit: sizes differ");
  if (x.size() < min_points) throw std::invalid_argument("fit: too few points");
  for (double e : err)
    if (!(e > 0) || !std::isfinite(e)) throw std::invalid_argument("fit: errors must be positive and finite");
}

}  // namespace

FitResult fit_log_law(const std::vector<double>& mu, const std::vector<double>& y, const std::vector<double>& err) {
  check_inputs(mu, y, err, 2);
  // Start: for mu >> B, L* ~ A B / mu; for mu << B, ~ A ln(B/mu). Fit the two end points.
  std::size_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < mu.size(); ++k) {
    if (mu[k] < mu[lo]) lo = k;
    if (mu[k] > mu[hi]) hi = k;
  }
  // Solve y_lo / y_hi = ln(1 + B/mu_lo) / ln(1 + B/mu_hi) for B by bisection in ln B.
  double best_lnB = std::log(mu[hi]), best = 1e300;
  for (double lnB = -10; lnB <= 20; lnB += 0.01) {
    const double B = std::exp(lnB);
    const double ratio = std::log1p(B / mu[lo]) / std::log1p(B / mu[hi]);
    const double miss = std::abs(ratio - y[lo] / y[hi]);
    if (miss < best) best = miss, best_lnB = lnB;
  }
  Eigen::VectorXd p(2);
  p << y[hi] / std::log1p(std::exp(best_lnB) / mu[hi]), best_lnB;
  LogLawFunctor functor(mu, y, err);
  Eigen::LevenbergMarquardt<LogLawFunctor> lm(functor);
  lm.setMaxfev(2000);
  const auto status = lm.minimize(p);
  FitResult f;
  f.converged = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall;
  Eigen::VectorXd r(mu.size());
  functor(p, r);
  f.chi2 = r.squaredNorm();
  f.dof = static_cast<int>(mu.size()) - 2;
  // Covariance of (A, B): (J^T J)^-1 in (A, ln B), then d B = B d(ln B).
  Eigen::MatrixXd J(mu.size(), 2);
  functor.df(p, J);
  Eigen::MatrixXd cov = (J.transpose() * J).inverse();
  const double B = std::exp(p[1]);
  Eigen::Matrix2d T;
  T << 1, 0, 0, B;
  cov = T * cov * T.transpose();
  f.params = {p[0], B};
  f.covariance = {{cov(0, 0), cov(0, 1)}, {cov(1, 0), cov(1, 1)}};
  if (!std::isfinite(f.chi2) || !std::isfinite(cov(0, 0))) f.converged = false;
  return f;
}

double log_law(const FitResult& fit, double mu) {
  return fit.params[0] * std::log1p(fit.params[1] / mu);
}

std::array<double, 2> log_law_slope(const FitResult& fit, double mu) {
  const double A = fit.params[0], B = fit.params[1];
  const double slope = -A * B / (mu * (mu + B));
  // gradient of the slope with respect to (A, B)
  const double dA = -B / (mu * (mu + B));
  const double dB = -A / (mu + B) / (mu + B);
  const auto& c = fit.covariance;
  const double var = dA * dA * c[0][0] + 2 * dA * dB * c[0][1] + dB * dB * c[1][1];
  return {slope, std::sqrt(std::max(0.0, var))};
}

FitResult fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err) {
  check_inputs(x, y, err, 2);
  Eigen::MatrixXd design(x.size(), 2);
  Eigen::VectorXd yy(y.size()), ee(err.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    design(k, 0) = 1;
    design(k, 1) = x[k];
    yy[k] = y[k];
    ee[k] = err[k];
  }
  return linear_least_squares(design, yy, ee);
}

std::array<double, 3> weighted_mean(const std::vector<double>& y, const std::vector<double>& err) {
  check_inputs(y, y, err, 1);
  double sw = 0, swy = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double w = 1 / (err[k] * err[k]);
    sw += w;
    swy += w * y[k];
  }
  const double mean = swy / sw;
  double chi2 = 0;
  for (std::size_t k = 0; k < y.size(); ++k) chi2 += std::pow((y[k] - mean) / err[k], 2);
  return {mean, 1 / std::sqrt(sw), chi2};
}

}  // namespace vp
