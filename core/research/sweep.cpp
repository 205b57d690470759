#include "core/research/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/measure/atomic_file.hpp"
#include "core/measure/run.hpp"

namespace vp {

namespace fs = std::filesystem;

std::vector<PlanPoint> shard_points(const std::vector<PlanPoint>& all, int shard_index, int shard_count) {
  std::vector<PlanPoint> mine;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(shard_count)) == shard_index - 1) mine.push_back(all[k]);
  return mine;
}

std::string point_dir(const std::string& out_dir, const PlanPoint& point) {
  return (fs::path(out_dir) / "points" / point.name).string();
}

bool point_finished(const std::string& dir, const PlanPoint& point) {
  const fs::path summary = fs::path(dir) / "summary.json";
  std::error_code ec;
  if (!fs::exists(summary, ec)) return false;
  std::ifstream in(summary);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception&) {
    return false;  // unreadable: run the point again (summaries are written atomically)
  }
  const auto expected = scene_as_text(point.scene);
  if (!j.contains("params")) return false;
  const bool complete = j.value("complete", true);
  const auto defaults = scene_as_text(SceneParams{});
  for (const auto& [key, text] : expected) {
    if (!j["params"].contains(key) && defaults.at(key) == text) continue;  // a key added since, at its default
    if (key == "duration" && point.scene.has_target()) continue;           // a run to a target records what it measured
    if (!j["params"].contains(key))
      throw OutputError("'" + summary.string() + "' has no parameter '" + key + "': not a result of this version");
    const auto& v = j["params"][key];
    const bool same = v.is_string()                         ? v.get<std::string>() == text
                      : key == "seed"                       ? std::to_string(v.get<std::uint64_t>()) == text
                      : key == "n" || key == "trajectories" ? std::to_string(v.get<long long>()) == text
                                                            : v.get<double>() == std::stod(text);
    if (!same)
      throw OutputError("'" + summary.string() + "' holds a run with " + key + " = " + v.dump() + ", the plan asks " +
                        text + ": use another --out for another plan or profile");
  }
  return complete;  // an interrupted point's summary says complete = false
}

namespace {

// One recorded point is the plan's point now: same name and parameters, where a key the
// recorded one lacks (added to the program since it was written) is at its default now.
bool same_point(const nlohmann::json& recorded, const nlohmann::json& now,
                const std::map<std::string, std::string>& defaults) {
  if (recorded.value("name", "") != now.value("name", "")) return false;
  const nlohmann::json& a = recorded["params"];
  const nlohmann::json& b = now["params"];
  for (const auto& [key, value] : b.items()) {
    if (!a.contains(key)) {
      const auto d = defaults.find(key);
      if (d == defaults.end() || value != d->second) return false;
    } else if (a[key] != value) {
      return false;
    }
  }
  for (const auto& [key, value] : a.items())
    if (!b.contains(key)) return false;
  return true;
}

// The recorded sweep is the plan's now, or a part of it: every recorded point is one of the
// plan's with the same parameters. A profile's grid made denser or wider (issue 37's settle
// grids) so keeps its finished points (a point's seed comes from its name alone, plan.hpp);
// a point dropped or changed is another sweep.
bool recorded_within(const nlohmann::json& recorded, const nlohmann::json& now) {
  if (!recorded.is_array() || recorded.size() > now.size()) return false;
  const auto defaults = scene_as_text(SceneParams{});
  for (const auto& r : recorded) {
    const bool found = std::any_of(now.begin(), now.end(), [&](const nlohmann::json& p) {
      return p.value("name", "") == r.value("name", "") && same_point(r, p, defaults);
    });
    if (!found) return false;
  }
  return true;
}

}  // namespace

SweepState prepare_sweep(const Plan& plan, const SweepOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 1 || options.shard_index > options.shard_count)
    throw InputError("--shard I/N: need 1 <= I <= N");
  const std::vector<PlanPoint> all = expand_plan(plan, options.profile);
  const nlohmann::json record = plan_record(plan, options.profile, all);
  check_output_dir(options.out_dir);
  make_output_dir(options.out_dir);
  const fs::path record_path = fs::path(options.out_dir) / "plan.json";
  std::error_code ec;
  if (fs::exists(record_path, ec)) {
    std::ifstream in(record_path);
    nlohmann::json old;
    try {
      in >> old;
    } catch (const nlohmann::json::exception&) {
      throw OutputError("'" + record_path.string() + "' is not readable JSON: not a sweep directory of this program");
    }
    if (old.value("plan", "") != record["plan"] || old.value("profile", "") != record["profile"] ||
        !recorded_within(old["points"], record["points"]))
      throw OutputError("--out '" + options.out_dir + "' holds a sweep of plan '" + old.value("plan", "?") +
                        "' profile '" + old.value("profile", "?") + "' with other points: use another --out");
    // The same points or more: the grid or the analysis settings (title, threshold, options)
    // may have changed; keep the newest record.
    if (old != record) write_file_atomic(record_path.string(), record.dump(2) + "\n");
  } else {
    write_file_atomic(record_path.string(), record.dump(2) + "\n");
  }

  SweepState state;
  state.points = shard_points(all, options.shard_index, options.shard_count);
  for (const auto& p : state.points) state.finished.push_back(point_finished(point_dir(options.out_dir, p), p));
  return state;
}

void run_point(const PlanPoint& point, const SweepOptions& options, const std::function<void(double)>& progress) {
  RunOptions ro;
  ro.threads = options.threads;
  const std::string dir = point_dir(options.out_dir, point);
  make_output_dir(dir);
  ro.checkpoint_path = dir + "/checkpoint.bin";
  ro.dump_dir = dir;  // a plan's trajectory file goes into each point's directory
  ro.checkpoint_every = options.checkpoint_every;
  ro.stop = options.stop;
  std::error_code ec;
  if (fs::exists(ro.checkpoint_path, ec)) ro.resume_path = ro.checkpoint_path;  // a point that was in flight
  if (progress) ro.progress = [&](double fraction, double, double) { progress(fraction); };
  const RunOutput out = run_scene(point.scene, ro);
  write_run_output(out, dir);  // and removes its checkpoint
}

SweepResult run_sweep(const Plan& plan, const SweepOptions& options) {
  const SweepState state = prepare_sweep(plan, options);
  const std::vector<PlanPoint>& mine = state.points;
  SweepResult result;
  result.points = static_cast<int>(mine.size());
  double total = 0, finished_cost = 0;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    total += mine[k].cost();
    if (state.finished[k]) {
      finished_cost += mine[k].cost();
      ++result.skipped;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  double ran_cost = 0;
  int points_done = result.skipped;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    if (state.finished[k]) continue;
    const PlanPoint& point = mine[k];
    std::function<void(double)> progress;
    if (options.progress) {
      progress = [&, k](double fraction) {
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double ran_now = ran_cost + fraction * mine[k].cost();
        const double rate = secs > 0 ? ran_now / secs : 0;
        const double left = rate > 0 ? (total - finished_cost - ran_now) / rate : 0;
        options.progress(total > 0 ? (finished_cost + ran_now) / total : 1, rate, left, mine[k].name, points_done,
                         result.points);
      };
    }
    run_point(point, options, progress);
    ran_cost += point.cost();
    ++points_done;
    ++result.ran;
  }
  return result;
}

}  // namespace vp
