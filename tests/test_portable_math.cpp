// The engine's own log and cube root: close to the C library's (long double) values, exact
// where the value is, and the same bits however they are reached.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/portable_math.hpp"
#include "core/engine/rng.hpp"

using namespace vp;

namespace {

// |got - exact| in units of the last place of the exact value.
double ulps(double got, long double exact) {
  const double e = static_cast<double>(exact);
  const double unit = std::nextafter(std::fabs(e), INFINITY) - std::fabs(e);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact)) / unit;
}

}  // namespace

TEST_CASE("portable_log: within 1.5 ulp of log for 0 < x <= 1 and beyond, exact at 1 and -ln 2 at 1/2",
          "[portable_math]") {
  Rng rng(3, 1);
  double worst = 0;
  for (int k = 0; k < 300000; ++k) {
    double x = rng.uniform_open0();
    if (k % 3 == 1) x = std::ldexp(x, -static_cast<int>(rng.next() % 1070));  // down to the subnormals
    if (k % 3 == 2) x = 1 - 1e-3 * x;                                         // just below 1
    if (!(x > 0)) continue;
    worst = std::max(worst, ulps(portable_log(x), std::log(static_cast<long double>(x))));
  }
  CHECK(worst < 1.5);
  CHECK(portable_log(1.0) == 0.0);
  CHECK(portable_log(0.5) == -0.6931471805599453);  // -ln 2 rounded
  CHECK(ulps(portable_log(0x1p-1074), std::log(static_cast<long double>(0x1p-1074))) < 1.5);
  CHECK(ulps(portable_log(1e300), std::log(1e300L)) < 1.5);
}

TEST_CASE("portable_cbrt: within 4 ulp of cbrt, exact on cubes", "[portable_math]") {
  double worst = 0;
  for (double x = 1e-10; x < 1e30; x *= 1.37)
    worst = std::max(worst, ulps(portable_cbrt(x), std::cbrt(static_cast<long double>(x))));
  CHECK(worst <= 4);
  CHECK(portable_cbrt(8) == 2);
  CHECK(portable_cbrt(1) == 1);
  CHECK(portable_cbrt(0) == 0);
  CHECK(portable_cbrt(1e30) == Approx(1e10).epsilon(1e-15));
}

TEST_CASE("the samplers: the thermal wall's normal speed has the flux-weighted Maxwellian's moments",
          "[portable_math][rng]") {
  // v exp(-v^2/2): <v> = sqrt(pi/2), <v^2> = 2; variance of v^2 is 4
  Rng rng(11, 2);
  const int n = 400000;
  double s1 = 0, s2 = 0;
  for (int k = 0; k < n; ++k) {
    const double v = rng.wall_normal_speed();
    REQUIRE(v >= 0);
    s1 += v;
    s2 += v * v;
  }
  const double mean = s1 / n, mean2 = s2 / n;
  const double se_mean = std::sqrt((2 - M_PI / 2) / n), se_mean2 = std::sqrt(4.0 / n);
  CHECK(std::fabs(mean - std::sqrt(M_PI / 2)) < 4 * se_mean);  // 4 standard errors
  CHECK(std::fabs(mean2 - 2) < 4 * se_mean2);
}
