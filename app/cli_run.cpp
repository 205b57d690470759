#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/cli.hpp"
#include "app/failure.hpp"
#include "app/signals.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/atomic_file.hpp"
#include "core/measure/checkpoint.hpp"
#include "core/measure/output_dir.hpp"
#include "core/measure/run.hpp"
#include "core/measure/run_output.hpp"
#include "core/measure/xyz_dump.hpp"

namespace vp::cli {

namespace fs = std::filesystem;

void add_run(CLI::App& app, RunArgs& args) {
  auto* run = app.add_subcommand("run", "Headless statistics run of one scene; prints a table, writes files to --out");
  add_scene_options(run, args.scene);
  run->add_option("--out", args.out_dir,
                  "Directory for summary.json, timeseries.csv, hist_ell.csv, hist_zv.csv, profiles.csv");
  add_threads_option(run, args.threads,
                     "Worker threads for trajectories (one trajectory of a bulk box of 10^5 disks or more: for its "
                     "domains)");
  add_quiet_flag(run, args.quiet, "line");
  run->add_option("--resume", args.resume_dir, "Continue the run whose checkpoint is in this directory");
  run->add_flag("--force", args.force, "Overwrite results or an unfinished run already in --out");
  run->add_option("--dump", args.dump,
                  "Trajectory file (extended XYZ) of trajectory 0's measurement; same as --set dump=FILE");
  run->add_option("--dump-every", args.dump_every,
                  "Collisions per particle between its frames (default: 100 frames); same as --set dump_every=TAU");
  run->add_option("--target", args.targets,
                  "Run to a precision: KEY=ERROR, an estimate of summary.json and its standard error (or a percentage "
                  "of its value), e.g. piston.ell3=0.02 or scaled.L_star=0.1% (repeatable; the scene key target)")
      ->take_all();
  run->add_option("--checkpoint-every", args.checkpoint_every, "Seconds between checkpoints (with --out)")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
}

namespace {

// --dump, --dump-every and --target are the scene keys dump, dump_every and target, applied
// after --set.
std::vector<std::string> scene_sets(const RunArgs& args) {
  std::vector<std::string> sets = args.scene.sets;
  if (!args.dump.empty()) sets.push_back("dump=" + args.dump);
  if (!args.dump_every.empty()) sets.push_back("dump_every=" + args.dump_every);
  if (!args.targets.empty()) {
    std::string joined;
    for (const auto& t : args.targets) joined += (joined.empty() ? "" : ", ") + t;
    sets.push_back("target=" + joined);
  }
  return sets;
}

// The scene to run: the checkpoint's when resuming without a restated scene (a restatement
// must agree with it, and keeps its trajectory file); otherwise --scene and --set.
SceneParams scene_of(const RunArgs& args) {
  const auto sets = scene_sets(args);
  if (args.resume_dir.empty()) return resolve_scene(args.scene.scene_file, sets, SceneParams{});
  const SceneParams saved = checkpoint_scene(resumable_checkpoint(args.resume_dir, cli_output_words()));
  if (args.scene.scene_file.empty() && sets.empty()) return saved;
  SceneParams scene = resolve_scene(args.scene.scene_file, sets, SceneParams{});
  if (scene.dump.empty()) {
    scene.dump = saved.dump;
    scene.dump_every = saved.dump_every;
  }
  return scene;
}

// A run stopped by a signal: its summary says how to continue (with --out), and so does stderr.
int report_interrupted(const Interrupted& e, const SceneParams& scene, const std::string& out_dir,
                       bool progress_shown) {
  const char* nl = progress_shown ? "\n" : "";
  const char* name = e.signal == SIGTERM ? "SIGTERM" : "SIGINT";
  if (out_dir.empty()) {
    std::fprintf(stderr, "%svibropiston: interrupted by %s: no --out, nothing saved\n", nl, name);
  } else {
    const std::string resume = cli_output_words().resume_call(out_dir);
    try {
      write_file_atomic(out_dir + "/summary.json",
                        interrupted_summary_json(scene, name, e.fraction, resume).dump(2) + "\n");
    } catch (const OutputError&) {  // (the checkpoint is what matters, and it is written)
    }
    std::fprintf(stderr, "%svibropiston: interrupted by %s at %.1f%%: checkpoint in %s; continue with: %s\n", nl, name,
                 100 * e.fraction, out_dir.c_str(), resume.c_str());
  }
  return 128 + e.signal;
}

}  // namespace

int do_run(const RunArgs& args) {
  bool progress_shown = false;
  SceneParams scene;
  std::string out_dir = args.out_dir;
  try {
    if (!args.resume_dir.empty()) {
      if (!out_dir.empty() && fs::absolute(out_dir) != fs::absolute(args.resume_dir))
        throw InputError("--resume DIR continues in DIR: drop --out or give the same directory");
      out_dir = args.resume_dir;
    }
    scene = scene_of(args);
    RunOptions options;
    options.threads = args.threads;
    options.stop = stop_flag();
    if (!out_dir.empty()) {
      const RunDir dir = claim_run_dir(out_dir, scene, !args.resume_dir.empty(), args.force, cli_output_words());
      make_output_dir(out_dir);
      options.checkpoint_path = dir.checkpoint;
      options.checkpoint_every = args.checkpoint_every;
      if (dir.resuming) options.resume_path = dir.checkpoint;
    } else {
      check_dump_target(scene, "", args.force);
    }
    if (args.resume_dir.empty()) {
      const std::string size = dump_size_warning(scene);
      if (!size.empty()) std::fprintf(stderr, "vibropiston: %s\n", size.c_str());
    }
    install_stop_handlers();
    if (!args.quiet) {
      options.progress = [&progress_shown](double fraction, double rate, double elapsed) {
        progress_shown = true;
        std::fputs(progress_line(fraction, rate, elapsed).c_str(), stderr);
        std::fflush(stderr);
      };
    }
    const RunOutput out = run_scene(scene, options);
    if (!args.quiet) std::fprintf(stderr, "\r%60s\r", "");
    progress_shown = false;
    std::cout << out.table << std::flush;
    if (!out_dir.empty()) write_run_output(out, out_dir);  // and removes the checkpoint: the run is complete
    return 0;
  } catch (const Interrupted& e) {
    return report_interrupted(e, scene, out_dir, progress_shown);
  } catch (...) {
    return report_failure(progress_shown);
  }
}

}  // namespace vp::cli
