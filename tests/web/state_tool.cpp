// The native half of the page's bit-for-bit test:
//   state_tool write FILE EVENTS [KEY=VALUE ...]  a random start of the scene run EVENTS events,
//                                                 its bodies written as a state file
//   state_tool hash FILE EVENTS                   the state hash after EVENTS events from FILE
//   state_tool seed - EVENTS [KEY=VALUE ...]       the state hash after EVENTS events from the
//                                                 scene's random start (its seed), as the page's
//                                                 seed_hash hook computes it
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>

#include "core/engine/engine.hpp"
#include "core/measure/state_file.hpp"

int main(int argc, char** argv) {
  try {
    if (argc < 4) throw std::runtime_error("usage: state_tool write|hash|seed FILE EVENTS [KEY=VALUE ...]");
    const std::string mode = argv[1], path = argv[2];
    const auto events = static_cast<std::uint64_t>(std::stod(argv[3]));
    vp::SceneParams scene;
    for (int k = 4; k < argc; ++k) vp::set_scene_assignment(scene, argv[k]);
    if (mode == "seed") {
      vp::Engine engine(scene, 0);
      engine.advance_events(events);
      std::printf("%016llx\n", static_cast<unsigned long long>(engine.state_hash()));
      return 0;
    }
    if (mode == "write") {
      vp::Engine engine(scene, 0);
      engine.advance_events(events);
      std::ofstream(path) << vp::state_file_text(vp::engine_start(engine, 0));
      return 0;
    }
    if (mode == "hash") {
      std::ifstream in(path);
      std::stringstream text;
      text << in.rdbuf();
      const vp::EngineStart start = vp::parse_state_file(text.str(), path);
      vp::Engine engine(start.scene, start.disks, start.piston, start.stream);
      engine.advance_events(events);
      std::printf("%016llx\n", static_cast<unsigned long long>(engine.state_hash()));
      return 0;
    }
    throw std::runtime_error("mode '" + mode + "' is not write, hash or seed");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "state_tool: %s\n", e.what());
    return 2;
  }
}
