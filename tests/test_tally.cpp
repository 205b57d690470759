// Exact time integrals of piston flights and the dwell histogram.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/tally.hpp"

using namespace vp;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("piston flight integrals equal the analytic integrals of a parabola", "[tally]") {
  const double z0 = 103.0, v0 = 7.0, g = 2.0, T = 5.5, ref = 100.0;
  Tally t;
  add_piston_flight(t, nullptr, z0, v0, g, T, ref);
  // (Z - ref)(s) = a + v0 s - g s^2 / 2 with a = 3; integrate powers by fine Simpson as reference
  auto integral = [&](auto f) {
    const int n = 200000;
    double sum = 0;
    for (int k = 0; k <= n; ++k) {
      const double s = T * k / n;
      const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
      sum += w * f(s);
    }
    return sum * T / n / 3;
  };
  auto dz = [&](double s) { return z0 - ref + v0 * s - 0.5 * g * s * s; };
  auto v = [&](double s) { return v0 - g * s; };
  CHECK(t.time == T);
  CHECK_THAT(t.z1, WithinRel(integral([&](double s) { return dz(s); }), 1e-12));
  CHECK_THAT(t.z2, WithinRel(integral([&](double s) { return std::pow(dz(s), 2); }), 1e-12));
  CHECK_THAT(t.z3, WithinRel(integral([&](double s) { return std::pow(dz(s), 3); }), 1e-11));
  CHECK_THAT(t.z4, WithinRel(integral([&](double s) { return std::pow(dz(s), 4); }), 1e-11));
  CHECK_THAT(t.v2, WithinRel(integral([&](double s) { return v(s) * v(s); }), 1e-12));
  CHECK_THAT(t.zv, WithinRel(integral([&](double s) { return dz(s) * v(s); }), 1e-10));
}

TEST_CASE("dwell histogram: exact time in each height bin, split at the apex", "[tally]") {
  // Z(s) = 0.5 + 2 s - s^2/2 (g = 1): rises to 2.5 at s = 2, back to 0.5 at s = 4
  Tally t;
  DwellHistogram h;
  h.width = 1.0;
  add_piston_flight(t, &h, 0.5, 2.0, 1.0, 4.0, 0.0);
  CHECK_THAT(h.total(), WithinRel(4.0, 1e-14));
  REQUIRE(h.first == 0);
  REQUIRE(h.time.size() == 3);
  // time from 0.5 up to 1: s = 2 - sqrt(4 - 1) ; from 1 to 2: up to s = 2 - sqrt(4 - 3) = 1
  const double s1 = 2 - std::sqrt(3.0), s2 = 1.0;
  CHECK_THAT(h.time[0], WithinAbs(2 * s1, 1e-13));
  CHECK_THAT(h.time[1], WithinAbs(2 * (s2 - s1), 1e-13));
  CHECK_THAT(h.time[2], WithinAbs(2 * (2 - s2), 1e-13));
  // A falling flight below zero extends the histogram downwards
  add_piston_flight(t, &h, 0.2, -1.0, 1.0, 1.0, 0.0);
  CHECK(h.first < 0);
  CHECK_THAT(h.total(), WithinRel(5.0, 1e-14));
}

TEST_CASE("tallies add and subtract field by field", "[tally]") {
  Tally a, b;
  add_piston_flight(a, nullptr, 1, 1, 1, 1, 0);
  a.virial = 3;
  a.pair = 4;
  b = a;
  b += a;
  b -= a;
  CHECK(b.z4 == a.z4);
  CHECK(b.virial == 3);
  CHECK(b.pair == 4);
}
