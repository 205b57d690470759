#include <cstdio>
#include <iostream>

#include "app/cli.hpp"
#include "core/atomic_file.hpp"
#include "core/engine.hpp"
#include "core/run.hpp"
#include "core/scene.hpp"

namespace vp::cli {

void add_run(CLI::App& app, RunArgs& args) {
  auto* run = app.add_subcommand("run", "Headless statistics run of one scene; prints a table, writes files to --out");
  run->add_option("--scene", args.scene_file, "Scene file (flat TOML keys)");
  run->add_option("--set", args.sets, "Override a scene key: --set KEY=VALUE (repeatable)")->take_all();
  run->add_option("--out", args.out_dir, "Directory for summary.json, timeseries.csv, hist_ell.csv, profiles.csv");
  run->add_option("--threads", args.threads, "Worker threads for trajectories (default: all cores)")
      ->check(CLI::Range(0, 4096));
  run->add_flag("--quiet", args.quiet, "No progress line on stderr");
}

namespace {

SceneParams resolve_scene(const RunArgs& args) {
  SceneParams scene;
  if (!args.scene_file.empty()) load_scene_file(scene, args.scene_file);
  for (const auto& kv : args.sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set '" + kv + "': expected KEY=VALUE");
    set_scene_key(scene, kv.substr(0, eq), kv.substr(eq + 1));
  }
  validate_scene(scene);
  return scene;
}

}  // namespace

int do_run(const RunArgs& args) {
  SceneParams scene;
  try {
    scene = resolve_scene(args);
    if (!args.out_dir.empty()) check_output_dir(args.out_dir);
  } catch (const std::runtime_error& e) {  // InputError or OutputError: the user's to fix
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  }
  RunOptions options;
  options.threads = args.threads;
  if (!args.quiet) {
    options.progress = [](double fraction, double rate, double elapsed) {
      const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
      std::fprintf(stderr, "\r  %5.1f%% done, %.3g M collisions/s, %.0f s left   ", 100 * fraction, rate / 1e6, left);
      std::fflush(stderr);
    };
  }
  RunOutput out;
  try {
    out = run_scene(scene, options);
  } catch (const InputError& e) {
    std::fprintf(stderr, "\nvibropiston: error: %s\n", e.what());
    return 2;
  } catch (const EngineError& e) {
    std::fprintf(stderr, "\nvibropiston: engine error: %s\n", e.what());
    return 3;
  }
  if (!args.quiet) std::fprintf(stderr, "\r%60s\r", "");
  std::cout << out.table << std::flush;
  if (!args.out_dir.empty()) {
    try {
      write_run_output(out, args.out_dir);
    } catch (const OutputError& e) {
      std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
      return 2;
    }
  }
  return 0;
}

}  // namespace vp::cli
