// Runs to a requested precision: the estimates a target may name (the syntax is
// core/engine/target.hpp), and the two-stage rule that decides how long to measure.
//
// Why two stages: stopping a run when its error first drops below the target biases the
// estimate (an error that fluctuates low stops the run early, and errors correlate with values:
// a low sigma_Z has a low error). Here a pilot measurement measures each target's error: run on
// (its sums kept) while its errors rest on too few blocks, afresh after a drift. If it already
// meets every target with the margin it is kept as the measurement (a loose target costs no
// more than the pilot); else it is discarded, the measurement's length is fixed from it (errors
// fall as 1/sqrt(duration)) with a margin, and run from fresh sums; if a target is still missed
// it is extended once, by the length its own error asks for. The only looks at the kept data's
// own errors are keeping the pilot and that one extension (docs/OUTPUT.md, "Runs to a target"). tests/test_targets.cpp
// checks the rule on AR(1) series, and bench/target_bias.sh on the exact equilibrium.
//
// The rule is pure (an outcome in, the next stage out): the runner (core/measure/run.cpp)
// runs the stages, checkpoints TargetProgress, and a resumed run decides the same way.
#pragma once

#include <cstddef>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/engine/archive.hpp"
#include "core/engine/scene.hpp"
#include "core/engine/target.hpp"

namespace vp {

// The estimates a scene's summary.json carries (paths of objects with a value and an error),
// the keys a target may name; the scene's targets, each checked to name one (InputError).
std::vector<std::string> target_keys(const SceneParams& scene);
std::vector<Target> scene_targets(const SceneParams& scene);

// ---- the two-stage rule ----------------------------------------------------------------

// A duration margin: the measurement is planned for margin times the length the pilot
// predicts, so an error estimate that came out a little low still meets the target (errors
// then land about 5% under it; about a third of runs still need their one extension, while a
// margin of 1.2 would land errors 9% under and reach down to 0.78 of the target).
constexpr double kTargetDurationMargin = 1.1;
// A pilot's errors must rest on this many blocks (a relative uncertainty of the error of about
// 1/sqrt(2 x 128) = 6%; with 64, an AR(1) test reached errors down to 0.73 of the target); a pilot with fewer, or one
// whose stationarity test finds a drift, is discarded and run again longer (the discarded one lengthens the transient):
// as long as its blocks ask for, or twice as long after a drift, within max_duration.
constexpr std::size_t kMinPilotBlocks = 128;
constexpr int kMaxPilots = 8;

// One target after a stage: the value and error reached, and the absolute error it asks for.
struct TargetCheck {
  double value = 0, error = std::numeric_limits<double>::quiet_NaN();
  double wanted = std::numeric_limits<double>::quiet_NaN();  // absolute target error
  bool met() const { return error <= wanted; }
};

// What a stage (a pilot or the measurement) measured.
struct StageOutcome {
  double duration = 0;  // collisions per particle measured
  std::size_t blocks = 0;
  bool stationary = true;           // or untested
  std::vector<TargetCheck> checks;  // one per target, in the scene's order
};

enum class TargetStage : std::uint32_t { pilot = 0, measurement = 1, extension = 2, finished = 3 };

// The rule's record of a run, in checkpoints and summary.json.
struct TargetProgress {
  TargetStage stage = TargetStage::pilot;
  double stage_duration = 0;  // of the stage in flight
  std::vector<StageOutcome> pilots;
  double planned_duration = 0;    // from the last pilot
  double extension_duration = 0;  // 0: not extended
  std::size_t binding = 0;        // the target that set the planned duration
  // The pilot in flight continues the last one (which was stationary but had too few blocks:
  // its sums are kept and it runs on), rather than starting afresh (after a drift).
  bool continues_pilot() const { return stage == TargetStage::pilot && !pilots.empty() && pilots.back().stationary; }
  // The last pilot was kept as the measurement (it met every target).
  bool pilot_kept() const {
    return stage == TargetStage::finished && !pilots.empty() && planned_duration == pilots.back().duration &&
           extension_duration == 0;
  }
  // Collisions per particle the pilots measured: a continued pilot counts once, at its end.
  double pilots_duration() const;
  template <class Archive>
  void serialize(Archive& a);
};

// Each target's value, error and wanted error from a stage's summary.json.
std::vector<TargetCheck> check_targets(const std::vector<Target>& targets, const nlohmann::json& summary);

// The first pilot's length: the scene's `pilot`.
TargetProgress start_targets(const SceneParams& scene);

// After a stage: the next stage and its length, or finished. A pilot that plans more than the
// scene's max_duration throws InputError (before measuring) naming the target, the duration
// it needs and what the pilot measured.
void advance_targets(const SceneParams& scene, const std::vector<Target>& targets, const StageOutcome& outcome,
                     TargetProgress& progress);

// summary.json's "target": the requested targets with the errors reached and whether each was
// met, the pilots, the planned, extension and actual durations, the rule's constants.
nlohmann::json targets_json(const std::vector<Target>& targets, const TargetProgress& progress,
                            const StageOutcome& final_outcome);
// The same for the run's table: one line per target, then the durations.
std::string targets_table(const std::vector<Target>& targets, const TargetProgress& progress,
                          const StageOutcome& final_outcome);

template <class Archive>
void TargetProgress::serialize(Archive& a) {
  a.io(stage);
  if (stage > TargetStage::finished) throw CheckpointError("unknown target stage");
  a.io(stage_duration);
  std::uint32_t n = static_cast<std::uint32_t>(pilots.size());
  a.io(n);
  if (n > static_cast<std::uint32_t>(kMaxPilots)) throw CheckpointError("too many pilots");
  pilots.resize(n);
  for (auto& p : pilots) {
    a.io(p.duration);
    std::uint64_t blocks = p.blocks;
    a.io(blocks);
    p.blocks = static_cast<std::size_t>(blocks);
    a.io(p.stationary);
    std::uint32_t m = static_cast<std::uint32_t>(p.checks.size());
    a.io(m);
    if (m > 1000) throw CheckpointError("too many targets");
    p.checks.resize(m);
    for (auto& c : p.checks) {
      a.io(c.value);
      a.io(c.error);
      a.io(c.wanted);
    }
  }
  a.io(planned_duration);
  a.io(extension_duration);
  std::uint64_t b = binding;
  a.io(b);
  binding = static_cast<std::size_t>(b);
}

}  // namespace vp
