#include "core/engine/collide.hpp"

namespace vp {

PairCollision collide_disks(double& vxi, double& vzi, double& vxj, double& vzj, double sx, double sz, double alpha,
                            double mass) {
  const double sv = sx * (vxi - vxj) + sz * (vzi - vzj);  // s . v_ij, < 0 when approaching
  const double k = 0.5 * (1 + alpha) * sv;
  vxi -= k * sx;
  vzi -= k * sz;
  vxj += k * sx;
  vzj += k * sz;
  const double impulse = mass * (k < 0 ? -k : k);
  return {impulse, (1 - alpha * alpha) * 0.25 * mass * sv * sv};
}

PistonCollision collide_piston(double& vz, double& piston_v, double mass, double piston_mass, double alpha_p) {
  const double rel = vz - piston_v;
  const double total = mass + piston_mass;
  vz -= piston_mass / total * (1 + alpha_p) * rel;
  piston_v += mass / total * (1 + alpha_p) * rel;
  const double mu = mass * piston_mass / total;
  return {0.5 * mu * (1 - alpha_p * alpha_p) * rel * rel};
}

double bounce_sawtooth(double& vz, double v_wall, double mass) {
  const double momentum = 2 * mass * (v_wall - vz);
  vz = 2 * v_wall - vz;
  return momentum;
}

}  // namespace vp
