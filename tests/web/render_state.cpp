// The native half of the page's "same frame" test: a state file advanced EVENTS events and
// drawn as a still by the movie's renderer, in a view mode, to a PNG.
//   render_state FILE EVENTS WIDTH HEIGHT MODE OUT.png
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>

#include "core/measure/state_file.hpp"
#include "render/column_view.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/png_writer.hpp"
#include "render/scene_renderer.hpp"

int main(int argc, char** argv) {
  try {
    if (argc != 7) throw std::runtime_error("usage: render_state FILE EVENTS WIDTH HEIGHT MODE OUT.png");
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    const vp::EngineStart start = vp::parse_state_file(text.str(), argv[1]);
    vp::Engine engine(start.scene, start.disks, start.piston, start.stream);
    engine.advance_events(static_cast<std::uint64_t>(std::stod(argv[2])));
    const int w = std::stoi(argv[3]), h = std::stoi(argv[4]);
    vp::render::OffscreenContext context(w, h);
    vp::render::SceneRenderer renderer;
    vp::render::ViewOptions options;
    options.mode = vp::render::view_mode_named(argv[5], "MODE");
    const vp::Snapshot still = vp::still_snapshot(engine);
    vp::render::ColumnTop top;
    renderer.draw(still, {0, 0, w, h}, options, top.update(still, false), w, h);
    vp::render::Image image;
    image.width = w;
    image.height = h;
    context.read_rgb(image.rgb);
    vp::render::write_png(argv[6], image);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_state: %s\n", e.what());
    return 2;
  }
}
