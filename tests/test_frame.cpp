// Frames for the renderer: read-only views at uniform simulated times that leave every
// statistic bit-identical, and snapshots that hold each body exactly at the frame time.
#include <catch2/catch.hpp>
#include <cmath>
#include <mutex>

#include "core/engine/engine.hpp"
#include "core/measure/frame.hpp"
#include "core/measure/run.hpp"

using namespace vp;

namespace {
SceneParams small_scene() {
  SceneParams s;
  s.n = 40;
  s.width = 12;
  s.v_wall = 10;
  s.transient = 50;
  s.duration = 200;
  s.trajectories = 2;
  return s;
}
}  // namespace

TEST_CASE("frames leave the statistics bit-identical and come at uniform times", "[frame]") {
  const SceneParams s = small_scene();
  RunOptions plain;
  plain.threads = 2;
  const RunOutput reference = run_scene(s, plain);

  for (std::uint64_t frames : {std::uint64_t{50}, std::uint64_t{5000}}) {  // within, and far past, the measurement
    std::vector<Snapshot> snaps;
    RunOptions framed = plain;
    framed.frames = frames;
    framed.frame_tau = 0.5;
    framed.on_frame = [&](const FrameView& v) { snaps.push_back(make_snapshot(v, 0)); };
    const RunOutput out = run_scene(s, framed);
    auto a = reference.summary, b = out.summary;
    a.erase("perf");
    b.erase("perf");
    CHECK(a == b);
    CHECK(out.timeseries_csv == reference.timeseries_csv);
    CHECK(out.hist_ell_csv == reference.hist_ell_csv);
    REQUIRE(snaps.size() == frames);
    for (std::size_t k = 0; k < snaps.size(); ++k) {
      REQUIRE(snaps[k].frame == k);
      for (int i = 0; i < s.n; ++i) {
        CHECK(snaps[k].z[i] >= s.diameter / 2 - 1e-6);
        CHECK(snaps[k].z[i] <= snaps[k].piston_z - s.diameter / 2 + 1e-6);
        CHECK(snaps[k].x[i] >= 0);
        CHECK(snaps[k].x[i] < s.width);
      }
    }
    CHECK(snaps.back().tau > snaps.front().tau);
  }
}

TEST_CASE("a snapshot holds every body on its parabola at the frame time", "[frame]") {
  SceneParams s = small_scene();
  Engine e(s, 0);
  e.advance_events(20000);
  const double t = e.next_event_time() * 0.5 + e.now() * 0.5;  // between two events
  Tally stats;
  DwellHistogram dwell;
  const Snapshot snap = make_snapshot(FrameView{e, t, 7, true, stats, dwell, 0}, 1.5);
  CHECK(snap.frame == 7);
  CHECK(snap.time == 1.5);
  for (int i = 0; i < s.n; ++i) {
    const DiskState& d = e.disk_state(i);
    const double dt = t - d.t;
    double x = d.x + d.vx * dt;
    x -= s.width * std::floor(x / s.width);
    const double z = d.z + d.vz * dt - 0.5 * s.gravity * dt * dt;
    const double vz = d.vz - s.gravity * dt;
    CHECK(snap.x[i] == Approx(x).margin(1e-5));
    CHECK(snap.z[i] == Approx(z).margin(1e-5));
    CHECK(snap.speed[i] == Approx(std::hypot(d.vx, vz)).epsilon(1e-6));
  }
  const PistonState& p = e.piston_state();
  const double dt = t - p.t;
  CHECK(snap.piston_z == Approx(p.z + p.v * dt - 0.5 * s.gravity * dt * dt));
  CHECK(std::isnan(snap.L));  // no statistics yet
}
