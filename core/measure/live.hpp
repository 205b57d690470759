// An open-ended simulation for the interactive viewer: advanced frame by frame in simulated
// time, with parameters (the sliders: alpha, alpha_p, mass_ratio, v_wall, gravity) changed
// between events. A change rebuilds the engine from the bodies' current positions and
// velocities, so every prediction is made afresh and validate() holds; the finished segment is
// kept (a change of M/m gives dL/dM, hence T_eff so far). The running statistics restart only
// after the scene's transient (collisions per particle), which runs as fast as the machine
// allows, a bounded number of events per frame: a piston falling to its new height would
// otherwise be counted (140 frames after the heavy preset T_P/T_L had read 72).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/engine/engine.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/density_profile.hpp"
#include "core/measure/frame.hpp"
#include "core/measure/statistics.hpp"

namespace vp {

// Statistics of one stretch of constant parameters, with the blocked errors (NaN until the
// blocks allow one).
struct LiveSegment {
  std::map<std::string, std::string> scene;  // its scene but M/m, as text (segments compare on it)
  double mass_ratio = 0;
  double tau = 0;  // collisions per particle measured
  double L = 0, sigma = 0, T_P = 0, T_L = 0;
  double L_error = std::nan(""), sigma_error = std::nan(""), T_P_error = std::nan("");
};

// A live estimate and its standard error (NaN where none can be shown yet).
struct LiveEstimate {
  double value = std::nan(""), error = std::nan("");
};

class LiveSimulation {
 public:
  explicit LiveSimulation(const SceneParams& scene);

  const SceneParams& scene() const { return scene_; }
  const Engine& engine() const { return *engine_; }

  // Moves the frame time on by `tau` collisions per particle (converted with the measured
  // time per collision per particle) and processes every event up to it.
  void advance(double tau);
  Snapshot snapshot() const;  // at the frame time, with the running statistics

  // A slider's key (live_controls.hpp) to `value`; InputError on others or bad values.
  void set(const std::string& key, double value);
  void apply(const SceneParams& scene);  // a preset: a fresh start of another scene
  void reset();                          // a fresh random start, same parameters and seed
  void reseed(std::uint64_t seed);       // a fresh random start with another seed

  double tau() const { return tau_base_ + engine_->tau(); }  // over the whole session
  double restart_tau() const { return restart_tau_; }        // tau when the statistics last restarted
  // Running the transient after a change (no statistics until it ends), and how much is left.
  bool settling() const { return tau() < settle_until_tau_; }
  double settling_left() const { return std::max(0.0, settle_until_tau_ - tau()); }
  static constexpr std::uint64_t kSettleEventsPerFrame = 40000;  // about 30 ms here
  const std::vector<LiveSegment>& segments() const { return segments_; }
  LiveSegment current() const;
  // T_eff = -g0 <sigma_Z^2> / (dL/dM) from this segment and the last one at another M/m and
  // otherwise the same scene (NaN
  // until there is one): the secant dL/dM between their masses over sigma_Z^2's mean over
  // that interval (from its ends, within 1% for masses a factor 2 apart in equilibrium; one
  // end's sigma^2 would be off by a third).
  LiveEstimate effective_temperature() const;
  // T_eff over the piston's temperature over the same interval (the mean of the two T_P).
  LiveEstimate effective_over_piston_temperature() const;
  // Every estimate below: its error the delete-one jackknife over blocks of 10 correlation
  // times (the largest estimated since the restart, from bins of kBlockTau collisions per
  // particle), NaN until there are kMinBlocks of them.
  LiveEstimate temperature_ratio() const;  // T_P/T_L
  LiveEstimate mean_height() const;        // L
  LiveEstimate height_sigma() const;       // sigma_Z
  // The wall's mean force over the total weight (1 in a steady state), its error the
  // balance's boundary term (pooling.hpp), not blocks: the force's telescoping pieces.
  LiveEstimate force_balance() const;
  static constexpr double kBlockTau = 25;           // the bins' length, collisions per particle
  static constexpr int kMinBlocks = 10;             // blocks of 10 correlation times before an error shows
  static constexpr std::size_t kMinBins = 16;       // bins before a correlation time is estimated
  static constexpr double kMinBalanceSamples = 50;  // frames before the force balance's error shows
  std::uint64_t rebuilds() const { return rebuilds_; }

 private:
  void rebuild(const SceneParams& scene, bool keep_state);
  void begin_settling();
  void settle_step();
  void restart_statistics();
  void close_block();
  LiveEstimate blocked(const Estimator& f) const;  // f of the running tally, error over blocks
  SceneParams scene_;
  std::unique_ptr<Engine> engine_;
  std::uint64_t rebuilds_ = 0;
  double frame_abs_ = 0;  // frame time, absolute (epoch offset included)
  double time_per_tau_ = 0;
  double measured_time_ = 0;
  double z_ref_ = 0;
  DwellHistogram dwell_;
  double restart_tau_ = 0;
  double settle_until_tau_ = 0;
  double settle_start_abs_ = 0, settle_start_tau_ = 0;  // where the transient began
  double tau_base_ = 0;                                 // collisions per particle of the engines before this one
  std::uint64_t frame_ = 0;
  std::vector<LiveSegment> segments_;
  std::vector<Tally> blocks_;  // the tally of each finished block since the restart
  Tally block_start_;          // the running tally when the current block began
  double block_start_tau_ = 0;
  double slowest_tau_bins_ = 0.5;  // the largest correlation time estimated since the restart, in bins
  bool error_shown_ = false;       // kMinBlocks blocks have existed since the restart
  DensityProfile profile_;         // the gas's density profile since the restart
};

}  // namespace vp
