// The offscreen renderer, without any display: pixels at known places, a golden image, PNG
// files, a video's frame count and duration read back, statistics equal to `run`'s, frames
// byte-identical on rerun, shader errors that name the file and line, and bad input.
#include <sys/wait.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/engine/engine.hpp"
#include "core/measure/atomic_file.hpp"
#include "process.hpp"
#include "render/gl_context.hpp"
#include "render/movie.hpp"
#include "render/overlay.hpp"
#include "render/panel_layout.hpp"
#include "render/png_writer.hpp"
#include "render/scene_renderer.hpp"
#include "render/shader.hpp"
#include "render/video_writer.hpp"

using namespace vp;
using namespace vp::render;
using Catch::Matchers::Contains;
using vp::test::Result;
using vp::test::vibropiston;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vibropiston_render_" + name);
  fs::remove_all(p);
  return p;
}

// A hand-made snapshot: three disks at known places, piston at z = 30, in a 40 d wide box.
Snapshot known_snapshot() {
  Snapshot s;
  s.scene.n = 3;
  s.scene.width = 40;
  s.scene.diameter = 4;
  s.scene.v_wall = 10;
  s.speed_unit = 10;  // v_W: the colour map's unit at the sawtooth
  s.scene.mass_ratio = 60;
  s.scene.wall = WallKind::sawtooth;
  s.unit_length = 100;
  s.piston_z = 30;
  s.x = {10, 20, 30};
  s.z = {5, 15, 25};
  s.speed = {0, 12.5, 25};  // bottom, middle and top of the colour map (speed_top = 2.5 v_W)
  s.L = s.sigma = s.ell3 = s.ell4 = s.T_P = s.T_L = std::nan("");
  s.hist_ell.assign(60, 0.0);
  return s;
}

std::array<int, 3> colour_map_rgb(double t) {
  const auto& m = speed_colour_map();
  const int k = static_cast<int>(std::lround(t * 255));
  return {static_cast<int>(std::lround(m[3 * k] * 255)), static_cast<int>(std::lround(m[3 * k + 1] * 255)),
          static_cast<int>(std::lround(m[3 * k + 2] * 255))};
}

// The frame drawn so far, read back.
Image read_frame(OffscreenContext& ctx, int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  ctx.read_rgb(img.rgb);
  return img;
}

Image draw_known(int w, int h, SceneLayout* layout = nullptr) {
  OffscreenContext ctx(w, h);
  SceneRenderer r;
  ViewOptions o;
  o.mode = ViewMode::closeup;
  const SceneLayout l = r.draw(known_snapshot(), PixelRect{0, 0, w, h}, o, 40, w, h);
  if (layout) *layout = l;
  return read_frame(ctx, w, h);
}

SceneParams small_scene() {
  SceneParams s;
  s.n = 60;
  s.width = 20;
  s.v_wall = 8;
  s.transient = 50;
  s.duration = 100;
  s.trajectories = 2;
  return s;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("pixels at known places: disk centres in their colours, background, piston row", "[render]") {
  SceneLayout layout;
  const Image img = draw_known(320, 480, &layout);
  REQUIRE(layout.closeup.shown);
  const ViewPlacement& v = layout.closeup;
  const Snapshot s = known_snapshot();
  for (int i = 0; i < 3; ++i) {
    const int px = v.to_px_x(s.x[i]), py = v.to_px_y(s.z[i]);
    const auto want = colour_map_rgb(s.speed[i] / 25.0);
    const auto* got = img.pixel(px, py);
    INFO("disk " << i << " at pixel " << px << "," << py);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(got[c] - want[c]) <= 3);
  }
  // inside the column, between the disks: the column's colour (0.12, 0.13, 0.16)
  const auto* empty = img.pixel(v.to_px_x(30), v.to_px_y(10));
  CHECK(std::abs(empty[0] - 31) <= 1);
  CHECK(std::abs(empty[1] - 33) <= 1);
  CHECK(std::abs(empty[2] - 41) <= 1);
  // the piston bar sits just above z = 30, and not below it
  const int x = v.to_px_x(5);
  const auto* piston = img.pixel(x, v.to_px_y(30) - 2);
  CHECK(piston[0] > 200);
  CHECK(piston[2] > 200);
  const auto* below = img.pixel(x, v.to_px_y(30) + 3);
  CHECK(below[0] < 60);
}

TEST_CASE("a small golden image, within a stated tolerance", "[render]") {
  // Tolerance: every channel within 8 of the golden image's, at all but 0.5% of the pixels
  // (rasteriser versions may move an anti-aliased edge by a level or two).
  const Image img = draw_known(120, 160);
  const std::string golden = VIBROPISTON_SOURCE_DIR "/tests/golden/known_snapshot_120x160.png";
  if (std::getenv("VIBROPISTON_UPDATE_GOLDEN")) write_png(golden, img);
  int channels = 0;
  const Image ref = read_png(golden, &channels);
  REQUIRE(ref.width == 120);
  REQUIRE(ref.height == 160);
  int off = 0, worst = 0;
  for (std::size_t k = 0; k < img.rgb.size(); k += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(img.rgb[k + c] - ref.rgb[k + c]));
    worst = std::max(worst, d);
    off += d > 8;
  }
  INFO("worst channel difference " << worst);
  CHECK(off <= 120 * 160 / 200);
}

TEST_CASE("PNG files: size and channels read back", "[render]") {
  const fs::path dir = fresh("png");
  fs::create_directories(dir);
  const Image img = draw_known(64, 48);
  write_png((dir / "a.png").string(), img);
  int channels = 0;
  const Image back = read_png((dir / "a.png").string(), &channels);
  CHECK(back.width == 64);
  CHECK(back.height == 48);
  CHECK(channels == 3);
  CHECK(back.rgb == img.rgb);
  CHECK_THROWS_AS(write_png("/proc/vibropiston/a.png", img), OutputError);
}

TEST_CASE("a video has exactly the frames and duration asked for", "[render]") {
  const fs::path dir = fresh("video");
  fs::create_directories(dir);
  MovieOptions o;
  o.width = 320;
  o.height = 240;
  o.fps = 12;
  o.seconds = 2;
  o.tau_per_second = 20;
  o.video_path = (dir / "movie.mp4").string();
  const MovieResult r = render_movie({small_scene()}, o);
  CHECK(r.frames == 24);
  const VideoInfo info = probe_video(o.video_path);
  CHECK(info.frames == 24);
  CHECK(info.duration == Approx(2.0).margin(1e-9));
  CHECK(info.width == 320);
  CHECK(info.height == 240);
  CHECK(info.codec == "h264");
  // nothing else left in the directory (the temporary file was renamed)
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
}

TEST_CASE("render statistics equal run statistics, and frames are byte-identical on rerun", "[render]") {
  const SceneParams s = small_scene();
  MovieOptions o;
  o.width = 320;
  o.height = 180;
  o.fps = 10;
  o.seconds = 2;
  o.tau_per_second = 40;  // the movie shows 80 of the 100 measured collisions per particle
  const fs::path a = fresh("frames_a"), b = fresh("frames_b");
  o.frames_dir = a.string();
  const MovieResult first = render_movie({s}, o);
  o.frames_dir = b.string();
  o.threads = 1;
  const MovieResult second = render_movie({s}, o);
  RunOptions ro;
  const RunOutput plain = run_scene(s, ro);
  auto strip = [](nlohmann::json j) {
    j.erase("perf");
    return j;
  };
  CHECK(strip(first.runs[0].summary) == strip(plain.summary));
  CHECK(strip(second.runs[0].summary) == strip(plain.summary));
  CHECK(first.runs[0].hist_ell_csv == plain.hist_ell_csv);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    ++frames;
    CHECK(bytes(e.path()) == bytes(b / e.path().filename()));
  }
  CHECK(frames == 20);
  CHECK(fs::exists(a / "frame_000019.png"));
}

TEST_CASE("render never replaces frames or a video silently: --force does", "[render][cli]") {
  const fs::path dir = fresh("replace");
  fs::create_directories(dir / "frames");
  for (int k = 0; k < 30; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    std::ofstream(dir / "frames" / name) << "an earlier movie's frame";
  }
  std::ofstream(dir / "frames" / "notes.txt") << "not a frame";
  const std::string quick = " --size 320x180 --fps 10 --duration 0.3 --set n=60 --set width=20 --quiet";
  Result r = vibropiston("render --frames " + (dir / "frames").string() + quick);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("already holds 30 frames of a movie: use --force"));
  CHECK(bytes(dir / "frames" / "frame_000029.png") == "an earlier movie's frame");  // untouched
  r = vibropiston("render --force --frames " + (dir / "frames").string() + quick);
  REQUIRE(r.code == 0);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "frames")) frames += e.path().extension() == ".png";
  CHECK(frames == 3);  // this movie's alone: no frame of the earlier one left in place
  CHECK(fs::exists(dir / "frames" / "notes.txt"));
  std::ofstream(dir / "m.mp4") << "an earlier video";
  r = vibropiston("render --video " + (dir / "m.mp4").string() + quick);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("exists: use --force to replace it"));
  CHECK(bytes(dir / "m.mp4") == "an earlier video");
}

namespace {

// One frame as a movie composes it: cleared, the scene, the overlay; read back. `po_out`, if
// given, receives the panel's overlay input (its views' layout).
Image compose(OffscreenContext& ctx, SceneRenderer& scenes, Overlay& overlay, const Snapshot& s, int w, int h,
              double column_top = 60, PanelOverlay* po_out = nullptr) {
  clear_frame(w, h);
  const PanelLayout panel = panel_layout(0, w, h, 300, 0);
  PanelHistory history;
  history.add(s);
  PanelOverlay po;
  po.snapshot = &s;
  po.layout = scenes.draw(s, panel.view, ViewOptions{}, column_top, w, h);
  po.info = panel.info;
  po.history = &history;
  overlay.draw({po}, 1.0 / 30);
  if (po_out) {
    *po_out = po;
    po_out->history = nullptr;  // (the history was this frame's)
  }
  return read_frame(ctx, w, h);
}

}  // namespace

// Issue 41: the overlay's windows are translucent, and each frame was drawn over the last one,
// so earlier frames' digits showed through. A frame drawn after another must be the frame
// drawn alone, pixel for pixel.
TEST_CASE("the overlay is redrawn clean: no pixel of the frame before", "[render]") {
  const int w = 960, h = 540;
  Snapshot first = known_snapshot(), second = known_snapshot();
  first.tau = 111.1;
  first.L = 27;
  first.sigma = 1.5;
  second.tau = 987.6;
  second.L = 24;
  second.sigma = 0.25;
  second.piston_z = 29;
  Image after_first, alone;
  {
    OffscreenContext ctx(w, h);
    SceneRenderer scenes;
    Overlay overlay(w, h, OverlayOptions{});
    compose(ctx, scenes, overlay, first, w, h);
    after_first = compose(ctx, scenes, overlay, second, w, h);
  }
  {
    OffscreenContext ctx(w, h);
    SceneRenderer scenes;
    Overlay overlay(w, h, OverlayOptions{});
    alone = compose(ctx, scenes, overlay, second, w, h);
  }
  REQUIRE(after_first.rgb.size() == alone.rgb.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < alone.rgb.size(); ++k) differing += after_first.rgb[k] != alone.rgb[k];
  CHECK(differing == 0);
}

// Issue 41: at 320x180 the overlay's text was cut after <ell^4> and the column's scale label lay
// over the close-up. At every size the text ends inside its panel (its font shrunk, the charts
// dropped where they cannot fit) and no label of a view lies over another view.
TEST_CASE("the overlay fits its panel and its labels keep off the other views", "[render]") {
  SceneParams scene;
  scene.v_wall = 4;  // (the dense preset: a column of true aspect and a close-up side by side)
  Engine engine(scene, 1);
  engine.advance_events(20000);
  Snapshot s = still_snapshot(engine);
  s.L = s.piston_z;
  s.sigma = 0.01 * s.piston_z;
  s.ell3 = 0.1;
  s.ell4 = 2.9;
  s.T_P = s.T_L = 1;
  for (const auto& [w, h] : {std::pair{320, 180}, std::pair{640, 360}, std::pair{1920, 1080}}) {
    INFO(w << "x" << h);
    OffscreenContext ctx(w, h);
    SceneRenderer scenes;
    OverlayOptions options;
    options.font_scale = std::max(1.0, h / 720.0);  // (as a movie sets it)
    Overlay overlay(w, h, options);
    PanelOverlay po;
    compose(ctx, scenes, overlay, s, w, h, s.piston_z * 1.2, &po);
    REQUIRE(overlay.layouts().size() == 1);
    const PanelOverlayLayout& placed = overlay.layouts()[0];
    CHECK(placed.text_bottom <= placed.panel_bottom);
    CHECK(placed.font_scale >= 0.6f);
    if (w >= 640) CHECK(placed.charts);
    CHECK(placed.labels.size() >= 2);  // the close-up's scale and the column's
    for (const auto& label : placed.labels) {
      // clear of the other view: the close-up's label of the column and its profile strip, the
      // column's of the close-up
      std::vector<PixelRect> others;
      if (label.in_closeup) {
        if (po.layout.column.shown) others = {po.layout.column.rect, po.layout.profile.rect};
      } else if (po.layout.closeup.shown) {
        others = {po.layout.closeup.rect};
      }
      const PixelRect& r = label.rect;
      INFO("label at " << r.x << "," << r.y << " " << r.w << "x" << r.h << (label.in_closeup ? " (close-up)" : ""));
      for (const PixelRect& v : others) {
        INFO("view at " << v.x << "," << v.y << " " << v.w << "x" << v.h);
        CHECK((r.x + r.w <= v.x || r.x >= v.x + v.w || r.y + r.h <= v.y || r.y >= v.y + v.h));
      }
    }
  }
}

TEST_CASE("a shader compile error names the file and the line", "[render]") {
  OffscreenContext ctx(16, 16);
  try {
    // (with the preamble every shader is given: its `#line 1` keeps the file's own numbers)
    compile_shader(GL_FRAGMENT_SHADER, "broken.frag",
                   std::string(kShaderPreamble) + "out vec4 c;\nvoid main() {\n c = oops; }\n");
    FAIL("compiled");
  } catch (const RenderError& e) {
    CHECK_THAT(std::string(e.what()), Contains("shaders/broken.frag:3:"));  // FILE:LINE:COLUMN
    CHECK_THAT(std::string(e.what()), Contains("oops"));                    // and Mesa's message
  }
}

TEST_CASE("render: bad input is one line, exit 2, no file left", "[render][cli]") {
  const fs::path dir = fresh("cli");
  fs::create_directories(dir);
  const std::string video = (dir / "m.mp4").string();
  const std::pair<std::string, std::string> cases[] = {
      {"render --video " + video + " --size 641x480", "even"},
      {"render --video " + video + " --size 64x", "--size"},
      {"render --video " + video + " --panels warp=1,2", "unknown panel key 'warp'"},
      {"render --video " + video + " --panels mass_ratio=30,-2", "mass_ratio"},
      {"render --video /proc/vibropiston/m.mp4", "--video"},
      {"render --frames /proc/vibropiston_frames", "--out"},
      {"render --video " + video + " --view sideways", "--view"},
      {"render", "--frames DIR or --video"},
      {"render --video " + video + " --set wall=periodic --set height=20", "render draws a piston"},
      {"render --video " + video + " --set dump=x.xyz", "key 'dump': render draws frames"},
  };
  for (const auto& [args, needle] : cases) {
    const Result r = vibropiston(args + " --quiet");
    INFO(args << " -> " << r.code << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains(needle));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK(fs::is_empty(dir));
}

namespace {

// A tall column (the research's kind: 10 widths high) with statistics, for the stretched view.
Snapshot tall_snapshot() {
  Snapshot s = known_snapshot();
  s.scene.width = 40;
  s.piston_z = 400;
  s.x = {10, 20, 30};
  s.z = {50, 200, 350};
  s.L = 380;
  s.sigma = 10;
  return s;
}

Image draw_tall(int w, int h, ViewMode mode, SceneLayout* layout) {
  OffscreenContext ctx(w, h);
  SceneRenderer r;
  ViewOptions o;
  o.mode = mode;
  *layout = r.draw(tall_snapshot(), PixelRect{0, 0, w, h}, o, 420, w, h);
  return read_frame(ctx, w, h);
}

}  // namespace

TEST_CASE("the stretched view: chosen for a tall column, dots, piston, mean and band in place", "[render]") {
  SceneLayout layout;
  const Image img = draw_tall(320, 480, ViewMode::automatic, &layout);
  CHECK(layout.mode == ViewMode::stretched);  // 420 high against 40 wide: more than 3 widths
  REQUIRE(layout.stretched.shown);
  CHECK_FALSE(layout.closeup.shown);
  const ViewPlacement& v = layout.stretched;
  CHECK(v.x1 - v.x0 == 40);  // the whole width across the view
  const Snapshot s = tall_snapshot();
  for (int i = 0; i < 3; ++i) {  // each dot in its speed's colour at its stretched place
    const auto* got = img.pixel(v.to_px_x(s.x[i]), v.to_px_y(s.z[i]));
    const auto want = colour_map_rgb(s.speed[i] / 25.0);
    INFO("disk " << i);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(got[c] - want[c]) <= 4);
  }
  const int x = v.to_px_x(35);  // right of the profile bars' reach at these heights
  const auto* piston = img.pixel(x, v.to_px_y(400) - 3);
  CHECK(piston[0] > 200);
  CHECK(img.pixel(x, v.to_px_y(400) + 30)[0] < 120);  // in the band, below the piston
  const auto* mean = img.pixel(x, v.to_px_y(380));
  CHECK(mean[0] > 180);  // the orange line of L
  CHECK(mean[2] < 150);
  const auto* band = img.pixel(x, v.to_px_y(375));
  const auto* gas = img.pixel(x, v.to_px_y(300));
  CHECK(band[0] > gas[0] + 10);  // L - sigma < z < L: shaded
  // a short column (under 3 widths) keeps the true-aspect views
  Snapshot short_column = known_snapshot();
  OffscreenContext ctx(64, 64);
  SceneRenderer r;
  CHECK(r.draw(short_column, PixelRect{0, 0, 64, 64}, ViewOptions{}, 40, 64, 64).mode == ViewMode::both);
}

TEST_CASE("a golden image of the stretched view, within the same tolerance", "[render]") {
  SceneLayout layout;
  const Image img = draw_tall(120, 160, ViewMode::stretched, &layout);
  const std::string golden = VIBROPISTON_SOURCE_DIR "/tests/golden/tall_stretched_120x160.png";
  if (std::getenv("VIBROPISTON_UPDATE_GOLDEN")) write_png(golden, img);
  int channels = 0;
  const Image ref = read_png(golden, &channels);
  REQUIRE(ref.width == 120);
  REQUIRE(ref.height == 160);
  int off = 0;
  for (std::size_t k = 0; k < img.rgb.size(); k += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(img.rgb[k + c] - ref.rgb[k + c]));
    off += d > 8;
  }
  CHECK(off <= 120 * 160 / 200);
}

TEST_CASE("view modes by name, and the order `v` goes through them", "[render]") {
  for (ViewMode m : kViewModes) CHECK(view_mode_named(view_mode_name(m), "--view") == m);
  CHECK_THROWS_WITH(view_mode_named("sideways", "--view"), Contains("--view 'sideways' is not one of auto"));
  ViewMode m = ViewMode::automatic;
  for (int k = 0; k < 5; ++k) m = next_view_mode(m);
  CHECK(m == ViewMode::automatic);
  CHECK(next_view_mode(ViewMode::automatic) == ViewMode::stretched);
}
