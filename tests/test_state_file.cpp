// State files (core/measure/state_file): exact to the bit, and bad files named.
#include <catch2/catch.hpp>

#include "core/measure/state_file.hpp"

using namespace vp;
using Catch::Matchers::Contains;

TEST_CASE("a state file gives the engine it was written from, to the bit", "[state_file]") {
  SceneParams scene;
  Engine written(scene, 0);
  written.advance_events(20000);
  const EngineStart start = engine_start(written, 0);
  const EngineStart read = parse_state_file(state_file_text(start), "test");
  REQUIRE(read.disks.size() == start.disks.size());
  for (std::size_t i = 0; i < start.disks.size(); ++i) {
    CHECK(read.disks[i].x == start.disks[i].x);
    CHECK(read.disks[i].vz == start.disks[i].vz);
  }
  CHECK(read.piston.z == start.piston.z);
  CHECK(read.piston.v == start.piston.v);
  CHECK(scene_as_text(read.scene) == scene_as_text(scene));
  // two engines from the same file follow the same trajectory
  Engine a(read.scene, read.disks, read.piston, read.stream), b(start.scene, start.disks, start.piston, start.stream);
  a.advance_events(30000);
  b.advance_events(30000);
  CHECK(a.state_hash() == b.state_hash());
  a.validate();
}

TEST_CASE("a bad state file is one message naming what is wrong", "[state_file]") {
  const std::string good = state_file_text(engine_start(Engine(SceneParams{}, 0), 0));
  CHECK_THROWS_WITH(parse_state_file("{", "f.json"), Contains("f.json: not a JSON object"));
  CHECK_THROWS_WITH(parse_state_file(R"({"format": "x"})", "f.json"), Contains("'format'"));
  std::string other = good;
  other.replace(other.find("\"n\":\"420\""), 9, "\"n\":\"421\"");
  CHECK_THROWS_WITH(parse_state_file(other, "f.json"), Contains("n = 421 disks"));
  std::string bad_number = good;
  const auto at = bad_number.find("\"disks\":[[\"") + 11;
  bad_number.replace(at, 1, "q");
  CHECK_THROWS_WITH(parse_state_file(bad_number, "f.json"), Contains("disk 0 x"));
  std::string bad_key = good;
  bad_key.replace(bad_key.find("\"alpha\":\""), 9, "\"alpha\":\"7");
  CHECK_THROWS_WITH(parse_state_file(bad_key, "f.json"), Contains("alpha"));
}
