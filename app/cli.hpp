// Subcommands of the vibropiston program.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/engine/scene.hpp"
#include "core/research/plan.hpp"

namespace vp::cli {

// The options every subcommand that runs a scene takes, registered in one place (cli_args.cpp).
struct SceneArgs {
  std::string scene_file;         // --scene FILE
  std::vector<std::string> sets;  // --set KEY=VALUE, in order
};
void add_scene_options(CLI::App* app, SceneArgs& args);
// --threads K, "HELP (default: all cores)"; --quiet, "No progress WHAT on stderr".
void add_threads_option(CLI::App* app, int& threads, const std::string& help);
void add_quiet_flag(CLI::App* app, bool& quiet, const std::string& what);

// `base`, then the scene file (if any), then each --set KEY=VALUE in order, validated;
// throws InputError naming the key.
SceneParams resolve_scene(const std::string& scene_file, const std::vector<std::string>& sets, SceneParams base);
inline SceneParams resolve_scene(const SceneArgs& args, SceneParams base) {
  return resolve_scene(args.scene_file, args.sets, std::move(base));
}

// The plan a sweep names: a file, or a bundled plan by its name (`sweep fig8_Teff`).
Plan load_plan_argument(const std::string& argument);
// The profile a sweep runs: the one asked for, or without --profile "quick", or a plan's only
// profile where it has no "quick" (a plan of one's own).
std::string sweep_profile(const Plan& plan, const std::string& asked, bool given);

struct FrameSize {
  int width = 0, height = 0;
};

// --size WxH, each side from `smallest` up to `largest` pixels; throws InputError.
FrameSize parse_size(const std::string& text, const FrameSize& smallest, int largest);

struct RunArgs {
  SceneArgs scene;
  std::string out_dir;
  int threads = 0;
  bool quiet = false;
  std::string resume_dir;
  bool force = false;
  double checkpoint_every = 300;
  std::string dump;                  // trajectory file (scene key dump)
  std::string dump_every;            // collisions per particle between its frames (scene key dump_every)
  std::vector<std::string> targets;  // KEY=ERROR each (scene key target, joined by commas)
};

void add_run(CLI::App& app, RunArgs& args);
int do_run(const RunArgs& args);  // exit code

struct SweepArgs {
  std::string plan_file;
  std::string profile = "quick";
  bool profile_given = false;
  std::string out_dir;
  int threads = 0;
  std::string shard;
  bool dry_run = false;
  bool quiet = false;
  double checkpoint_every = 300;
};

void add_sweep(CLI::App& app, SweepArgs& args);
int do_sweep(const SweepArgs& args);

struct AnalyzeArgs {
  std::vector<std::string> dirs;
  std::string out_dir;
  bool no_plots = false;
  bool quiet = false;
};

void add_analyze(CLI::App& app, AnalyzeArgs& args);
int do_analyze(const AnalyzeArgs& args);

struct RenderArgs {
  SceneArgs scene;
  std::string frames_dir, video_path;
  std::string size = "1280x720";
  int fps = 30;
  double seconds = 10;
  double tau_per_second = 50;
  std::string panels;
  std::string view = "auto";
  double zoom = 1;
  bool log_histogram = false;
  std::string out_dir;
  int threads = 0;
  int crf = 23;
  bool quiet = false;
  bool force = false;  // replace the frames in --frames, or the file --video names
};

void add_render(CLI::App& app, RenderArgs& args);
int do_render(const RenderArgs& args);

struct ViewArgs {
  SceneArgs scene;
  std::string size = "1280x720";
  std::string script;
  unsigned long long exit_after_frames = 0;
  double tau_per_second = 50;
  std::string layout_file;
  std::string readouts_log;
  std::string readouts_csv;
  bool validate = false;
  std::string lesson;                 // a lesson to play: a built-in one's number (1-based), or a file; "": none
  int lesson_step = 1;                // its first step (1-based)
  double lesson_autoplay = -1;        // seconds an answer shows before the next step (< 0: wait for the user)
  bool tau_per_second_given = false;  // (then a lesson step's suggested pace does not replace it)
};

void add_view(CLI::App& app, ViewArgs& args);

// `vibropiston lesson check FILE.json`: a lesson a teacher wrote, checked as the page and the
// viewer check it (one line naming the lesson, step and field; exit 2).
struct LessonArgs {
  std::string file;
};
void add_lesson(CLI::App& app, LessonArgs& args);
int do_lesson(const LessonArgs& args);
int do_view(const ViewArgs& args);

}  // namespace vp::cli
