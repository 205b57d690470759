// The viewer's live simulation: every slider moved through its range keeps the engine valid,
// statistics restart at each change, and T_eff so far comes from two masses.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <vector>

#include "core/measure/exact_equilibrium.hpp"
#include "core/measure/live.hpp"
#include "core/measure/live_controls.hpp"

using namespace vp;
using Catch::Matchers::Contains;

TEST_CASE("moving every slider through its range keeps validate() true", "[live]") {
  SceneParams s;
  s.n = 100;
  s.width = 20;
  s.v_wall = 10;
  s.transient = 20;
  LiveSimulation live(s);
  const std::vector<std::pair<std::string, std::vector<double>>> sweeps = {
      {"alpha", {0.5, 0.7, 0.9, 0.99, 1.0}}, {"alpha_p", {0.5, 0.8, 1.0}}, {"mass_ratio", {1, 10, 100, 1000, 60}},
      {"v_wall", {1, 5, 40, 200, 10}},       {"gravity", {0.1, 1, 5, 1}},
  };
  double last_tau = live.tau();
  int changes = 0;
  for (const auto& [key, values] : sweeps) {
    for (double v : values) {
      live.set(key, v);
      ++changes;
      INFO(key << " = " << v);
      CHECK(live.settling());  // statistics restart after the transient
      CHECK(live.settling_left() == Approx(s.transient));
      for (int f = 0; f < 30; ++f) {
        live.advance(0.5);
        live.engine().validate();
      }
      const Snapshot snap = live.snapshot();
      CHECK(snap.tau >= last_tau);  // the session's tau never goes back
      last_tau = snap.tau;
      for (int i = 0; i < s.n; ++i) CHECK(snap.z[i] <= snap.piston_z - s.diameter / 2 + 1e-6);
    }
  }
  CHECK(live.scene().gravity == 1);
  CHECK(live.rebuilds() == 1u + changes);
  CHECK_THROWS_WITH(live.set("n", 3), Contains("not a live parameter"));
  CHECK_THROWS_WITH(live.set("alpha", 1.5), Contains("alpha"));
}

TEST_CASE("T_eff so far: two masses give dL/dM, as the exact equilibrium law predicts", "[live][physics]") {
  // An elastic gas on a thermal wall, dilute: the live estimate -g0 <sigma_Z^2> / (secant
  // dL/dM from M1 to M2), <sigma_Z^2> the interval's mean from its ends, has the value the
  // point-particle Beta law (core/measure/exact_equilibrium.hpp) gives the same formula (the
  // disks' size shifts L alike at both masses and cancels): T_w to within the mean's
  // approximation. Over 8 seeds, within 3 SE; each seed's shown error near the seeds' spread.
  constexpr int kN = 60, kSeeds = 8;
  constexpr double kTw = 100, kM1 = 10, kM2 = 20;
  const auto l1 = exact::equilibrium_points(kN, kM1, kTw, 1, 1), l2 = exact::equilibrium_points(kN, kM2, kTw, 1, 1);
  const double s1 = l1.sigma * l1.sigma, s2 = l2.sigma * l2.sigma;
  const double mean_s2 = (std::sqrt(s1 * s2) + s1 * s2 * std::log(s1 / s2) / (s1 - s2)) / 2;
  const double expected = mean_s2 * (kM2 - kM1) / (l1.L - l2.L);
  CHECK(std::abs(expected / kTw - 1) < 0.01);  // (the mean's approximation, on the exact law)
  std::vector<double> estimates, errors;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SceneParams s;
    s.n = kN;
    s.width = 20;
    s.wall = WallKind::thermal;
    s.wall_temperature = kTw;
    s.alpha = s.alpha_p = 1;
    s.mass_ratio = kM1;
    s.transient = 50;
    s.seed = static_cast<std::uint64_t>(seed);
    LiveSimulation live(s);
    CHECK(std::isnan(live.effective_temperature().value));
    // each mass run until its errors show (after 1800-7000 collisions per particle), at least 4000
    const auto run = [&live](const std::function<bool()>& shown) {
      while (live.settling()) live.advance(2);
      const double start = live.tau();
      while (live.tau() - start < 4000 || (!shown() && live.tau() - start < 40000)) live.advance(2);
    };
    run([&live] { return std::isfinite(live.current().L_error); });
    live.set("mass_ratio", kM2);
    run([&live] { return std::isfinite(live.effective_temperature().error); });
    REQUIRE(live.segments().size() == 1);
    const LiveEstimate teff = live.effective_temperature();
    estimates.push_back(teff.value);
    errors.push_back(teff.error);
    // T_eff/T_P: T_P = T_w in equilibrium, so near T_eff/T_w
    const LiveEstimate ratio = live.effective_over_piston_temperature();
    CHECK(std::abs(ratio.value - teff.value / kTw) < 4 * ratio.error);
  }
  double mean = 0, var = 0, mean_error = 0;
  for (double t : estimates) mean += t / kSeeds;
  for (double t : estimates) var += (t - mean) * (t - mean) / (kSeeds - 1);
  for (double e : errors) mean_error += e / kSeeds;
  const double se = std::sqrt(var / kSeeds);
  INFO("T_eff so far " << mean << " +- " << se << " over " << kSeeds << " seeds; exact " << expected << "; shown error "
                       << mean_error << ", seeds' spread " << std::sqrt(var));
  CHECK(std::abs(mean - expected) < 3 * se);
  CHECK(se < 0.2 * expected);  // (an estimate, not noise)
  // the shown error, against the spread over 8 seeds (itself known to about 25%)
  CHECK(mean_error > 0.5 * std::sqrt(var));
  CHECK(mean_error < 2 * std::sqrt(var));
}

TEST_CASE("after a change the statistics wait for the transient, which runs fast, then restart", "[live]") {
  // The heavy preset's piston falls to its new height: counted, it had read T_P/T_L = 72.
  SceneParams s;
  s.transient = 200;
  LiveSimulation live(s);
  while (live.settling()) live.advance(0.01);
  for (int f = 0; f < 60; ++f) live.advance(1);
  CHECK(std::isfinite(live.snapshot().L));
  live.apply(live_preset("heavy", live.scene()));
  int frames = 0;
  double left = live.settling_left();
  while (live.settling()) {
    const Snapshot snap = live.snapshot();
    CHECK(snap.settling);
    CHECK(std::isnan(snap.L));  // no numbers while settling
    CHECK(std::isnan(snap.T_P));
    live.advance(0.01);  // a slow pace: the transient does not wait for it
    CHECK(live.settling_left() < left);
    left = live.settling_left();
    REQUIRE(++frames < 1000);
  }
  // 200 collisions per particle of 420 disks at a bounded number of events per frame
  CHECK(frames > 1);
  CHECK(live.restart_tau() == Approx(live.tau()).margin(0.01));
  for (int f = 0; f < 60; ++f) live.advance(1);
  const Snapshot snap = live.snapshot();
  CHECK_FALSE(snap.settling);
  CHECK(std::isfinite(snap.L));
}

TEST_CASE("after M/m is raised to 150, T_P/T_L is a fresh heavy start's: the fall is not counted", "[live][physics]") {
  // The slider keeps the bodies, so the piston falls from its M/m = 60 height; counted, the
  // fall had read T_P/T_L = 72. Six seeds each way, the same measured length after a transient
  // of 1000 collisions per particle; the means agree within 3 combined SE. (After 200, a fresh
  // start from the random placement is not yet steady: 1.51 against 0.84 after the slider.)
  constexpr int kSeeds = 6;
  const auto ratio_after = [](std::uint64_t seed, bool switched) {
    SceneParams s;
    s.transient = 1000;
    s.seed = seed;
    LiveSimulation live(switched ? s : live_preset("heavy", s));
    if (switched) {
      while (live.settling()) live.advance(1);
      for (int f = 0; f < 30; ++f) live.advance(1);
      live.set("mass_ratio", 150);
    }
    while (live.settling()) live.advance(1);
    for (int f = 0; f < 200; ++f) live.advance(1);
    return live.temperature_ratio().value;
  };
  double mean[2] = {0, 0}, var[2] = {0, 0};
  std::vector<double> r[2];
  for (int way = 0; way < 2; ++way) {
    for (int k = 1; k <= kSeeds; ++k) r[way].push_back(ratio_after(static_cast<std::uint64_t>(k), way == 1));
    for (double v : r[way]) mean[way] += v / kSeeds;
    for (double v : r[way]) var[way] += (v - mean[way]) * (v - mean[way]) / (kSeeds - 1) / kSeeds;
  }
  const double se = std::sqrt(var[0] + var[1]);
  INFO("T_P/T_L fresh heavy " << mean[0] << ", after the slider " << mean[1] << ", combined SE " << se);
  CHECK(std::abs(mean[1] - mean[0]) < 3 * se);
  CHECK(se < 0.3 * mean[0]);  // (a comparison, not noise)
}

TEST_CASE("the speed colours' unit is the scene's own: v_W or sqrt(T_w/m)", "[live]") {
  SceneParams s;
  LiveSimulation live(s);
  CHECK(live.snapshot().speed_unit == s.v_wall);
  CHECK(live.snapshot().speed_unit_name == "v_W");
  live.apply(live_preset("equilibrium", live.scene()));
  const Snapshot snap = live.snapshot();
  CHECK(snap.speed_unit == Approx(std::sqrt(live.scene().wall_temperature / live.scene().mass)));
  CHECK(snap.speed_unit_name == "sqrt(T_w/m)");
}

TEST_CASE("equilibrium preset: T_P/T_L within 3 SE of 1 once its readouts are shown", "[live][physics]") {
  SceneParams base;
  base.seed = 7;
  LiveSimulation live(live_preset("equilibrium", base));
  CHECK(std::isnan(live.temperature_ratio().value));  // settling: nothing to show
  int frames = 0;
  while (live.settling()) {
    live.advance(200.0 / 60);
    ++frames;
  }
  CHECK(frames < 120);  // the transient runs fast: under 2 s of frames
  live.advance(200.0 / 60);
  CHECK(std::isnan(live.temperature_ratio().error));  // fewer than kMinBlocks blocks yet
  // An error shows once kMinBlocks blocks of 10 correlation times exist: in this preset after
  // 3000-20000 collisions per particle (bench/live_coverage.cpp); from then on it covers 1.
  const double start = live.tau();
  while (!std::isfinite(live.temperature_ratio().error) && live.tau() - start < 20000) live.advance(25);
  const auto first = live.temperature_ratio();
  INFO("first shown after " << live.tau() - start << ": T_P/T_L = " << first.value << " +- " << first.error);
  REQUIRE(std::isfinite(first.error));
  CHECK(first.error < 0.3);
  CHECK(std::abs(first.value - 1) < 3 * first.error);
  live.advance(2000);
  const auto r = live.temperature_ratio();
  INFO("2000 later: T_P/T_L = " << r.value << " +- " << r.error);
  CHECK(std::abs(r.value - 1) < 3 * r.error);
  CHECK(live.snapshot().T_ratio_error == r.error);
}

TEST_CASE("the live density profile: averaged since the restart, the exact barometric one in equilibrium",
          "[live][physics]") {
  // Elastic disks on a thermal wall: each seed's time-averaged profile against the exact
  // profile of point particles under the piston corrected to first order in density for the
  // disks' size (core/measure/exact_equilibrium.hpp) on the same bins, in 4 bands of the bins up to the piston's height
  // at the restart; the differences over 8 seeds each within 3.5 SE of 0 (4 comparisons).
  constexpr int kN = 60, kSeeds = 8, kBands = 4;
  std::vector<std::array<double, kBands>> differences;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SceneParams s;
    s.n = kN;
    s.width = 60;
    s.wall = WallKind::thermal;
    s.wall_temperature = 100;
    s.alpha = s.alpha_p = 1;
    s.mass_ratio = 10;
    s.transient = 50;
    s.seed = static_cast<std::uint64_t>(seed);
    LiveSimulation live(s);
    while (live.settling()) live.advance(1);
    CHECK(live.snapshot().profile.empty());  // (nothing counted yet)
    for (int f = 0; f < 2000; ++f) live.advance(2);
    const Snapshot snap = live.snapshot();
    REQUIRE(snap.profile.size() >= 64u);  // (more where the piston rose above its height at the restart)
    REQUIRE(snap.profile_exact.size() == snap.profile.size());
    CHECK(snap.profile_tau == live.tau() - live.restart_tau());
    double total = 0;
    for (double d : snap.profile) total += d * snap.profile_bin;
    CHECK(total == Approx(kN).epsilon(1e-9));  // every disk in some bin, every frame
    std::array<double, kBands> diff{};
    for (std::size_t b = 0; b < 64; ++b) diff[b / 16] += (snap.profile[b] - snap.profile_exact[b]) * snap.profile_bin;
    differences.push_back(diff);
  }
  for (int k = 0; k < kBands; ++k) {
    double mean = 0, var = 0;
    for (const auto& d : differences) mean += d[k] / kSeeds;
    for (const auto& d : differences) var += (d[k] - mean) * (d[k] - mean) / (kSeeds - 1);
    const double se = std::sqrt(var / kSeeds);
    INFO("band " << k << ": measured - exact " << mean << " +- " << se << " disks");
    CHECK(std::abs(mean) < 3.5 * se);
    CHECK(se < 1.0);  // (a comparison, not noise: the bands hold some 10-25 disks)
  }
}

TEST_CASE("the live force balance: its error only from enough frames", "[live]") {
  // A few frames (a fast pace) understate the momentum's variance: no error before 50 frames.
  SceneParams s;
  s.n = 60;
  s.width = 12;
  s.transient = 20;
  LiveSimulation live(s);
  while (live.settling()) live.advance(1);
  for (int f = 0; f < 10; ++f) live.advance(20);
  CHECK(std::isfinite(live.force_balance().value));
  CHECK(std::isnan(live.force_balance().error));
  for (int f = 0; f < 60; ++f) live.advance(20);
  const LiveEstimate b = live.force_balance();
  REQUIRE(std::isfinite(b.error));
  CHECK(std::abs(b.value - 1) < 4 * b.error);
}
