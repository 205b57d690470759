#include "render/movie.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <thread>

#include "core/measure/density_profile.hpp"
#include "render/bounded_queue.hpp"
#include "render/column_view.hpp"
#include "render/gl_context.hpp"
#include "render/panel_layout.hpp"
#include "render/png_writer.hpp"

namespace vp::render {

namespace {

constexpr int kMinInfoWidth = 220;  // pixels: the readouts stay legible in narrow panels

struct PanelRun {
  SceneParams scene;
  BoundedQueue<Snapshot> snapshots{8};
  RunOutput output;
  std::exception_ptr error;
  std::thread thread;
  PanelHistory history;
  ColumnTop column_top;
};

}  // namespace

std::uint64_t movie_frames(const MovieOptions& o) {
  return static_cast<std::uint64_t>(std::llround(o.seconds * o.fps));
}

MovieResult render_movie(const std::vector<SceneParams>& scenes, const MovieOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t frames = movie_frames(o);
  if (frames == 0)
    throw InputError("--duration " + std::to_string(o.seconds) + " s at --fps " + std::to_string(o.fps) +
                     " makes no frame");
  const double frame_tau = o.tau_per_second / o.fps;
  const double frame_seconds = 1.0 / o.fps;

  // Writers first: an unwritable output fails before any simulation.
  std::unique_ptr<PngSequenceWriter> png;
  std::unique_ptr<VideoWriter> video;
  if (!o.video_path.empty()) {
    VideoOptions vo = o.video;
    vo.width = o.width;
    vo.height = o.height;
    vo.fps = o.fps;
    video = std::make_unique<VideoWriter>(o.video_path, vo);
  } else {
    png = std::make_unique<PngSequenceWriter>(o.frames_dir, o.png_threads);
  }

  std::vector<std::unique_ptr<PanelRun>> panels;
  for (const auto& s : scenes) {
    auto p = std::make_unique<PanelRun>();
    p->scene = s;
    panels.push_back(std::move(p));
  }
  for (auto& p : panels) {
    PanelRun* run = p.get();
    run->thread = std::thread([run, frames, frame_tau, &o] {
      try {
        RunOptions ro;
        ro.threads = o.threads;
        ro.frames = frames;
        ro.frame_tau = frame_tau;
        std::uint64_t k = 0;
        double frame_dt = 0, t_prev = 0, first_tau = 0;
        DensityProfile profile;  // averaged over the frames so far, as the live front ends draw it
        ro.on_frame = [&](const FrameView& v) {
          // measured time since the first frame: k frame intervals (the frames are uniform)
          if (k == 1) frame_dt = v.time - t_prev;
          t_prev = v.time;
          Snapshot snap = make_snapshot(v, static_cast<double>(k) * frame_dt);
          if (k == 0) {
            profile.restart(snap.piston_z);
            first_tau = snap.tau;
          }
          for (float z : snap.z) profile.add(z);
          profile.end_frame();
          profile.fill(snap, run->scene, snap.tau - first_tau);
          run->snapshots.push(std::move(snap));
          ++k;
        };
        run->output = run_scene(run->scene, ro);
      } catch (...) {
        run->error = std::current_exception();
      }
      run->snapshots.close();
    });
  }
  auto join_all = [&] {
    for (auto& p : panels) p->snapshots.close();
    for (auto& p : panels)
      if (p->thread.joinable()) p->thread.join();
  };

  MovieResult result;
  try {
    OffscreenContext context(o.width, o.height);
    SceneRenderer scene_renderer;
    OverlayOptions overlay_options = o.overlay;
    if (overlay_options.font_scale <= 0) overlay_options.font_scale = std::max(1.0, o.height / 720.0);
    Overlay overlay(o.width, o.height, overlay_options);
    const int n_panels = static_cast<int>(panels.size());
    std::vector<Snapshot> current(panels.size());
    Image image;
    for (std::uint64_t frame = 0; frame < frames; ++frame) {
      for (std::size_t k = 0; k < panels.size(); ++k) {
        auto snap = panels[k]->snapshots.pop();
        if (!snap) {
          join_all();
          for (auto& p : panels)
            if (p->error) std::rethrow_exception(p->error);
          throw RenderError("a panel's simulation ended before the movie's last frame");
        }
        current[k] = std::move(*snap);
      }
      clear_frame(o.width, o.height);
      std::vector<PanelOverlay> overlays;
      for (int k = 0; k < n_panels; ++k) {
        PanelRun& p = *panels[k];
        const Snapshot& s = current[k];
        p.history.add(s);
        const double column_top = p.column_top.update(s, false);  // (a movie only ever zooms out)
        const PanelLayout panel =
            panel_layout(o.width * k / n_panels, o.width * (k + 1) / n_panels, o.height, kMinInfoWidth, 0);
        PanelOverlay po;
        po.snapshot = &s;
        po.layout = scene_renderer.draw(s, panel.view, o.view, column_top, o.width, o.height);
        po.info = panel.info;
        po.history = &p.history;
        po.collisions_per_second = o.tau_per_second * s.scene.n / 2;
        po.rate_label = "collisions/s of movie";
        overlays.push_back(po);
      }
      overlay.draw(overlays, frame_seconds);
      image.width = o.width;
      image.height = o.height;
      context.read_rgb(image.rgb);
      if (video)
        video->push(image);
      else
        png->push(image);
      if (o.progress) {
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        o.progress(static_cast<double>(frame + 1) / frames, secs > 0 ? (frame + 1) / secs : 0);
      }
    }
    if (video)
      video->finish();
    else
      png->finish();
  } catch (...) {
    join_all();
    throw;
  }
  join_all();
  for (auto& p : panels) {
    if (p->error) std::rethrow_exception(p->error);
    result.runs.push_back(std::move(p->output));
  }
  result.frames = frames;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace vp::render
