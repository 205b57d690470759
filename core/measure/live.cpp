#include "core/measure/live.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/engine/format.hpp"
#include "core/measure/live_controls.hpp"
#include "core/measure/observables.hpp"
#include "core/measure/pooling.hpp"
#include "core/measure/statistics.hpp"

namespace vp {

namespace {
constexpr double kMinSegmentTau = 20;  // shorter segments are too noisy to keep

// A scene the live simulation can show: valid, and with a piston.
void check_live_scene(const SceneParams& scene) {
  validate_scene(scene);
  if (!scene.has_piston()) throw InputError("key 'wall' = periodic: the viewer shows a piston scene");
}
}  // namespace

LiveSimulation::LiveSimulation(const SceneParams& scene) : scene_(scene) {
  rebuild(scene_, false);
}

void LiveSimulation::rebuild(const SceneParams& scene, bool keep_state) {
  check_live_scene(scene);
  if (keep_state && engine_) {
    Engine& old = *engine_;
    const double t = old.now();
    std::vector<DiskState> disks(old.disks());
    for (int i = 0; i < old.disks(); ++i) {
      DiskState& d = disks[i];
      old.disk_at(i, t, d.x, d.z, d.vx, d.vz);
      d.t = 0;
    }
    PistonState p{old.piston_height_at(t), old.piston_velocity_at(t), 0};
    tau_base_ += old.tau();
    // a new stream for each rebuild: the thermal wall's draws stay independent
    engine_ = std::make_unique<Engine>(scene, disks, p, 1000 + ++rebuilds_);
  } else {
    tau_base_ = 0;
    engine_ = std::make_unique<Engine>(scene, 0);
    ++rebuilds_;
    engine_->advance_collisions_per_particle(2);  // a first time-per-collision estimate
  }
  scene_ = scene;
  frame_abs_ = engine_->time_offset() + engine_->now();
  if (!(time_per_tau_ > 0) || !keep_state) {
    const double tau = engine_->tau();
    time_per_tau_ = tau > 0 ? frame_abs_ / tau : 1.0;
  }
  begin_settling();
}

void LiveSimulation::begin_settling() {
  engine_->stop_measuring();
  engine_->tally() = Tally{};
  dwell_ = DwellHistogram{};
  measured_time_ = 0;
  settle_until_tau_ = tau() + scene_.transient;
  if (!settling()) restart_statistics();
}

// One frame of the transient: up to kSettleEventsPerFrame events, the frame at the last one.
void LiveSimulation::settle_step() {
  Engine& e = *engine_;
  const double before_abs = frame_abs_, before_tau = e.tau();
  const double target = settle_until_tau_ - tau_base_;  // in the engine's own count
  for (std::uint64_t k = 0; k < kSettleEventsPerFrame && e.tau() < target; ++k)
    if (!e.step()) break;
  frame_abs_ = std::max(frame_abs_, e.time_offset() + e.now());
  ++frame_;
  const double dtau = e.tau() - before_tau;
  if (dtau > 0) time_per_tau_ = 0.9 * time_per_tau_ + 0.1 * (frame_abs_ - before_abs) / dtau;
  if (!settling()) restart_statistics();
}

void LiveSimulation::restart_statistics() {
  engine_->stop_measuring();
  engine_->tally() = Tally{};
  z_ref_ = engine_->piston_height_at(engine_->now());
  dwell_ = DwellHistogram{};
  dwell_.width = std::max(engine_->scene().diameter, 1e-3 * z_ref_);
  engine_->start_measuring(z_ref_, &dwell_);
  restart_tau_ = tau();
  measured_time_ = 0;
  blocks_.clear();
  block_start_ = Tally{};
  block_start_tau_ = restart_tau_;
  slowest_tau_bins_ = 0.5;
  error_shown_ = false;
}

void LiveSimulation::close_block() {
  Tally block = engine_->tally();
  block -= block_start_;
  blocks_.push_back(block);
  block_start_ = engine_->tally();
  block_start_tau_ = tau();
  // The largest estimate so far: a short series' estimate fluctuates low as often as high, and
  // blocks sized from a low one would show an error too small just when it first appears.
  if (blocks_.size() >= kMinBins)
    slowest_tau_bins_ = std::max(slowest_tau_bins_, slowest_correlation_time(scene_, {blocks_}));
  // Once shown, an error stays (a longer correlation time found later may leave fewer than
  // kMinBlocks blocks for a while: the error then rests on fewer, rather than flickering off).
  const std::size_t blocks = blocks_.size() / static_cast<std::size_t>(block_length_bins(slowest_tau_bins_));
  error_shown_ = error_shown_ || blocks >= static_cast<std::size_t>(kMinBlocks);
}

LiveSimulation::Ratio LiveSimulation::temperature_ratio() const {
  const double nan = std::nan("");
  if (settling()) return {nan, nan};
  const auto ratio = [&](const Tally& x) {
    return x.time > 0 && x.layer_count > 0 ? piston_temperature(x, scene_.piston_mass()) / layer_temperature(x) : nan;
  };
  Ratio r{ratio(engine_->tally()), nan};
  // The run's rule (core/measure/pooling.hpp): blocks of 10 integrated correlation times of
  // the slowest series, and no error until kMinBlocks of them exist. A fixed block of 25
  // collisions per particle, even merged while 6 remained, covered the truth within one error
  // in 1 to 9 of 16 equilibrium seeds (bench/live_coverage.cpp).
  const double tau_bins = slowest_tau_bins_;
  const std::vector<Tally> blocks = make_blocks({blocks_}, block_length_bins(tau_bins));
  if (blocks.size() >= (error_shown_ ? 2 : static_cast<std::size_t>(kMinBlocks)))
    r.error = estimate(blocks, {}, ratio).error;  // (statistics.hpp: the run's own jackknife)
  return r;
}

LiveSegment LiveSimulation::current() const {
  LiveSegment s;
  s.mass_ratio = scene_.mass_ratio;
  if (settling()) {  // nothing measured yet
    s.L = s.sigma = s.T_P = s.T_L = std::nan("");
    return s;
  }
  s.tau = tau() - restart_tau_;
  const PistonReadouts r = piston_readouts(engine_->tally(), z_ref_, scene_.piston_mass());
  s.L = r.L;
  s.sigma = r.sigma;
  s.T_P = r.T_P;
  s.T_L = r.T_L;
  return s;
}

void LiveSimulation::advance(double tau) {
  if (settling()) {
    settle_step();
    return;
  }
  Engine& e = *engine_;
  const double before_tau = e.tau(), before_abs = frame_abs_;
  frame_abs_ += tau * time_per_tau_;
  e.advance_to(frame_abs_ - e.time_offset());
  e.flush();
  // the layer's temperature, sampled at the frame time (uniform in time at a steady speed)
  Tally& t = e.tally();
  const double local = frame_abs_ - e.time_offset();
  const double zp = e.piston_height_at(local);
  for (int i = 0; i < e.disks(); ++i) {
    double x, z, vx, vz;
    e.disk_at(i, local, x, z, vx, vz);
    add_layer_sample(t, zp, z, scene_.mass * vx * vx, scene_.mass * vz * vz, scene_.layer);
  }
  t.samples += 1;
  measured_time_ += frame_abs_ - before_abs;
  ++frame_;
  if (this->tau() - block_start_tau_ >= kBlockTau) close_block();  // (`tau` here is the step)
  // keep the conversion honest as the gas heats or cools
  const double dtau = e.tau() - before_tau;
  if (dtau > 0) time_per_tau_ = 0.9 * time_per_tau_ + 0.1 * (frame_abs_ - before_abs) / dtau;
}

Snapshot LiveSimulation::snapshot() const {
  const Engine& e = *engine_;
  const double local = frame_abs_ - e.time_offset();
  Snapshot snap = make_snapshot(FrameView{e, local, frame_, true, e.tally(), dwell_, z_ref_}, measured_time_);
  snap.tau = tau();
  snap.settling = settling();
  snap.settling_left = settling_left();
  snap.T_ratio_error = temperature_ratio().error;
  return snap;
}

void LiveSimulation::set(const std::string& key, double value) {
  if (!find_live_slider(key)) {
    std::string keys;
    for (const auto& slider : live_sliders()) keys += (keys.empty() ? "" : ", ") + std::string(slider.key);
    throw InputError("'" + key + "' is not a live parameter (allowed: " + keys + ")");
  }
  SceneParams s = scene_;
  set_scene_key(s, key, format_number(value));
  const LiveSegment seg = current();
  if (seg.tau >= kMinSegmentTau) segments_.push_back(seg);
  rebuild(s, true);
}

void LiveSimulation::apply(const SceneParams& scene) {
  // a preset is a new scene: a fresh start, so it shows its own steady state at once (a bad
  // scene is refused by rebuild before anything changes)
  check_live_scene(scene);
  segments_.clear();
  rebuild(scene, false);
}

void LiveSimulation::reset() {
  segments_.clear();
  rebuild(scene_, false);
}

void LiveSimulation::reseed(std::uint64_t seed) {
  SceneParams s = scene_;
  s.seed = seed;
  segments_.clear();
  rebuild(s, false);
}

double LiveSimulation::effective_temperature() const {
  const LiveSegment now = current();
  if (now.tau < kMinSegmentTau) return std::nan("");
  for (auto it = segments_.rbegin(); it != segments_.rend(); ++it) {
    if (it->mass_ratio == now.mass_ratio) continue;
    const double dL_dM = (now.L - it->L) / ((now.mass_ratio - it->mass_ratio) * scene_.mass);
    if (!(dL_dM < 0)) return std::nan("");
    return -scene_.gravity * now.sigma * now.sigma / dL_dM;
  }
  return std::nan("");
}

}  // namespace vp
