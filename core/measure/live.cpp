#include "core/measure/live.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/engine/format.hpp"
#include "core/measure/observables.hpp"
#include "core/measure/statistics.hpp"

namespace vp {

namespace {
constexpr double kMinSegmentTau = 20;  // shorter segments are too noisy to keep
}

const std::vector<std::string>& live_preset_names() {
  static const std::vector<std::string> names = {"default", "light", "heavy", "dense", "equilibrium"};
  return names;
}

SceneParams live_preset(const std::string& name, const SceneParams& base) {
  const auto& names = live_preset_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InputError("preset '" + name + "' is not one of default, light, heavy, dense, equilibrium");
  SceneParams s = base;
  const SceneParams d;
  s.alpha = d.alpha;
  s.alpha_p = d.alpha_p;
  s.mass_ratio = d.mass_ratio;
  s.wall = d.wall;
  s.v_wall = d.v_wall;
  s.gravity = d.gravity;
  if (name == "light")
    s.mass_ratio = 30;  // the research's first figure: M/m 30, 75, 150
  else if (name == "heavy")
    s.mass_ratio = 150;
  else if (name == "dense")
    s.v_wall = 4;                    // reads well at full view
  else if (name == "equilibrium") {  // thermal wall, elastic: equipartition restored
    s.wall = WallKind::thermal;
    s.wall_temperature = 30;
    s.alpha = s.alpha_p = 1;
  }
  return s;
}

const std::string& live_preset_description(const std::string& name) {
  static const std::map<std::string, std::string> descriptions = {
      {"default",
       "The research's column: 420 inelastic disks (alpha 0.95) on a sawtooth floor moving at v_W, under a "
       "piston 60 times a disk's mass. The piston floats where the gas's pressure holds it; the histogram of "
       "ell = (Z - L)/sigma_Z is near the unit Gaussian, and <ell^3>, <ell^4> say how far (0 and 3 for a "
       "Gaussian)."},
      {"light",
       "A light piston (M/m 30, the research's first figure): it rides higher and its excursions are larger. "
       "Compare T_P/T_L with the equilibrium preset's: in a driven, inelastic gas the piston and the gas just "
       "below it need not share a temperature."},
      {"heavy",
       "A heavy piston (M/m 150): it sinks and compresses the gas below it. The readouts say 'settling' while "
       "it falls to its new height and start only after the scene's transient, so the fall is not counted. "
       "Its excursions relative to its height, sigma_Z/L, are smaller."},
      {"dense",
       "A slower floor (v_W 4): the same piston on a colder, denser gas, short enough to see every disk at true "
       "aspect, and its clusters."},
      {"equilibrium",
       "An elastic gas (alpha = alpha_P = 1) on a thermal floor at T_w: nothing is lost, so this is thermal "
       "equilibrium. The piston's temperature equals the gas's (T_P/T_L near 1): the reference against which "
       "the driven presets are read."},
  };
  const auto it = descriptions.find(name);
  if (it == descriptions.end())
    throw InputError("preset '" + name + "' is not one of default, light, heavy, dense, equilibrium");
  return it->second;
}

const std::vector<std::string>& LiveSimulation::slider_keys() {
  static const std::vector<std::string> keys = {"alpha", "alpha_p", "mass_ratio", "v_wall", "gravity"};
  return keys;
}

LiveSimulation::LiveSimulation(const SceneParams& scene) : scene_(scene) {
  validate_scene(scene_);
  if (!scene_.has_piston()) throw InputError("key 'wall' = periodic: the viewer shows a piston scene");
  rebuild(scene_, false);
}

void LiveSimulation::rebuild(const SceneParams& scene, bool keep_state) {
  validate_scene(scene);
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
}

void LiveSimulation::close_block() {
  Tally block = engine_->tally();
  block -= block_start_;
  blocks_.push_back(block);
  block_start_ = engine_->tally();
  block_start_tau_ = tau();
}

LiveSimulation::Ratio LiveSimulation::temperature_ratio() const {
  const double nan = std::nan("");
  if (settling()) return {nan, nan};
  const auto ratio = [&](const Tally& x) {
    return x.time > 0 && x.layer_count > 0 ? piston_temperature(x, scene_.piston_mass()) / layer_temperature(x) : nan;
  };
  Ratio r{ratio(const_cast<Engine&>(*engine_).tally()), nan};
  // Blocks merged 1, 2, 4, ... at a time while at least kMinBlocks remain, and the largest
  // of their jackknife errors (Flyvbjerg and Petersen's blocking): the piston's slow
  // oscillations make short blocks understate it. Equilibrium preset, 16 seeds, 1500
  // collisions per particle each: scatter 0.135 (+-0.025); stated 0.090 with fixed blocks of
  // 50, 0.103 merging while 10 blocks remain, 0.114 while 6 do.
  for (std::size_t merge = 1; blocks_.size() / merge >= static_cast<std::size_t>(kMinBlocks); merge *= 2) {
    std::vector<Tally> merged(blocks_.size() / merge);
    for (std::size_t b = 0; b < merged.size() * merge; ++b) merged[b / merge] += blocks_[b];
    const double error = estimate(merged, {}, ratio).error;  // (statistics.hpp: the run's own jackknife)
    if (!(error <= r.error)) r.error = error;                // (the first, or a larger one)
  }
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
  const Tally& t = const_cast<Engine&>(*engine_).tally();
  if (t.time > 0) {
    s.L = piston_mean_height(t, z_ref_);
    s.sigma = piston_height_sigma(t);
    s.T_P = piston_temperature(t, scene_.piston_mass());
  }
  s.T_L = t.layer_count > 0 ? layer_temperature(t) : std::nan("");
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
  Engine& e = const_cast<Engine&>(*engine_);
  const double local = frame_abs_ - e.time_offset();
  Snapshot snap = make_snapshot(FrameView{e, local, frame_, true, e.tally(), dwell_, z_ref_}, measured_time_);
  snap.tau = tau();
  snap.settling = settling();
  snap.settling_left = settling_left();
  snap.T_ratio_error = temperature_ratio().error;
  return snap;
}

void LiveSimulation::set(const std::string& key, double value) {
  const auto& keys = slider_keys();
  if (std::find(keys.begin(), keys.end(), key) == keys.end())
    throw InputError("'" + key + "' is not a live parameter (allowed: alpha, alpha_p, mass_ratio, v_wall, gravity)");
  SceneParams s = scene_;
  set_scene_key(s, key, format_number(value));
  const LiveSegment seg = current();
  if (seg.tau >= kMinSegmentTau) segments_.push_back(seg);
  rebuild(s, true);
}

void LiveSimulation::apply(const SceneParams& scene) {
  // a preset is a new scene: a fresh start, so it shows its own steady state at once
  scene_ = scene;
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
