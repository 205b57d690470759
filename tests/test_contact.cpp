// Contact-time solvers against analytic roots, on easy and hard inputs.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/contact.hpp"
#include "core/engine/rng.hpp"

using namespace vp;
using Catch::Matchers::WithinRel;

namespace {
// Reference root of r(t) = r0 + v t reaching |r| = d, in long double with the textbook formula.
long double textbook_pair(long double dx, long double dz, long double vx, long double vz, long double d) {
  const long double a = vx * vx + vz * vz, b = dx * vx + dz * vz, c = dx * dx + dz * dz - d * d;
  return (-b - std::sqrt(b * b - a * c)) / a;
}
}  // namespace

TEST_CASE("disk-disk: head-on and oblique approaches match the analytic root", "[contact]") {
  CHECK_THAT(disk_disk_time(3, 0, -1, 0, 1), WithinRel(2.0, 1e-15));
  const double dx = 2.5, dz = -1.25, vx = -0.7, vz = 0.4;
  CHECK_THAT(disk_disk_time(dx, dz, vx, vz, 1),
             WithinRel(static_cast<double>(textbook_pair(dx, dz, vx, vz, 1)), 1e-13));
}

TEST_CASE("disk-disk: touching, overlapped by round-off, receding, grazing", "[contact]") {
  CHECK(disk_disk_time(1, 0, -1, 0, 1) == 0.0);            // touching and approaching: now
  CHECK(disk_disk_time(1 - 1e-12, 0, -1, 0, 1) == 0.0);    // overlapped by 1e-12, approaching: now
  CHECK(disk_disk_time(1 - 1e-12, 0, 1, 0, 1) == kNever);  // overlapped but receding: never
  CHECK(disk_disk_time(1, 0, 1, 0, 1) == kNever);          // touching, receding
  CHECK(disk_disk_time(3, 0, 0, 1, 1) == kNever);          // moving sideways far away
  CHECK(disk_disk_time(5, 1, -1, 0, 1) == kNever);         // impact parameter exactly d: grazing miss
  // Nearly grazing hit: impact parameter d (1 - 1e-6); the root has large cancellation in the
  // textbook form, none in ours.
  const double b = 1 - 1e-6;
  const double t = disk_disk_time(5, b, -1, 0, 1);
  CHECK_THAT(t, WithinRel(static_cast<double>(textbook_pair(5, b, -1, 0, 1)), 1e-9));
  CHECK(t < 5.0);
}

TEST_CASE("disk-disk: a very slow approach from far away", "[contact]") {
  const double t = disk_disk_time(1e6, 0, -1e-9, 0, 1);
  CHECK_THAT(t, WithinRel((1e6 - 1) / 1e-9, 1e-14));
}

TEST_CASE("fall to the wall: before and after the apex, right after a bounce", "[contact]") {
  // falling: 2 - t - t^2/2 = 0
  CHECK_THAT(fall_to_level_time(2, -1, 1), WithinRel(-1 + std::sqrt(5.0), 1e-15));
  // rising first: the hit comes after the apex
  CHECK_THAT(fall_to_level_time(10, 3, 1), WithinRel(3 + std::sqrt(29.0), 1e-15));
  // just after a bounce at the wall: the far root 2 v / g, never ~0
  CHECK_THAT(fall_to_level_time(0, 2, 1), WithinRel(4.0, 1e-15));
  CHECK_THAT(fall_to_level_time(1e-15, 2, 1), WithinRel(4.0, 1e-12));
  // slightly below by round-off while falling: hit now
  CHECK(fall_to_level_time(-1e-14, -1, 1) == 0.0);
  // weak gravity and slow fall, where t = (v + sqrt(v^2 + 2gh))/g would cancel
  const long double h = 1, v = -1e-8L, g = 1e-12L;
  const long double ref = (-v - std::sqrt(v * v + 2 * g * h)) / -g;  // positive root of h + v t - g t^2/2
  CHECK_THAT(fall_to_level_time(1, -1e-8, 1e-12), WithinRel(static_cast<double>(ref), 1e-9));
}

TEST_CASE("rise to a level: reaching it or turning below", "[contact]") {
  CHECK_THAT(rise_to_level_time(1, 2, 1), WithinRel(2 - std::sqrt(2.0), 1e-15));
  CHECK(rise_to_level_time(3, 2, 1) == kNever);  // apex at 2 below the level
  CHECK(rise_to_level_time(1, -1, 1) == kNever);
  CHECK_THAT(rise_to_level_time(2, 4, 0), WithinRel(0.5, 1e-15));  // no gravity: linear
  CHECK(rise_to_level_time(0, 1, 1) == 0.0);
}

TEST_CASE("disk against a rising and a falling piston", "[contact]") {
  CHECK_THAT(disk_piston_time(5, 3, 1), WithinRel(2.5, 1e-15));   // piston rising slower than the disk
  CHECK_THAT(disk_piston_time(5, 3, -2), WithinRel(1.0, 1e-15));  // piston falling onto the disk
  CHECK(disk_piston_time(5, 3, 4) == kNever);                     // piston outruns the disk
  CHECK(disk_piston_time(-1e-13, 1, 0) == 0.0);                   // a hair inside, approaching
  CHECK(disk_piston_time(-1e-13, -1, 0) == kNever);               // a hair inside, receding
  CHECK(disk_piston_time(0, 0, 0) == kNever);                     // resting together
}

TEST_CASE("disk-disk through periodic images: same as trying every image", "[contact]") {
  Rng rng(9, 0);
  int hits = 0;
  for (int n = 0; n < 200000; ++n) {
    const double W = 3 + 20 * rng.uniform();
    const double dx = (rng.uniform() - 0.5) * 2 * W, dz = (rng.uniform() - 0.5) * 6;
    // mostly ordinary velocities, some nearly horizontal or vertical, some tiny
    double ux = rng.normal() * 10, uz = rng.normal() * 10;
    const double kind = rng.uniform();
    if (kind < 0.1)
      uz *= 1e-9;
    else if (kind < 0.2)
      ux *= 1e-9;
    else if (kind < 0.25) {
      ux *= 1e-12;
      uz *= 1e-12;
    }
    if (dx * dx + dz * dz < 1.0) continue;  // start apart
    double brute = kNever;
    const double reach = std::fabs(ux) * 1e3 / W + 3;  // images the line can reach in t = 1e3
    for (int k = -static_cast<int>(std::min(reach, 2e4)); k <= static_cast<int>(std::min(reach, 2e4)); ++k)
      brute = std::min(brute, disk_disk_time(dx + k * W, dz, ux, uz, 1.0));
    const double fast = disk_disk_time_periodic_x(dx, dz, ux, uz, 1.0, W);
    if (brute < 1e3) {
      ++hits;
      INFO("dx " << dx << " dz " << dz << " ux " << ux << " uz " << uz << " W " << W);
      REQUIRE_THAT(fast, WithinRel(brute, 1e-12));
    } else {
      REQUIRE((fast >= 1e3 * (1 - 1e-12)));
    }
  }
  CHECK(hits > 10000);
}
