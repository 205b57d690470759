// The few transcendental functions a trajectory depends on, from + - * / (and sqrt) alone, so
// that their values are the same on every build: the C library's log and pow are correctly
// rounded nowhere and differ between glibc and emscripten's libc in the last bits, which made
// a seed's trajectory differ between the native program and the page. The random start's
// Maxwellian and the thermal wall's draws go through portable_log, the rows' height of wide
// columns through portable_cbrt.
#pragma once

#include <cstdint>
#include <cstring>

namespace vp {

// log(x) for finite x > 0 (the samplers' arguments lie in (0, 1]), within 1.5 ulp of the exact
// value: x = m 2^e with m in [sqrt(1/2), sqrt(2)), then log m = 2 atanh(s), s = (m - 1) / (m + 1),
// by its series (|s| < 0.172: eleven terms leave less than 1e-17) arranged as in fdlibm's log,
// and e ln 2 in two parts (the first exact in e ln2_hi). Subnormal x are scaled up first. Every operation is an IEEE
// + - * / on doubles in a fixed order (the build forbids fused multiply-adds), so the result
// is a function of x's bits alone.
inline double portable_log(double x) {
  int e = 0;
  if (x < 0x1p-1022) {  // subnormal: into the normal range first
    x *= 0x1p54;
    e = -54;
  }
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  e += static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;  // m in [1, 2)
  double m;
  std::memcpy(&m, &bits, sizeof m);
  if (m > 1.4142135623730951) {  // into [sqrt(1/2), sqrt(2))
    m *= 0.5;
    ++e;
  }
  const double f = m - 1;  // exact (Sterbenz)
  const double s = f / (2 + f);
  const double s2 = s * s;
  // 2 atanh(s) = 2 s + s R, R = 2 s^2/3 + 2 s^4/5 + ... (Horner from the smallest term), and
  // 2 s = f - s f: log m = f - (f^2/2 - s (f^2/2 + R)), where the large part f is exact
  double r = 2.0 / 23;
  for (int k = 10; k >= 1; --k) r = r * s2 + 2.0 / (2 * k + 1);
  r *= s2;
  const double half_f2 = 0.5 * f * f;
  const double log_m = f - (half_f2 - s * (half_f2 + r));
  constexpr double ln2_hi = 6.93147180369123816490e-01;  // ln 2's first 32 bits: e * ln2_hi is exact
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e);
  return de * ln2_hi + (de * ln2_lo + log_m);
}

// The cube root of x >= 0 by Newton's iteration from above, a fixed number of steps (each
// shrinks the excess by at least a third, then squares the error): within a few ulp of
// the exact value (4 ulp at worst, measured over 1e-10 .. 1e30), which the grid's sizing needs.
inline double portable_cbrt(double x) {
  if (!(x > 0)) return 0;
  double y = x > 1 ? 1 + x / 3 : 1;  // at or above the root, where Newton descends monotonically
  for (int k = 0; k < 200; ++k) {
    const double next = (2 * y + x / (y * y)) / 3;
    if (!(next < y)) break;  // converged (the same step on every build)
    y = next;
  }
  return y;
}

}  // namespace vp
