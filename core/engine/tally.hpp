// Accumulators of one measurement bin: exact time integrals of the piston's motion and the
// sums the observables are made of. Bins are summed into blocks and the estimators of
// statistics.hpp are functions of such sums, so every error bar comes from one mechanism.
#pragma once

#include <cstdint>
#include <vector>

namespace vp {

struct Tally {
  double time = 0;                        // measured duration
  double z1 = 0, z2 = 0, z3 = 0, z4 = 0;  // integral of (Z - z_ref)^k dt (shifted: no cancellation)
  double v2 = 0;                          // integral of V^2 dt
  double zv = 0;                          // integral of (Z - z_ref) V dt
  double v1 = 0;                          // integral of V dt
  double zv2 = 0;                         // integral of (Z - z_ref) V^2 dt
  double v4 = 0;                          // integral of V^4 dt
  double wall_momentum = 0;               // momentum the bottom wall gave
  double wall_energy = 0;                 // energy the bottom wall gave
  double loss_pair = 0;                   // kinetic energy lost in disk-disk collisions
  double loss_piston = 0;                 // kinetic energy lost in disk-piston collisions
  double virial = 0;                      // sum of d |delta p| over disk-disk collisions
  double samples = 0;                     // number of uniform-in-time samples (layer, kinetic energy)
  double layer_count = 0;                 // sum over samples of the number of disks in the layer
  double layer_kx = 0;                    // sum over samples and layer disks of m vx^2
  double layer_kz = 0;                    // sum over samples and layer disks of m vz^2
  double kinetic_samples = 0;             // sum over samples of the total kinetic energy (bulk temperature)
  // Sums over samples of the total vertical momentum P and energy E of disks and piston (and
  // their squares): the errors of the balance ratios. Wall momentum - weight x time is exactly
  // the change of P over the run (likewise energy), a boundary term: its spread comes from
  // Var(P), not from blocks, which would see it telescope.
  double momentum_samples = 0, momentum2_samples = 0;
  double energy_samples = 0, energy2_samples = 0;
  std::uint64_t pair = 0, wall = 0, piston = 0, tc_elastic = 0, events = 0;

  Tally& operator+=(const Tally& o);
  Tally& operator-=(const Tally& o);
};

// Time spent by the piston in each height bin of a fixed grid (origin 0, width `width`),
// accumulated exactly from its parabolic flights. Grows as needed.
struct DwellHistogram {
  double width = 1;
  long long first = 0;       // bin index of time[0]
  std::vector<double> time;  // time spent in bin first + k
  void add(long long bin, double dt);
  DwellHistogram& operator+=(const DwellHistogram& o);
  double total() const;
};

// Adds the flight Z(s) = z0 + v0 s - g s^2/2, s in [0, duration], to the tally's piston
// integrals (with Z measured from z_ref) and to the dwell histogram (absolute heights).
void add_piston_flight(Tally& tally, DwellHistogram* dwell, double z0, double v0, double g, double duration,
                       double z_ref);

}  // namespace vp
