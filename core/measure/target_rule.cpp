#include "core/measure/target_rule.hpp"

#include <algorithm>
#include <cmath>

#include "core/engine/format.hpp"
#include "core/measure/pooling.hpp"
#include "core/measure/run_output.hpp"

namespace vp {

namespace {

// Paths of the objects of `j` with a value and an error (the Estimate shape of summary.json).
void estimate_paths(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [name, item] : j.items()) {
    if (!item.is_object()) continue;
    const std::string path = prefix.empty() ? name : prefix + "." + name;
    if (item.contains("value") && item.contains("error") && item.contains("error_trajectories"))
      out.push_back(path);
    else
      estimate_paths(item, path, out);
  }
}

nlohmann::json::json_pointer pointer_of(const std::string& key) {
  std::string p;
  for (char c : key) p += (c == '.') ? '/' : c;
  return nlohmann::json::json_pointer("/" + p);
}

double number_or_nan(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : std::nan("");
}

double largest_error_ratio(const StageOutcome& outcome) {
  double worst = 0;
  for (const auto& c : outcome.checks) worst = std::max(worst, c.error / c.wanted);
  return worst;
}

}  // namespace

namespace {

// Every estimate a summary of a scene with this wall can carry: the paths in a summary with
// every optional part present.
std::vector<std::string> keys_of(WallKind wall) {
  SceneParams scene;
  scene.wall = wall;
  RunEstimates all;
  all.layer.sampled = scene.has_piston();
  all.scaled.present = wall == WallKind::sawtooth;
  all.balance.has_power = wall == WallKind::sawtooth;
  std::vector<std::string> keys;
  estimate_paths(summary_json(scene, all, RunTiming{}), "", keys);
  return keys;
}

}  // namespace

std::vector<std::string> target_keys(const SceneParams& scene) {
  // They depend on the wall alone: made once per wall (plans check every point's targets).
  static const std::vector<std::string> by_wall[3] = {keys_of(WallKind::sawtooth), keys_of(WallKind::thermal),
                                                      keys_of(WallKind::periodic)};
  return by_wall[static_cast<int>(scene.wall)];
}

std::vector<Target> scene_targets(const SceneParams& scene) {
  const std::vector<Target> targets = parse_targets(scene.target);
  if (targets.empty()) return targets;
  const std::vector<std::string> keys = target_keys(scene);
  for (const auto& t : targets) {
    if (std::find(keys.begin(), keys.end(), t.key) != keys.end()) continue;
    std::string known;
    for (const auto& k : keys) known += (known.empty() ? "" : ", ") + k;
    throw InputError("key 'target': '" + t.key + "' is not an estimate of this scene's summary.json (known: " + known +
                     ")");
  }
  return targets;
}

std::vector<TargetCheck> check_targets(const std::vector<Target>& targets, const nlohmann::json& summary) {
  std::vector<TargetCheck> checks;
  for (const auto& t : targets) {
    TargetCheck c;
    const auto ptr = pointer_of(t.key);
    if (summary.contains(ptr)) {
      c.value = number_or_nan(summary.at(ptr).value("value", nlohmann::json()));
      c.error = number_or_nan(summary.at(ptr).value("error", nlohmann::json()));
    } else {
      c.value = c.error = std::nan("");
    }
    c.wanted = t.relative ? t.error * std::fabs(c.value) : t.error;
    checks.push_back(c);
  }
  return checks;
}

double TargetProgress::pilots_duration() const {
  double total = 0;
  for (std::size_t k = 0; k < pilots.size(); ++k)
    if (k + 1 == pilots.size() || !pilots[k].stationary) total += pilots[k].duration;  // (a continued one: at its end)
  return total;
}

TargetProgress start_targets(const SceneParams& scene) {
  TargetProgress p;
  p.stage = TargetStage::pilot;
  p.stage_duration = scene.pilot;
  return p;
}

void advance_targets(const SceneParams& scene, const std::vector<Target>& targets, const StageOutcome& outcome,
                     TargetProgress& progress) {
  switch (progress.stage) {
    case TargetStage::pilot: {
      progress.pilots.push_back(outcome);
      // Too few blocks for a trustworthy error (blocks grow in proportion to the duration: the
      // next pilot asks for the missing factor, with a quarter to spare), or a drift (the pilot
      // was still transient: twice as long).
      const bool usable = outcome.blocks >= kMinPilotBlocks && outcome.stationary;
      const double factor = outcome.blocks >= kMinPilotBlocks
                                ? 2.0
                                : std::clamp(1.25 * kMinPilotBlocks / std::max<double>(1, outcome.blocks), 2.0, 16.0);
      const double longer = std::min(factor * outcome.duration, scene.max_duration);
      if (!usable && progress.pilots.size() < static_cast<std::size_t>(kMaxPilots) && longer > outcome.duration) {
        progress.stage_duration = longer;
        return;
      }
      double planned = 0;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        const TargetCheck& c = outcome.checks[k];
        if (!(std::isfinite(c.error) && c.error >= 0 && c.wanted > 0))
          throw InputError("key 'target': '" + targets[k].text() + "': the pilot of " +
                           format_number(outcome.duration, 4) + " collisions per particle gives " + targets[k].key +
                           (std::isfinite(c.error) ? " = " + format_number(c.value, 4) + ", a relative error of zero"
                                                   : " no error (none can be estimated)"));
        const double needed = outcome.duration * (c.error / c.wanted) * (c.error / c.wanted) * kTargetDurationMargin;
        if (needed > planned) {
          planned = needed;
          progress.binding = k;
        }
      }
      if (planned > scene.max_duration) {
        const TargetCheck& c = outcome.checks[progress.binding];
        throw InputError("key 'target': '" + targets[progress.binding].text() + "' needs about " +
                         format_number(planned, 2) + " collisions per particle (the pilot of " +
                         format_number(outcome.duration, 4) + " reached " +
                         format_value_error(c.value, c.error, " +- ") +
                         "), above max_duration = " + format_number(scene.max_duration, 4) +
                         "; raise max_duration, loosen the target or add trajectories");
      }
      if (planned <= outcome.duration) {
        // The pilot already meets every target with the margin: it is kept as the measurement
        // (issue 41: a loose target cost more than the fixed run it replaced). Its length was set
        // by its blocks, not by its errors; only keeping it looks at them, and where that look
        // could go either way the target is close and the fresh measurement below is the rule.
        progress.planned_duration = outcome.duration;
        progress.stage = TargetStage::finished;
        return;
      }
      progress.planned_duration = planned;
      progress.stage = TargetStage::measurement;
      progress.stage_duration = planned;
      return;
    }
    case TargetStage::measurement: {
      const double worst = largest_error_ratio(outcome);
      const double room = scene.max_duration - progress.planned_duration;
      if (worst > 1 && room > 0) {
        progress.extension_duration =
            std::min(room, progress.planned_duration * (worst * worst * kTargetDurationMargin - 1));
        progress.stage = TargetStage::extension;
        progress.stage_duration = progress.extension_duration;
        return;
      }
      progress.stage = TargetStage::finished;
      return;
    }
    case TargetStage::extension:
    case TargetStage::finished:
      progress.stage = TargetStage::finished;
      return;
  }
}

nlohmann::json targets_json(const std::vector<Target>& targets, const TargetProgress& progress,
                            const StageOutcome& final_outcome) {
  nlohmann::json j;
  nlohmann::json items = nlohmann::json::array();
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const TargetCheck& c = final_outcome.checks[k];
    const TargetCheck* pilot = progress.pilots.empty() ? nullptr : &progress.pilots.back().checks[k];
    items.push_back({{"key", targets[k].key},
                     {"requested", targets[k].text()},
                     {"wanted_error", finite_or_null(c.wanted)},
                     {"value", finite_or_null(c.value)},
                     {"error", finite_or_null(c.error)},
                     {"met", c.met()},
                     {"pilot_error", pilot ? finite_or_null(pilot->error) : nlohmann::json(nullptr)}});
  }
  j["targets"] = items;
  nlohmann::json pilots = nlohmann::json::array();
  for (std::size_t k = 0; k < progress.pilots.size(); ++k) {
    const StageOutcome& p = progress.pilots[k];
    // (a pilot's duration counts from its start: one continued from the last is that pilot run on)
    const bool continued = k > 0 && progress.pilots[k - 1].stationary;
    pilots.push_back(
        {{"duration", p.duration}, {"blocks", p.blocks}, {"stationary", p.stationary}, {"continues", continued}});
  }
  j["pilots"] = pilots;
  j["pilots_duration"] = progress.pilots_duration();
  j["pilot_kept"] = progress.pilot_kept();
  j["binding"] = targets.empty() ? "" : targets[progress.binding].key;
  j["planned_duration"] = progress.planned_duration;
  j["extension_duration"] = progress.extension_duration;
  j["actual_duration"] = progress.planned_duration + progress.extension_duration;
  j["all_met"] = std::all_of(final_outcome.checks.begin(), final_outcome.checks.end(),
                             [](const TargetCheck& c) { return c.met(); });
  j["rule"] = {{"method",
                "two-stage: pilot (kept if it meets every target, else discarded), measurement fixed from it, at "
                "most one extension"},
               {"duration_margin", kTargetDurationMargin},
               {"min_pilot_blocks", kMinPilotBlocks},
               {"max_pilots", kMaxPilots}};
  return j;
}

std::string targets_table(const std::vector<Target>& targets, const TargetProgress& progress,
                          const StageOutcome& final_outcome) {
  std::string table;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const TargetCheck& c = final_outcome.checks[k];
    table += "  target " + targets[k].text() + ": error " + format_number(c.error, 2) + " (wanted " +
             format_number(c.wanted, 2) + ")" + (c.met() ? ", met" : ", NOT met") + "\n";
  }
  const auto whole = [](double tau) { return std::to_string(std::llround(tau)); };
  const std::string looks = std::to_string(progress.pilots.size()) + (progress.pilots.size() == 1 ? " look" : " looks");
  if (progress.pilot_kept())
    table += "  measured " + whole(progress.planned_duration) +
             " collisions per particle: the pilot met every target and is the measurement (" + looks + ")\n";
  else
    table += "  measured " + whole(progress.planned_duration + progress.extension_duration) +
             " collisions per particle (planned " + whole(progress.planned_duration) + " for " +
             targets[progress.binding].key + (progress.extension_duration > 0 ? ", then extended once" : "") +
             "), after pilots of " + whole(progress.pilots_duration()) + " in all (" + looks + ")\n";
  return table;
}

}  // namespace vp
