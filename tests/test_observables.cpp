// The observables' formulas against values worked out by hand from a tally.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/measure/observables.hpp"

using namespace vp;
using Catch::Matchers::WithinRel;

TEST_CASE("observables: L, sigma_Z and the moments of ell of a two-level piston", "[observables]") {
  // Z spends time 3 at z_ref + 1 and time 1 at z_ref - 3: <Z - z_ref> = 0, Var = (3 + 9)/4 = 3,
  // third central moment (3 * 1 - 27) / 4 = -6, fourth (3 + 81) / 4 = 21.
  Tally t;
  t.time = 4;
  t.z1 = 3 * 1 + 1 * -3;
  t.z2 = 3 * 1 + 1 * 9;
  t.z3 = 3 * 1 + 1 * -27;
  t.z4 = 3 * 1 + 1 * 81;
  t.v2 = 8;
  CHECK(piston_mean_height(t, 10) == 10);
  CHECK(piston_height_variance(t) == 3);
  CHECK_THAT(piston_height_sigma(t), WithinRel(std::sqrt(3.0), 1e-15));
  CHECK_THAT(ell_third_moment(t), WithinRel(-6 / std::pow(3.0, 1.5), 1e-14));
  CHECK_THAT(ell_fourth_moment(t), WithinRel(21.0 / 9, 1e-14));
  CHECK(piston_temperature(t, 60) == 60 * 2);
}

TEST_CASE("observables: the layer sample counts disks within the layer below the piston", "[observables]") {
  Tally t;
  add_layer_sample(t, 100, 95.5, 2, 4, 5);  // 4.5 below the face: in
  add_layer_sample(t, 100, 95, 6, 8, 5);    // exactly at the layer's edge: in
  add_layer_sample(t, 100, 90, 1, 1, 5);    // 10 below: out
  CHECK(t.layer_count == 2);
  CHECK(layer_temperature(t) == 0.5 * (2 + 4 + 6 + 8) / 2);
}

TEST_CASE("observables: scaled units of the two walls", "[observables]") {
  SceneParams s;
  s.v_wall = 40;
  s.gravity = 2;
  s.mass = 3;
  CHECK(scaled_units(s).length == 800);
  CHECK(scaled_units(s).temperature == 4800);
  s.wall = WallKind::thermal;
  s.wall_temperature = 6;
  CHECK(scaled_units(s).length == 1);
  CHECK(scaled_units(s).temperature == 6);
}
