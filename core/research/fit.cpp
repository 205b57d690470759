#include "core/research/fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>
#include <unsupported/Eigen/SpecialFunctions>

namespace vp {

double FitResult::error(int k) const {
  return std::sqrt(std::max(0.0, covariance[k][k]));
}

namespace {

// Whether Levenberg-Marquardt stopped at a minimum (not on its evaluation budget).
bool minimized(Eigen::LevenbergMarquardtSpace::Status status) {
  return status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
         status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
         status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
         status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall;
}

// Residuals r_k = (L*(mu_k) - y_k) / err_k of a law, with B fitted as exp(b) so it stays
// positive: parameters (A, ln B[, C]).
struct MassLawFunctor : Eigen::DenseFunctor<double> {
  MassLaw law;
  const std::vector<double>& mu;
  const std::vector<double>& y;
  const std::vector<double>& err;
  MassLawFunctor(MassLaw l, int params, const std::vector<double>& m, const std::vector<double>& yy,
                 const std::vector<double>& e)
      : Eigen::DenseFunctor<double>(params, static_cast<int>(m.size())), law(l), mu(m), y(yy), err(e) {}
  double correction(const InputType& p, double m) const { return law == MassLaw::log ? 1.0 : 1 + p[2] / m; }
  int operator()(const InputType& p, ValueType& r) const {
    const double B = std::exp(p[1]);
    for (std::size_t k = 0; k < mu.size(); ++k)
      r[k] = (p[0] * std::log1p(B / mu[k]) * correction(p, mu[k]) - y[k]) / err[k];
    return 0;
  }
  int df(const InputType& p, JacobianType& J) const {
    const double B = std::exp(p[1]);
    for (std::size_t k = 0; k < mu.size(); ++k) {
      const double ln = std::log1p(B / mu[k]), c = correction(p, mu[k]);
      J(k, 0) = ln * c / err[k];
      J(k, 1) = p[0] * (B / (mu[k] + B)) * c / err[k];  // d/d(ln B)
      if (law == MassLaw::log_corrected) J(k, 2) = p[0] * ln / mu[k] / err[k];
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

// Values and their covariance as Eigen objects ("WHAT: sizes differ" / "... is not square").
void as_eigen(const std::vector<double>& y, const std::vector<std::vector<double>>& cov, const char* what,
              Eigen::VectorXd& values, Eigen::MatrixXd& covariance) {
  const int n = static_cast<int>(y.size());
  if (cov.size() != y.size()) throw std::invalid_argument(std::string(what) + ": sizes differ");
  values.resize(n);
  covariance.resize(n, n);
  for (int a = 0; a < n; ++a) {
    if (cov[a].size() != y.size()) throw std::invalid_argument(std::string(what) + ": covariance is not square");
    for (int b = 0; b < n; ++b) covariance(a, b) = cov[a][b];
    values[a] = y[a];
  }
}

}  // namespace

const char* mass_law_key(MassLaw law) {
  return law == MassLaw::log ? "log" : "log_corrected";
}

const char* mass_law_formula(MassLaw law) {
  return law == MassLaw::log ? "L* = A ln(1 + B m/M)" : "L* = A ln(1 + B m/M) (1 + C m/M)";
}

std::vector<std::string> mass_law_params(MassLaw law) {
  if (law == MassLaw::log) return {"A", "B"};
  return {"A", "B", "C"};
}

bool mass_law_from_key(const std::string& key, MassLaw& law) {
  for (MassLaw l : {MassLaw::log, MassLaw::log_corrected})
    if (key == mass_law_key(l)) {
      law = l;
      return true;
    }
  return false;
}

FitResult fit_mass_law(MassLaw law, const std::vector<double>& mu, const std::vector<double>& y,
                       const std::vector<double>& err) {
  const int params = law == MassLaw::log ? 2 : 3;
  check_inputs(mu, y, err, static_cast<std::size_t>(params));
  // Start: for mu >> B, L* ~ A B / mu; for mu << B, ~ A ln(B/mu). Fit the two end points.
  std::size_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < mu.size(); ++k) {
    if (mu[k] < mu[lo]) lo = k;
    if (mu[k] > mu[hi]) hi = k;
  }
  // Solve y_lo / y_hi = ln(1 + B/mu_lo) / ln(1 + B/mu_hi) for B by a scan in ln B.
  double best_lnB = std::log(mu[hi]), best = 1e300;
  for (double lnB = -10; lnB <= 20; lnB += 0.01) {
    const double B = std::exp(lnB);
    const double ratio = std::log1p(B / mu[lo]) / std::log1p(B / mu[hi]);
    const double miss = std::abs(ratio - y[lo] / y[hi]);
    if (miss < best) best = miss, best_lnB = lnB;
  }
  Eigen::VectorXd p = Eigen::VectorXd::Zero(params);  // the correction starts at C = 0
  p[0] = y[hi] / std::log1p(std::exp(best_lnB) / mu[hi]);
  p[1] = best_lnB;
  MassLawFunctor functor(law, params, mu, y, err);
  Eigen::LevenbergMarquardt<MassLawFunctor> lm(functor);
  lm.setMaxfev(4000);
  const auto status = lm.minimize(p);
  FitResult f;
  f.converged = minimized(status);
  Eigen::VectorXd r(mu.size());
  functor(p, r);
  f.chi2 = r.squaredNorm();
  f.dof = static_cast<int>(mu.size()) - params;
  // Covariance: (J^T J)^-1 in (A, ln B, ...), then d B = B d(ln B).
  Eigen::MatrixXd J(mu.size(), params);
  functor.df(p, J);
  Eigen::MatrixXd cov = (J.transpose() * J).inverse();
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(params, params);
  T(1, 1) = std::exp(p[1]);
  cov = T * cov * T.transpose();
  f.params.assign(p.data(), p.data() + params);
  f.params[1] = std::exp(p[1]);
  f.covariance.assign(params, std::vector<double>(params));
  for (int a = 0; a < params; ++a)
    for (int b = 0; b < params; ++b) f.covariance[a][b] = cov(a, b);
  if (!std::isfinite(f.chi2) || !cov.allFinite()) f.converged = false;
  return f;
}

namespace {
// Residuals (model(p, x_k) - y_k) / err_k of any model, for fit_model.
struct ModelFunctor : Eigen::DenseFunctor<double> {
  const Model& model;
  const std::vector<double>& x;
  const std::vector<double>& y;
  const std::vector<double>& err;
  ModelFunctor(const Model& m, int params, const std::vector<double>& xx, const std::vector<double>& yy,
               const std::vector<double>& e)
      : Eigen::DenseFunctor<double>(params, static_cast<int>(xx.size())), model(m), x(xx), y(yy), err(e) {}
  int operator()(const InputType& p, ValueType& r) const {
    const std::vector<double> params(p.data(), p.data() + p.size());
    for (std::size_t k = 0; k < x.size(); ++k) r[k] = (model(params, x[k]) - y[k]) / err[k];
    return 0;
  }
};
}  // namespace

FitResult fit_model(const Model& model, const std::vector<double>& start, const std::vector<double>& x,
                    const std::vector<double>& y, const std::vector<double>& err) {
  const int params = static_cast<int>(start.size());
  FitResult f;
  if (x.size() < start.size() || start.empty()) return f;
  Eigen::NumericalDiff<ModelFunctor, Eigen::Central> functor(ModelFunctor(model, params, x, y, err));
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<ModelFunctor, Eigen::Central>> lm(functor);
  lm.setMaxfev(4000);
  Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(start.data(), params);
  const auto status = lm.minimize(p);
  f.converged = minimized(status);
  Eigen::VectorXd r(x.size());
  functor(p, r);
  Eigen::MatrixXd J(x.size(), params);
  functor.df(p, J);
  const Eigen::MatrixXd cov = (J.transpose() * J).inverse();
  f.chi2 = r.squaredNorm();
  f.dof = static_cast<int>(x.size()) - params;
  f.params.assign(p.data(), p.data() + params);
  f.covariance.assign(params, std::vector<double>(params));
  for (int a = 0; a < params; ++a)
    for (int b = 0; b < params; ++b) f.covariance[a][b] = cov(a, b);
  if (!std::isfinite(f.chi2) || !cov.allFinite()) f.converged = false;
  return f;
}

double mass_law(MassLaw law, const FitResult& fit, double mu) {
  const double log_law = fit.params[0] * std::log1p(fit.params[1] / mu);
  return law == MassLaw::log ? log_law : log_law * (1 + fit.params[2] / mu);
}

double mass_law_slope(MassLaw law, const FitResult& fit, double mu) {
  const double A = fit.params[0], B = fit.params[1];
  const double log_slope = -A * B / (mu * (mu + B));
  if (law == MassLaw::log) return log_slope;
  const double C = fit.params[2];
  return log_slope * (1 + C / mu) - A * std::log1p(B / mu) * C / (mu * mu);
}

std::vector<double> mass_law_slope_gradient(MassLaw law, const FitResult& fit, double mu) {
  // Central differences: the slope is smooth in its parameters, and one formula serves every law.
  std::vector<double> gradient(fit.params.size());
  for (std::size_t k = 0; k < fit.params.size(); ++k) {
    const double h = 1e-6 * std::max(std::abs(fit.params[k]), 1e-3);
    FitResult up = fit, down = fit;
    up.params[k] += h;
    down.params[k] -= h;
    gradient[k] = (mass_law_slope(law, up, mu) - mass_law_slope(law, down, mu)) / (2 * h);
  }
  return gradient;
}

FitResult fit_log_law(const std::vector<double>& mu, const std::vector<double>& y, const std::vector<double>& err) {
  return fit_mass_law(MassLaw::log, mu, y, err);
}

double log_law(const FitResult& fit, double mu) {
  return mass_law(MassLaw::log, fit, mu);
}

std::array<double, 2> log_law_slope(const FitResult& fit, double mu) {
  const std::vector<double> g = mass_law_slope_gradient(MassLaw::log, fit, mu);
  double var = 0;
  for (std::size_t a = 0; a < g.size(); ++a)
    for (std::size_t b = 0; b < g.size(); ++b) var += g[a] * fit.covariance[a][b] * g[b];
  return {mass_law_slope(MassLaw::log, fit, mu), std::sqrt(std::max(0.0, var))};
}

// y = sum_k c_k x^k, k = 0 .. degree, weights 1/err^2.
FitResult fit_polynomial(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err,
                         int degree) {
  check_inputs(x, y, err, static_cast<std::size_t>(degree + 1));
  Eigen::MatrixXd design(x.size(), degree + 1);
  Eigen::VectorXd yy(y.size()), ee(err.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    double power = 1;
    for (int c = 0; c <= degree; ++c, power *= x[k]) design(k, c) = power;
    yy[k] = y[k];
    ee[k] = err[k];
  }
  return linear_least_squares(design, yy, ee);
}

FitResult fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err) {
  return fit_polynomial(x, y, err, 1);
}

FitResult fit_parabola(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err) {
  return fit_polynomial(x, y, err, 2);
}

FitResult fit_line_correlated(const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<std::vector<double>>& cov) {
  if (x.size() != y.size() || cov.size() != y.size()) throw std::invalid_argument("fit: sizes differ");
  if (x.size() < 2) throw std::invalid_argument("fit: too few points");
  const int n = static_cast<int>(y.size());
  Eigen::MatrixXd C(n, n), design(n, 2);
  Eigen::VectorXd yy(n);
  for (int a = 0; a < n; ++a) {
    if (cov[a].size() != y.size()) throw std::invalid_argument("fit: covariance is not square");
    for (int b = 0; b < n; ++b) C(a, b) = cov[a][b];
    design(a, 0) = 1;
    design(a, 1) = x[a];
    yy[a] = y[a];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(C);
  const Eigen::VectorXd lambda = eigen.eigenvalues();  // ascending
  if (!(lambda[n - 1] > 0)) throw std::invalid_argument("fit: covariance is not positive");
  const double floor = 1e-10 * lambda[n - 1];
  // Pseudo-inverse over the directions the data vary in; a value fixed by the others (a
  // covariance of lower rank, e.g. quantities that do not change when every L* is scaled)
  // gives no freedom.
  Eigen::VectorXd inv_lambda = Eigen::VectorXd::Zero(n);
  int rank = 0;
  for (int k = 0; k < n; ++k)
    if (lambda[k] > floor) inv_lambda[k] = 1 / lambda[k], ++rank;
  const Eigen::MatrixXd pinv = eigen.eigenvectors() * inv_lambda.asDiagonal() * eigen.eigenvectors().transpose();
  Eigen::MatrixXd A;  // params = A y
  if (rank == n) {
    // Generalised least squares: the best linear unbiased estimate.
    A = (design.transpose() * pinv * design).inverse() * design.transpose() * pinv;
  } else {
    // Weighted by the variances alone, with the full covariance carried through (sandwich).
    const Eigen::VectorXd w = C.diagonal().cwiseInverse();
    A = (design.transpose() * w.asDiagonal() * design).inverse() * design.transpose() * w.asDiagonal();
  }
  const Eigen::VectorXd p = A * yy;
  const Eigen::MatrixXd pc = A * C * A.transpose();
  const Eigen::VectorXd r = yy - design * p;
  FitResult f;
  f.params = {p[0], p[1]};
  f.covariance = {{pc(0, 0), pc(0, 1)}, {pc(1, 0), pc(1, 1)}};
  f.chi2 = r.dot(pinv * r);
  f.dof = rank - 2;
  f.converged = std::isfinite(f.chi2) && pc.allFinite();
  return f;
}

FitResult fit_line_equal_weights(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<std::vector<double>>& cov) {
  if (x.size() != y.size() || cov.size() != y.size()) throw std::invalid_argument("fit: sizes differ");
  if (x.size() < 2) throw std::invalid_argument("fit: too few points");
  const int n = static_cast<int>(y.size());
  Eigen::VectorXd yy;
  Eigen::MatrixXd C;
  as_eigen(y, cov, "fit", yy, C);
  Eigen::MatrixXd design(n, 2);
  for (int a = 0; a < n; ++a) design(a, 0) = 1, design(a, 1) = x[a];
  const Eigen::MatrixXd A = (design.transpose() * design).inverse() * design.transpose();  // params = A y
  const Eigen::VectorXd p = A * yy;
  const Eigen::MatrixXd pc = A * C * A.transpose();
  FitResult f;
  f.params = {p[0], p[1]};
  f.covariance = {{pc(0, 0), pc(0, 1)}, {pc(1, 0), pc(1, 1)}};
  std::vector<double> r(n);
  for (int a = 0; a < n; ++a) r[a] = yy[a] - p[0] - p[1] * x[a];
  const auto [chi2, rank] = chi2_correlated(r, cov);
  f.chi2 = chi2;
  f.dof = rank - 2;
  f.converged = std::isfinite(f.chi2) && pc.allFinite();
  return f;
}

std::pair<double, int> chi2_correlated(const std::vector<double>& r, const std::vector<std::vector<double>>& cov) {
  const int n = static_cast<int>(r.size());
  Eigen::VectorXd rr;
  Eigen::MatrixXd C;
  as_eigen(r, cov, "chi2", rr, C);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(C);
  const Eigen::VectorXd lambda = eigen.eigenvalues();  // ascending
  const double cut = lambda.size() ? 1e-12 * std::abs(lambda[lambda.size() - 1]) : 0;
  const Eigen::VectorXd projected = eigen.eigenvectors().transpose() * rr;
  double chi2 = 0;
  int rank = 0;
  for (int k = 0; k < n; ++k)
    if (lambda[k] > cut) {
      chi2 += projected[k] * projected[k] / lambda[k];
      ++rank;
    }
  return {chi2, rank};
}

FitResult inflated(FitResult f) {
  const double scale = f.dof > 0 ? std::max(1.0, f.reduced_chi2()) : 1.0;
  for (auto& row : f.covariance)
    for (double& c : row) c *= scale;
  return f;
}

std::array<double, 3> correlated_mean(const std::vector<double>& y, const std::vector<std::vector<double>>& cov) {
  const int n = static_cast<int>(y.size());
  if (n < 1) throw std::invalid_argument("mean: sizes differ");
  Eigen::VectorXd yy;
  Eigen::MatrixXd C;
  as_eigen(y, cov, "mean", yy, C);
  const Eigen::LLT<Eigen::MatrixXd> llt(C);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("mean: covariance is not positive definite");
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd w = llt.solve(ones);  // C^-1 1
  const double precision = ones.dot(w);
  const double mean = w.dot(yy) / precision;
  const Eigen::VectorXd r = yy - mean * ones;
  return {mean, 1 / std::sqrt(precision), r.dot(llt.solve(r))};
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

double chi2_p_value(double chi2, int dof) {
  if (dof < 1 || !(chi2 >= 0)) return std::numeric_limits<double>::quiet_NaN();
  return Eigen::numext::igammac(0.5 * dof, 0.5 * chi2);
}

}  // namespace vp
