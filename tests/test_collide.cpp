// Collision rules: conservation laws and the energy losses of docs/MODEL.md section 1.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/collide.hpp"
#include "core/engine/rng.hpp"

using namespace vp;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("disk-disk: momentum conserved, energy lost as (1-alpha^2)(m/4)(s.v)^2", "[collide]") {
  Rng rng(7, 0);
  for (int k = 0; k < 1000; ++k) {
    const double alpha = 0.5 + 0.5 * rng.uniform();
    const double m = 0.5 + rng.uniform();
    double vxi = rng.normal(), vzi = rng.normal(), vxj = rng.normal(), vzj = rng.normal();
    const double angle = 6.283185307179586 * rng.uniform();
    double sx = std::cos(angle), sz = std::sin(angle);
    if (sx * (vxi - vxj) + sz * (vzi - vzj) > 0) {
      sx = -sx;
      sz = -sz;
    }  // approaching
    const double sv = sx * (vxi - vxj) + sz * (vzi - vzj);
    const double px = vxi + vxj, pz = vzi + vzj;
    const double e0 = 0.5 * m * (vxi * vxi + vzi * vzi + vxj * vxj + vzj * vzj);
    const PairCollision c = collide_disks(vxi, vzi, vxj, vzj, sx, sz, alpha, m);
    CHECK_THAT(vxi + vxj, WithinAbs(px, 1e-14));
    CHECK_THAT(vzi + vzj, WithinAbs(pz, 1e-14));
    const double e1 = 0.5 * m * (vxi * vxi + vzi * vzi + vxj * vxj + vzj * vzj);
    CHECK_THAT(e0 - e1, WithinAbs((1 - alpha * alpha) * m / 4 * sv * sv, 1e-13));
    CHECK_THAT(c.energy_loss, WithinAbs((1 - alpha * alpha) * m / 4 * sv * sv, 1e-14));
    CHECK_THAT(c.impulse, WithinRel(m * (1 + alpha) / 2 * std::fabs(sv), 1e-14));
    // the normal relative velocity reverses, scaled by alpha
    CHECK_THAT(sx * (vxi - vxj) + sz * (vzi - vzj), WithinAbs(-alpha * sv, 1e-14));
  }
}

TEST_CASE("disk-piston: momentum conserved, loss (mu/2)(1-alpha_P^2)(v-V)^2", "[collide]") {
  Rng rng(8, 0);
  for (int k = 0; k < 1000; ++k) {
    const double m = 1, M = 1 + 200 * rng.uniform(), alpha_p = 0.5 + 0.5 * rng.uniform();
    double V = rng.normal(), vz = V + std::fabs(rng.normal()) + 1e-3;  // approaching from below
    const double rel = vz - V;
    const double p0 = m * vz + M * V, e0 = 0.5 * m * vz * vz + 0.5 * M * V * V;
    const PistonCollision c = collide_piston(vz, V, m, M, alpha_p);
    CHECK_THAT(m * vz + M * V, WithinAbs(p0, 1e-12));
    const double mu = m * M / (m + M);
    CHECK_THAT(e0 - (0.5 * m * vz * vz + 0.5 * M * V * V),
               WithinAbs(0.5 * mu * (1 - alpha_p * alpha_p) * rel * rel, 1e-11));
    CHECK_THAT(c.energy_loss, WithinAbs(0.5 * mu * (1 - alpha_p * alpha_p) * rel * rel, 1e-12));
    CHECK_THAT(vz - V, WithinAbs(-alpha_p * rel, 1e-12));
  }
}

TEST_CASE("sawtooth wall: v' = 2 v_W - v exactly, momentum 2 m (v_W - v)", "[collide]") {
  double vz = -3.25;
  const double p = bounce_sawtooth(vz, 1.5, 2.0);
  CHECK(vz == 2 * 1.5 + 3.25);
  CHECK(p == 2 * 2.0 * (1.5 + 3.25));
  double still = -0.75;
  bounce_sawtooth(still, 0.0, 1.0);
  CHECK(still == 0.75);  // a wall at rest reflects elastically
}
