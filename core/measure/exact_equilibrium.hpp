// Exact results of docs/MODEL.md section 5: polygamma functions and the moments of the piston
// height of point particles in equilibrium under a piston (the tests' and the method check's truth).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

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

// The hard-disk second virial coefficient B2 = pi d^2/2 (an area).
inline double hard_disk_b2(double diameter) {
  return 3.14159265358979323846 * diameter * diameter / 2;
}

// The number density against height (disks per unit height, all N of them) in equilibrium
// under a piston, averaged over the piston's motion. Point particles, exactly: with u = m g/T
// and a = M/m, n_p(z) = C e^{-u z} int_z^inf e^{-a u Z} (1 - e^{-u Z})^(N-1) dZ (the joint
// Boltzmann weight integrated over the piston's height Z and the other N - 1 particles), C
// such that it integrates to N. Disks, to first order in density: at a given pressure (the
// weight above) each takes `b2_over_width` = B2/W more height per disk (B2 = pi d^2/2), so the
// point profile's height z_p maps to z0 + z_p + (B2/W) N_below(z_p), where the density is
// n_p / (1 + (B2/W) n_p); z0 = d/2, where the centres start (0 and 0: point particles). Each
// of `bins` bins of width `bin` from z = 0: its count over its width.
inline std::vector<double> equilibrium_density_profile(int n, double mass_ratio, double temperature, double mass,
                                                       double g, double z0, double b2_over_width, double bin,
                                                       int bins) {
  const double u = mass * g / temperature;
  // on a fine grid in the scaled point height s = u z_p, from far above the top down:
  // J(s) = int_s^inf e^{-a t} (1 - e^{-t})^(N-1) dt (in logs: the power underflows near 0)
  const double top = u * bin * bins + 40 / mass_ratio + 40;
  const int steps = 4000 + 8 * bins;
  const double h = top / steps;
  const auto integrand = [&](double t) {
    return t > 0 ? std::exp(-mass_ratio * t + (n - 1) * std::log1p(-std::exp(-t))) : 0.0;
  };
  std::vector<double> J(static_cast<std::size_t>(steps) + 1, 0.0);
  for (int k = steps - 1; k >= 0; --k) J[k] = J[k + 1] + 0.5 * h * (integrand(k * h) + integrand((k + 1) * h));
  std::vector<double> point(J.size());  // n_p at s = k h, per unit height, to be normalised
  double total = 0;
  for (std::size_t k = 0; k < J.size(); ++k) {
    point[k] = std::exp(-static_cast<double>(k) * h) * J[k];
    if (k > 0) total += 0.5 * (point[k] + point[k - 1]) * h / u;
  }
  // the disks' heights z(s) and the count below each; a bin's density is its count over its width
  std::vector<double> z(J.size()), below(J.size(), 0.0);
  for (std::size_t k = 0; k < J.size(); ++k) {
    if (k > 0) below[k] = below[k - 1] + 0.5 * n * (point[k - 1] + point[k]) / total * h / u;
    z[k] = z0 + static_cast<double>(k) * h / u + b2_over_width * below[k];
  }
  const auto count_below = [&](double height) {  // (interpolated; z increases with k)
    if (height <= z.front()) return 0.0;
    const auto it = std::lower_bound(z.begin(), z.end(), height);
    if (it == z.end()) return below.back();
    const std::size_t k = static_cast<std::size_t>(it - z.begin());
    return below[k - 1] + (below[k] - below[k - 1]) * (height - z[k - 1]) / (z[k] - z[k - 1]);
  };
  std::vector<double> out(static_cast<std::size_t>(bins), 0.0);
  for (int b = 0; b < bins; ++b) out[b] = (count_below((b + 1) * bin) - count_below(b * bin)) / bin;
  return out;
}

}  // namespace vp::exact
