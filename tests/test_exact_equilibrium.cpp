// The exact formulas the physics tests compare with, checked against known values.
#include <catch2/catch.hpp>

#include "core/measure/exact_equilibrium.hpp"

using namespace vp;
using Catch::Matchers::WithinRel;

TEST_CASE("polygamma matches tabulated values", "[exact]") {
  CHECK_THAT(exact::polygamma(0, 1), WithinRel(-0.5772156649015329, 1e-13));
  CHECK_THAT(exact::polygamma(1, 1), WithinRel(1.6449340668482264, 1e-13));   // pi^2/6
  CHECK_THAT(exact::polygamma(2, 1), WithinRel(-2.4041138063191885, 1e-13));  // -2 zeta(3)
  CHECK_THAT(exact::polygamma(3, 1), WithinRel(6.4939394022668291, 1e-13));   // pi^4/15
  CHECK_THAT(exact::polygamma(0, 60) /* H_59 - gamma */, WithinRel(4.0859880813835383, 1e-13));
}

TEST_CASE("equilibrium piston moments: large M/m limits of docs/MODEL.md", "[exact]") {
  // For m << M << N m: L ~ (T/(m g)) ln(1 + N m/M), skewness ~ (m/M)^(1/2), <ell^4> - 3 ~ 2 m/M
  const auto p = exact::equilibrium_points(100000, 100, 1, 1, 1);
  CHECK_THAT(p.L, WithinRel(std::log(1 + 100000.0 / 100), 2e-3));
  CHECK_THAT(p.ell3, WithinRel(std::sqrt(1.0 / 100), 0.05));
  CHECK_THAT(p.ell4 - 3, WithinRel(2.0 / 100, 0.05));
  // scale: lengths in T/(m g)
  const auto q = exact::equilibrium_points(100000, 100, 3, 1, 2);
  CHECK_THAT(q.L, WithinRel(1.5 * p.L, 1e-14));
  CHECK_THAT(q.ell4, WithinRel(p.ell4, 1e-14));
}
