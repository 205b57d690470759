#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/failure.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/atomic_file.hpp"

#ifdef VIBROPISTON_HAVE_RENDER
#include "render/movie.hpp"
#endif

namespace vp::cli {

namespace fs = std::filesystem;

void add_render(CLI::App& app, RenderArgs& args) {
  auto* render = app.add_subcommand("render", "Draw a movie of the piston's motion: PNG frames or MP4 (H.264)");
  add_scene_options(render, args.scene);
  auto* frames = render->add_option("--frames", args.frames_dir, "Write frame_000000.png, ... into this directory");
  auto* video = render->add_option("--video", args.video_path, "Write an MP4 (H.264) file");
  frames->excludes(video);
  video->excludes(frames);
  render->add_option("--size", args.size, "Frame size WxH")->capture_default_str();
  render->add_option("--fps", args.fps, "Frames per second")->check(CLI::Range(1, 240))->capture_default_str();
  render->add_option("--duration", args.seconds, "Movie length in seconds")
      ->check(CLI::Range(0.0, 36000.0))
      ->capture_default_str();
  render
      ->add_option("--tau-per-second", args.tau_per_second,
                   "Collisions per particle of simulated time per movie second")
      ->check(CLI::Range(1e-6, 1e9))
      ->capture_default_str();
  render->add_option("--panels", args.panels, "Scenes side by side: KEY=V1,V2,... (e.g. mass_ratio=30,75,150)");
  render
      ->add_option("--view", args.view,
                   "auto (stretched for a column taller than 3 widths, else both), stretched, column, closeup or both")
      ->capture_default_str();
  render->add_option("--zoom", args.zoom, "Close-up zoom (1: the column's full width)")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  render->add_flag("--log-histogram", args.log_histogram, "Histogram of ell on a log scale (down to 1e-4)");
  render->add_option("--out", args.out_dir, "Also write the run's statistics files here (per panel: DIR/KEY=V)");
  add_threads_option(render, args.threads, "Threads per panel for its trajectories");
  render->add_option("--crf", args.crf, "H.264 quality, lower is better")
      ->check(CLI::Range(0, 51))
      ->capture_default_str();
  add_quiet_flag(render, args.quiet, "bar");
  render->add_flag("--force", args.force, "Replace the frames already in --frames DIR, or the file --video names");
}

#ifndef VIBROPISTON_HAVE_RENDER
int do_render(const RenderArgs&) {
  return missing_from_build("renderer",
                            "install libosmesa6-dev libimgui-dev libpng-dev libavcodec-dev libavformat-dev "
                            "libswscale-dev and rebuild");
}
#else

namespace {

// The frames of an earlier movie in `dir`: they would mix with this one's (a shorter movie
// leaves the rest in place), so they are refused unless forced, and then removed once every
// other check has passed.
std::vector<fs::path> earlier_frames(const std::string& dir, bool force) {
  std::error_code ec;
  std::vector<fs::path> frames;
  if (fs::is_directory(dir, ec))
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") frames.push_back(entry.path());
    }
  if (!frames.empty() && !force)
    throw OutputError("--frames '" + dir + "' already holds " + std::to_string(frames.size()) +
                      " frames of a movie: use --force to replace them, or another directory");
  return frames;
}

// Frame sizes for the H.264 encoder, which needs even sides (YUV 4:2:0).
void parse_video_size(const std::string& text, int& w, int& h) {
  const FrameSize size = parse_size(text, {16, 16}, 8192);
  w = size.width;
  h = size.height;
  if (w % 2 || h % 2) throw InputError("--size '" + text + "': width and height must be even (H.264 and YUV 4:2:0)");
}

}  // namespace

int do_render(const RenderArgs& args) {
  std::vector<SceneParams> scenes;
  std::vector<std::string> panel_names;
  render::MovieOptions o;
  std::vector<fs::path> stale_frames;  // an earlier movie's, replaced with --force
  try {
    if (args.frames_dir.empty() && args.video_path.empty())
      throw InputError("render needs --frames DIR or --video FILE.mp4");
    parse_video_size(args.size, o.width, o.height);
    o.fps = args.fps;
    o.seconds = args.seconds;
    o.tau_per_second = args.tau_per_second;
    o.threads = args.threads;
    o.video.crf = args.crf;
    o.overlay.log_histogram = args.log_histogram;
    o.view.closeup_zoom = args.zoom;
    o.view.mode = render::view_mode_named(args.view, "--view");
    if (render::movie_frames(o) == 0) throw InputError("--duration: the movie must have at least one frame");
    // A movie's defaults: one trajectory, measured for as long as the movie shows (a scene
    // file or --set may say otherwise; `run` with the same resolved keys gives the same statistics).
    SceneParams base;
    base.trajectories = 1;
    base.duration = std::max(1.0, args.seconds * args.tau_per_second);
    base = resolve_scene(args.scene, base);
    if (!base.has_piston())
      throw InputError("key 'wall' = periodic: render draws a piston scene (sawtooth or thermal)");
    if (!base.dump.empty())
      throw InputError("key 'dump': render draws frames; trajectory files are written by run and sweep");
    if (args.panels.empty()) {
      scenes.push_back(base);
      panel_names.push_back("");
    } else {
      const auto eq = args.panels.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("--panels '" + args.panels + "': expected KEY=V1,V2,...");
      const std::string key = args.panels.substr(0, eq);
      if (!find_scene_key(key))
        throw InputError("--panels: unknown panel key '" + key + "' (a scene key, e.g. mass_ratio)");
      std::string rest = args.panels.substr(eq + 1);
      std::size_t start = 0;
      while (start <= rest.size()) {
        const std::size_t comma = rest.find(',', start);
        const std::string value = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (value.empty()) throw InputError("--panels '" + args.panels + "': empty value");
        SceneParams s = base;
        set_scene_key(s, key, value);
        validate_scene(s);
        scenes.push_back(s);
        panel_names.push_back(key + "=" + value);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      if (scenes.size() > 8) throw InputError("--panels: at most 8 panels");
    }
    if (!args.frames_dir.empty()) {
      check_output_dir(args.frames_dir);
      stale_frames = earlier_frames(args.frames_dir, args.force);
      o.frames_dir = args.frames_dir;
      o.png_threads = 2;  // compression overlaps drawing
    } else {
      const fs::path parent = fs::absolute(args.video_path).parent_path();
      if (!fs::is_directory(parent))
        throw OutputError("--video '" + args.video_path + "': no directory " + parent.string());
      check_output_dir(parent.string());
      if (fs::exists(args.video_path) && !args.force)
        throw OutputError("--video '" + args.video_path + "' exists: use --force to replace it, or another name");
      o.video_path = args.video_path;
    }
    if (!args.out_dir.empty()) check_output_dir(args.out_dir);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  }
  static bool progress_shown = false;  // errors after a progress line start on a new line
  if (!args.quiet) {
    o.progress = [frames = render::movie_frames(o)](double fraction, double fps) {
      progress_shown = true;
      constexpr int kBar = 24;
      std::string bar(static_cast<std::size_t>(std::lround(fraction * kBar)), '#');
      bar.resize(kBar, '-');
      const double left = fps > 0 ? (1 - fraction) * frames / fps : 0;
      std::fprintf(stderr, "\r[%s] %5.1f%%  %.1f frames/s, %.0f s left   ", bar.c_str(), 100 * fraction, fps, left);
      std::fflush(stderr);
    };
  }
  std::error_code removed;
  for (const auto& f : stale_frames) fs::remove(f, removed);
  render::MovieResult result;
  try {
    result = render::render_movie(scenes, o);
  } catch (...) {
    return report_failure(progress_shown);
  }
  if (!args.quiet) std::fprintf(stderr, "\r%80s\r", "");
  std::cout << "render: " << result.frames << " frames (" << scenes.size() << " panel" << (scenes.size() > 1 ? "s" : "")
            << ") in " << result.wall_seconds << " s, " << result.frames / result.wall_seconds << " frames/s -> "
            << (o.video_path.empty() ? o.frames_dir : o.video_path) << "\n";
  for (std::size_t k = 0; k < result.runs.size(); ++k) {
    if (!panel_names[k].empty()) std::cout << "== panel " << panel_names[k] << "\n";
    std::cout << result.runs[k].table;
  }
  if (!args.out_dir.empty()) {
    try {
      for (std::size_t k = 0; k < result.runs.size(); ++k)
        write_run_output(result.runs[k], panel_names[k].empty() ? args.out_dir : args.out_dir + "/" + panel_names[k]);
    } catch (const OutputError& e) {
      std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
      return 2;
    }
  }
  return 0;
}
#endif

}  // namespace vp::cli
