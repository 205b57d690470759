// A movie of one or several scenes side by side: each panel's engine runs its statistics run
// (core's run_scene) and hands a snapshot at every frame time to the drawing thread, which
// draws the panels in step, adds the overlay and passes the frame to the PNG or video writer.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/engine/scene.hpp"
#include "core/measure/run.hpp"
#include "render/overlay.hpp"
#include "render/scene_renderer.hpp"
#include "render/video_writer.hpp"

namespace vp::render {

struct MovieOptions {
  int width = 1280, height = 720;
  int fps = 30;
  double seconds = 10;          // movie length
  double tau_per_second = 100;  // collisions per particle of simulated time per movie second
  std::string frames_dir;       // PNG sequence, or
  std::string video_path;       // MP4/H.264
  int png_threads = 1;
  VideoOptions video;
  ViewOptions view;
  OverlayOptions overlay;
  int threads = 0;  // per panel, for its trajectories (0: all cores)
  std::function<void(double fraction, double frames_per_second)> progress;
};

struct MovieResult {
  std::vector<RunOutput> runs;  // one per panel: the same statistics `run` gives
  std::uint64_t frames = 0;
  double wall_seconds = 0;
};

std::uint64_t movie_frames(const MovieOptions& options);

// Throws InputError, OutputError, EngineError or RenderError.
MovieResult render_movie(const std::vector<SceneParams>& panels, const MovieOptions& options);

}  // namespace vp::render
