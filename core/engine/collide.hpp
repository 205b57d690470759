// Collision rules of docs/MODEL.md section 1. Each returns what the observables need.
#pragma once

namespace vp {

struct PairCollision {
  double impulse;      // |delta p| given to each disk (momentum units), for the virial
  double energy_loss;  // (1 - alpha^2) (m/4) (s . v_ij)^2
};

// Disks i, j of equal mass m, unit contact normal s = (r_i - r_j)/d. Updates velocities.
PairCollision collide_disks(double& vxi, double& vzi, double& vxj, double& vzj, double sx, double sz, double alpha,
                            double mass);

struct PistonCollision {
  double energy_loss;  // (mu/2)(1 - alpha_P^2)(v_iz - V)^2, mu = m M / (m + M)
};

// Disk (vertical velocity vz, mass m) hitting the piston from below (velocity V, mass M).
PistonCollision collide_piston(double& vz, double& piston_v, double mass, double piston_mass, double alpha_p);

// Sawtooth wall moving up at v_wall: vz' = 2 v_W - vz. Returns the momentum given, 2 m (v_W - vz).
double bounce_sawtooth(double& vz, double v_wall, double mass);

}  // namespace vp
