// Exact results of docs/MODEL.md section 5: polygamma functions and the moments of the piston
// height of point particles in equilibrium under a piston (the tests' and the method check's truth).
#pragma once

#include <cmath>

namespace vp::exact {

// psi^(n)(x) for n >= 0, x > 0: recurrence up to x >= 20, then the asymptotic series.
inline double polygamma(int n, double x) {
  static const double bernoulli[] = {1.0 / 6, -1.0 / 30, 1.0 / 42, -1.0 / 30, 5.0 / 66, -691.0 / 2730, 7.0 / 6};
  double shift = 0;
  double factorial_n = 1;
  for (int k = 2; k <= n; ++k) factorial_n *= k;
  const double sign_n = (n % 2 == 0) ? 1 : -1;  // (-1)^n
  while (x < 20) {
    // psi^(n)(x) = psi^(n)(x+1) - (-1)^n n! / x^(n+1)   (n = 0: psi(x) = psi(x+1) - 1/x)
    shift -= sign_n * factorial_n / std::pow(x, n + 1);
    x += 1;
  }
  double s;
  if (n == 0) {
    s = std::log(x) - 0.5 / x;
    for (int k = 1; k <= 7; ++k) s -= bernoulli[k - 1] / (2 * k * std::pow(x, 2 * k));
  } else {
    // (-1)^(n+1) [ (n-1)!/x^n + n!/(2 x^(n+1)) + sum_k B_2k (2k+n-1)!/((2k)! x^(2k+n)) ]
    double fact_nm1 = factorial_n / n;
    s = fact_nm1 / std::pow(x, n) + factorial_n / (2 * std::pow(x, n + 1));
    for (int k = 1; k <= 7; ++k) {
      double ratio = 1;  // (2k+n-1)! / (2k)!
      for (int j = 2 * k + 1; j <= 2 * k + n - 1; ++j) ratio *= j;
      s += bernoulli[k - 1] * ratio / std::pow(x, 2 * k + n);
    }
    s *= -sign_n;  // (-1)^(n+1)
  }
  return s + shift;
}

// Point particles: x = exp(-m g Z / T) is Beta(M/m, N+1), so the cumulants of Z are
// kappa_k = (T/(m g))^k (-1)^k [psi^(k-1)(a) - psi^(k-1)(a+b)].
struct PistonMoments {
  double L, sigma, ell3, ell4;
};

inline PistonMoments equilibrium_points(int n, double mass_ratio, double temperature, double mass, double g) {
  const double a = mass_ratio, b = n + 1.0, unit = temperature / (mass * g);
  const double k1 = polygamma(0, a + b) - polygamma(0, a);
  const double k2 = polygamma(1, a) - polygamma(1, a + b);
  const double k3 = -(polygamma(2, a) - polygamma(2, a + b));
  const double k4 = polygamma(3, a) - polygamma(3, a + b);
  return {unit * k1, unit * std::sqrt(k2), k3 / std::pow(k2, 1.5), 3 + k4 / (k2 * k2)};
}

}  // namespace vp::exact
