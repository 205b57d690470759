#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/cli.hpp"
#include "app/failure.hpp"
#include "app/signals.hpp"
#include "core/engine/engine.hpp"
#include "core/measure/atomic_file.hpp"
#include "core/measure/run.hpp"
#include "core/research/plan.hpp"
#include "core/research/sweep.hpp"

#ifdef VIBROPISTON_HAVE_MPI
#include "app/sweep_mpi.hpp"
#endif

namespace vp::cli {

namespace {

// Single-thread throughput of the default scene on the reference 2-core machine
// (docs/PERFORMANCE.md): turns collision counts into a CPU-time estimate for --dry-run.
constexpr double kCollisionsPerCpuSecond = 5e5;

std::string duration_text(double seconds) {
  char buf[64];
  if (seconds < 90)
    std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (seconds < 5400)
    std::snprintf(buf, sizeof buf, "%.0f min", seconds / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
  return buf;
}

void parse_shard(const std::string& text, int& index, int& count) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("junk");
    const std::string rest = text.substr(slash + 1);
    count = std::stoi(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw InputError("--shard '" + text + "': expected I/N with integers 1 <= I <= N");
  }
  if (count < 1 || index < 1 || index > count)
    throw InputError("--shard '" + text + "': expected I/N with integers 1 <= I <= N");
}

// Each point's predicted CPU time: from its collisions at the reference rate, or, for a point
// run to a target, from its pilots (run here: the only way to know how long a target takes).
int dry_run(const Plan& plan, const SweepArgs& args, const SweepOptions& options,
            const std::vector<PlanPoint>& points) {
  std::cout << "plan " << plan.name << " (figure " << (plan.figure.empty() ? "none" : plan.figure) << "), profile "
            << options.profile << ", shard " << options.shard_index << "/" << options.shard_count << ": "
            << points.size() << " points\n";
  double cpu = 0, pilots_cpu = 0;
  int problems = 0;
  for (const auto& p : points) {
    std::cout << "  " << p.name << "  v_wall=" << p.scene.v_wall << "  ";
    if (!p.scene.has_target()) {
      std::cout << p.cost() / 1e6 << " M collisions, about " << duration_text(p.cost() / kCollisionsPerCpuSecond)
                << " of CPU time\n";
      cpu += p.cost() / kCollisionsPerCpuSecond;
      continue;
    }
    RunOptions run_options;
    run_options.threads = args.threads;
    const TargetForecast f = forecast_targets(p.scene, run_options);
    pilots_cpu += f.pilot_cpu_seconds;
    if (!f.problem.empty()) {
      ++problems;
      std::cout << "WILL FAIL: " << f.problem << "\n";
    } else {
      cpu += f.predicted_cpu_seconds;
      std::cout << "about " << duration_text(f.predicted_cpu_seconds) << " of CPU time ("
                << std::llround(f.planned_duration) << " collisions per particle for " << f.binding
                << ", from pilots of " << duration_text(f.pilot_cpu_seconds) << ")\n";
    }
    std::cout.flush();
  }
  std::cout << "total about " << duration_text(cpu) << " of CPU time";
  if (pilots_cpu > 0) std::cout << " (the pilots of this forecast took " << duration_text(pilots_cpu) << ")";
  std::cout << "\n";
  if (problems > 0) {
    std::fprintf(stderr, "vibropiston: error: %d point%s would need more than max_duration (listed above)\n", problems,
                 problems == 1 ? "" : "s");
    return 2;
  }
  return 0;
}

}  // namespace

void add_sweep(CLI::App& app, SweepArgs& args) {
  auto* sweep = app.add_subcommand("sweep", "Run every point of a plan (assets/plans/*.toml), resumably");
  sweep->add_option("plan", args.plan_file, "Plan file, or a bundled plan by name (e.g. fig8_Teff)")->required();
  sweep
      ->add_option("--profile", args.profile,
                   "Profile of the plan: the research's plans have smoke, quick and paper (fig8-10 and "
                   "equilibrium_fdt also settle); a plan of one's own names its own (without --profile: quick, or "
                   "the plan's only profile); an unknown one is refused naming the plan's")
      ->capture_default_str()
      ->each([&args](const std::string&) { args.profile_given = true; });
  sweep->add_option("--out", args.out_dir, "Sweep directory (default: sweeps/PLAN-PROFILE)");
  add_threads_option(sweep, args.threads, "Worker threads per point");
  sweep->add_option("--shard", args.shard, "Run only shard I of N (1 <= I <= N), e.g. a job array's task");
  sweep->add_flag("--dry-run", args.dry_run, "List the points and the estimated CPU time; run nothing");
  add_quiet_flag(sweep, args.quiet, "bar");
  sweep->add_option("--checkpoint-every", args.checkpoint_every, "Seconds between checkpoints of the point in flight")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
}

int do_sweep(const SweepArgs& args) {
#ifdef VIBROPISTON_HAVE_MPI
  if (launched_by_mpi() && !args.dry_run) return do_sweep_mpi(args);
#endif
  Plan plan;
  std::string profile;
  SweepOptions options;
  std::vector<PlanPoint> points;
  try {
    plan = load_plan_argument(args.plan_file);
    profile = sweep_profile(plan, args.profile, args.profile_given);
    options.profile = profile;
    options.threads = args.threads;
    options.checkpoint_every = args.checkpoint_every;
    if (!args.shard.empty()) parse_shard(args.shard, options.shard_index, options.shard_count);
    options.out_dir = args.out_dir.empty() ? "sweeps/" + plan.name + "-" + profile : args.out_dir;
    points = shard_points(expand_plan(plan, profile), options.shard_index, options.shard_count);
    if (!args.dry_run) check_output_dir(options.out_dir);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  }
  if (args.dry_run) return dry_run(plan, args, options, points);
  double cost = 0;
  bool targets = false;
  for (const auto& p : points) {
    cost += p.cost();
    targets = targets || p.scene.has_target();
  }
  if (!args.quiet) {
    // (a point run to a target costs what its pilots find: only --dry-run can say)
    std::fprintf(stderr, "plan %s, profile %s: %zu points, %s %s of CPU time%s\n", plan.name.c_str(), profile.c_str(),
                 points.size(), targets ? "at least" : "about", duration_text(cost / kCollisionsPerCpuSecond).c_str(),
                 targets ? " (run to targets: --dry-run predicts it)" : "");
    options.progress = [](double fraction, double rate, double left, const std::string& name, int done, int count) {
      constexpr int kBar = 24;
      const int filled = static_cast<int>(std::lround(fraction * kBar));
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kBar, '-');
      std::fprintf(stderr, "\r[%s] %5.1f%%  point %d/%d %-34.34s %.2g M coll/s, %s left   ", bar.c_str(),
                   100 * fraction, done + 1, count, name.c_str(), rate / 1e6, duration_text(left).c_str());
      std::fflush(stderr);
    };
  }
  install_stop_handlers();
  options.stop = stop_flag();
  SweepResult r;
  try {
    r = run_sweep(plan, options);
  } catch (const Interrupted& e) {
    std::fprintf(stderr,
                 "\nvibropiston: interrupted by %s: the point in flight checkpointed; rerun the same command to "
                 "continue\n",
                 e.signal == SIGTERM ? "SIGTERM" : "SIGINT");
    return 128 + e.signal;
  } catch (...) {
    return report_failure(true);
  }
  if (!args.quiet) std::fprintf(stderr, "\r%130s\r", "");
  std::cout << "sweep " << plan.name << " (" << profile << "): " << r.points << " points in shard "
            << options.shard_index << "/" << options.shard_count << ", " << r.ran << " run, " << r.skipped
            << " already done; results in " << options.out_dir << "\n";
  return 0;
}

}  // namespace vp::cli
