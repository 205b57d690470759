// One trajectory: slicing changes nothing, the measurement's bins tile it exactly, and the
// samples, series and pilot keep their stated spacing.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/measure/trajectory.hpp"

using namespace vp;

namespace {

SceneParams small_scene() {
  SceneParams s;
  s.n = 60;
  s.width = 20;
  s.v_wall = 10;
  s.transient = 200;
  s.duration = 400;
  s.seed = 5;
  return s;
}

MeasureConfig config_from(const SceneParams& s, const Pilot& p) {
  MeasureConfig c;
  c.z_ref = p.L;
  c.dwell_width = p.sigma / 10;
  c.sample_dt = p.time_per_tau;
  c.series_dt = p.time_per_tau * 5;
  c.profile_bin = s.diameter;
  c.bin_pairs = 300;
  return c;
}

TrajectoryResult run_whole(const SceneParams& s, std::uint64_t slice_events) {
  Trajectory t(s, 0);
  while (t.phase() != Trajectory::Phase::pilot_done) t.run_transient(slice_events, nullptr);
  t.start_measurement(config_from(s, t.pilot()), s.duration);
  while (t.phase() != Trajectory::Phase::done) t.run_measurement(slice_events, nullptr);
  return t.take_result();
}

}  // namespace

TEST_CASE("trajectory: slices of any length give the same trajectory", "[trajectory]") {
  const SceneParams s = small_scene();
  const TrajectoryResult whole = run_whole(s, 1ull << 40), sliced = run_whole(s, 777);
  REQUIRE(whole.bins.size() == sliced.bins.size());
  for (std::size_t k = 0; k < whole.bins.size(); ++k) {
    CHECK(whole.bins[k].time == sliced.bins[k].time);
    CHECK(whole.bins[k].z2 == sliced.bins[k].z2);
    CHECK(whole.bins[k].layer_kx == sliced.bins[k].layer_kx);
  }
  CHECK(whole.series == sliced.series);
  CHECK(whole.counters.events == sliced.counters.events);
}

TEST_CASE("trajectory: the bins tile the measurement, samples and series keep their spacing", "[trajectory]") {
  const SceneParams s = small_scene();
  Trajectory t(s, 0);
  while (t.phase() != Trajectory::Phase::pilot_done) t.run_transient(1ull << 40, nullptr);
  const Pilot p = t.pilot();
  CHECK(p.L > s.diameter);
  CHECK(p.sigma > 0);
  CHECK(p.sigma < p.L);
  CHECK(p.time_per_tau > 0);
  const MeasureConfig cfg = config_from(s, p);
  const double t_start = t.engine().time_offset() + t.engine().now();
  const std::uint64_t pairs_start = t.engine().counters().pair;
  t.start_measurement(cfg, s.duration);
  while (t.phase() != Trajectory::Phase::done) t.run_measurement(1ull << 40, nullptr);
  const double t_end = t.engine().time_offset() + t.engine().now();
  const TrajectoryResult r = t.take_result();

  // every bin but the last holds bin_pairs collisions; together exactly the measured ones
  std::uint64_t pairs = 0;
  double time = 0, samples = 0;
  for (std::size_t k = 0; k < r.bins.size(); ++k) {
    if (k + 1 < r.bins.size()) CHECK(r.bins[k].pair == cfg.bin_pairs);
    pairs += r.bins[k].pair;
    time += r.bins[k].time;
    samples += r.bins[k].samples;
  }
  const auto wanted = static_cast<std::uint64_t>(std::ceil(s.duration * s.n / 2));
  CHECK(pairs == wanted);
  CHECK(r.counters.pair - pairs_start == wanted);
  // the piston's flight is integrated over the whole measurement, to round-off
  CHECK(std::fabs(time - (t_end - t_start)) < 1e-9 * (t_end - t_start));
  // one uniform-in-time sample every sample_dt (the first half a step in)
  CHECK(std::fabs(samples - std::floor(time / cfg.sample_dt + 0.5)) <= 1);
  CHECK(r.zv_samples.size() == static_cast<std::size_t>(samples));
  // the series: every series_dt, from the measurement's start
  REQUIRE(r.series.size() > 2);
  for (std::size_t k = 1; k < r.series.size(); ++k)
    CHECK(std::fabs(r.series[k][1] - r.series[k - 1][1] - cfg.series_dt) < 1e-9 * cfg.series_dt * k);
  // the layer is sampled, and only disks near the piston count
  double layer = 0;
  for (const auto& b : r.bins) layer += b.layer_count;
  CHECK(layer > 0);
  CHECK(layer < samples * s.n);
}

// A run to a target extends its measurement once: the extended trajectory must be the one a
// measurement planned that long gives (same events, series, sums), its short bin apart.
TEST_CASE("trajectory: an extended measurement is the longer measurement", "[trajectory]") {
  const SceneParams s = small_scene();
  const double first = 40, more = 60;  // collisions per particle; s.n / 2 of each is an integer
  auto measured = [&](bool extend) {
    Trajectory t(s, 0);
    while (t.phase() != Trajectory::Phase::pilot_done) t.run_transient(1ull << 40, nullptr);
    t.start_measurement(config_from(s, t.pilot()), extend ? first : first + more);
    while (t.phase() != Trajectory::Phase::done) t.run_measurement(1ull << 40, nullptr);
    if (extend) {
      t.extend_measurement(more);
      while (t.phase() != Trajectory::Phase::done) t.run_measurement(1ull << 40, nullptr);
    }
    return t.take_result();
  };
  const TrajectoryResult once = measured(false), extended = measured(true);
  Tally a, b;
  for (const auto& bin : once.bins) a += bin;
  for (const auto& bin : extended.bins) b += bin;
  CHECK(extended.counters.events == once.counters.events);
  CHECK(extended.state_hash == once.state_hash);
  CHECK(extended.series == once.series);
  CHECK(extended.zv_samples.size() == once.zv_samples.size());
  CHECK(b.pair == a.pair);
  CHECK(b.time == Approx(a.time).epsilon(1e-12));
  CHECK(b.z2 == Approx(a.z2).epsilon(1e-9));
  CHECK(b.samples == a.samples);
  CHECK(extended.bins.size() >= once.bins.size());
}
