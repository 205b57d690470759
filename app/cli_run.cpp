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
#include "core/measure/run.hpp"
#include "core/measure/xyz_dump.hpp"

namespace vp::cli {

namespace fs = std::filesystem;

void add_run(CLI::App& app, RunArgs& args) {
  auto* run = app.add_subcommand("run", "Headless statistics run of one scene; prints a table, writes files to --out");
  run->add_option("--scene", args.scene_file, "Scene file (flat TOML keys)");
  run->add_option("--set", args.sets, "Override a scene key: --set KEY=VALUE (repeatable)")->take_all();
  run->add_option("--out", args.out_dir, "Directory for summary.json, timeseries.csv, hist_ell.csv, profiles.csv");
  run->add_option("--threads", args.threads, "Worker threads for trajectories (default: all cores)")
      ->check(CLI::Range(0, 4096));
  run->add_flag("--quiet", args.quiet, "No progress line on stderr");
  run->add_option("--resume", args.resume_dir, "Continue the run whose checkpoint is in this directory");
  run->add_flag("--force", args.force, "Overwrite results or an unfinished run already in --out");
  run->add_option("--dump", args.dump,
                  "Trajectory file (extended XYZ) of trajectory 0's measurement; same as --set dump=FILE");
  run->add_option("--dump-every", args.dump_every,
                  "Collisions per particle between its frames (default: 100 frames); same as --set dump_every=TAU");
  run->add_option("--checkpoint-every", args.checkpoint_every, "Seconds between checkpoints (with --out)")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
}

namespace {

// --dump and --dump-every are the scene keys dump and dump_every, applied after --set.
std::vector<std::string> scene_sets(const RunArgs& args) {
  std::vector<std::string> sets = args.sets;
  if (!args.dump.empty()) sets.push_back("dump=" + args.dump);
  if (!args.dump_every.empty()) sets.push_back("dump_every=" + args.dump_every);
  return sets;
}

}  // namespace

int do_run(const RunArgs& args) {
  SceneParams scene;
  std::string out_dir = args.out_dir;
  std::string checkpoint;
  try {
    if (!args.resume_dir.empty()) {
      if (!out_dir.empty() && fs::absolute(out_dir) != fs::absolute(args.resume_dir))
        throw InputError("--resume DIR continues in DIR: drop --out or give the same directory");
      out_dir = args.resume_dir;
      checkpoint = (fs::path(out_dir) / "checkpoint.bin").string();
      if (holds_complete_summary(out_dir))
        throw InputError("--resume '" + out_dir + "': the run there is already complete");
      if (!fs::exists(checkpoint)) throw InputError("--resume '" + out_dir + "': no checkpoint.bin there");
      const SceneParams saved = checkpoint_scene(checkpoint);
      // --scene/--set may restate the scene; they must agree with the checkpoint
      const auto sets = scene_sets(args);
      scene = args.scene_file.empty() && sets.empty() ? saved : resolve_scene(args.scene_file, sets, SceneParams{});
      if (scene.dump.empty()) {  // a restated scene keeps the checkpoint's trajectory file
        scene.dump = saved.dump;
        scene.dump_every = saved.dump_every;
      }
      require_same_scene(saved, scene, checkpoint);
    } else {
      scene = resolve_scene(args.scene_file, scene_sets(args), SceneParams{});
      check_dump_target(scene, "", args.force);
      const std::string size = dump_size_warning(scene);
      if (!size.empty()) std::fprintf(stderr, "vibropiston: %s\n", size.c_str());
    }
    if (!out_dir.empty()) {
      check_output_dir(out_dir);
      if (args.resume_dir.empty()) {
        const bool results = holds_complete_summary(out_dir);
        const bool unfinished = fs::exists(fs::path(out_dir) / "checkpoint.bin");
        if ((results || unfinished) && !args.force)
          throw OutputError("--out '" + out_dir + "' already holds " +
                            (results ? std::string("results") : std::string("an unfinished run")) +
                            ": use --resume to continue it, --force to overwrite, or another --out");
        if (unfinished) fs::remove(fs::path(out_dir) / "checkpoint.bin");
        checkpoint = (fs::path(out_dir) / "checkpoint.bin").string();
      }
    }
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {  // InputError or OutputError: the user's to fix
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  }
  RunOptions options;
  options.threads = args.threads;
  options.stop = stop_flag();
  if (!out_dir.empty()) {
    try {
      make_output_dir(out_dir);
    } catch (const OutputError& e) {
      std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
      return 2;
    }
    options.checkpoint_path = checkpoint;
    options.checkpoint_every = args.checkpoint_every;
  }
  if (!args.resume_dir.empty()) options.resume_path = checkpoint;
  install_stop_handlers();
  bool progress_shown = false;
  if (!args.quiet) {
    options.progress = [&progress_shown](double fraction, double rate, double elapsed) {
      progress_shown = true;
      std::fputs(progress_line(fraction, rate, elapsed).c_str(), stderr);
      std::fflush(stderr);
    };
  }
  const char* nl = "";
  RunOutput out;
  try {
    out = run_scene(scene, options);
  } catch (const Interrupted& e) {
    nl = progress_shown ? "\n" : "";
    const char* name = e.signal == SIGTERM ? "SIGTERM" : "SIGINT";
    if (out_dir.empty()) {
      std::fprintf(stderr, "%svibropiston: interrupted by %s: no --out, nothing saved\n", nl, name);
    } else {
      const nlohmann::json j = interrupted_summary_json(scene, name, e.fraction, out_dir);
      try {
        write_file_atomic(out_dir + "/summary.json", j.dump(2) + "\n");
      } catch (const OutputError&) {
      }
      std::fprintf(
          stderr,
          "%svibropiston: interrupted by %s at %.1f%%: checkpoint in %s; continue with: vibropiston run --resume %s\n",
          nl, name, 100 * e.fraction, out_dir.c_str(), out_dir.c_str());
    }
    return 128 + e.signal;
  } catch (...) {
    return report_failure(progress_shown);
  }
  if (!args.quiet) std::fprintf(stderr, "\r%60s\r", "");
  std::cout << out.table << std::flush;
  if (!out_dir.empty()) {
    try {
      write_run_output(out, out_dir);  // and removes the checkpoint: the run is complete
    } catch (const OutputError& e) {
      std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
      return 2;
    }
  }
  return 0;
}

}  // namespace vp::cli
