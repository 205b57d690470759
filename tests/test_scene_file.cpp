// Scene files: flat TOML tables of the scene keys, with errors naming the file and the line.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <functional>

#include "core/measure/scene_file.hpp"
#include "errors.hpp"

using namespace vp;
using Catch::Matchers::Contains;
using vp::test::error_of;

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "scene_test_" + name + ".toml";
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("scene files: flat keys, errors with file and line", "[scene_file]") {
  SceneParams s;
  load_scene_file(s, write_temp("good", "alpha = 0.9\nn = 50\nwall = \"thermal\"\nwall_temperature = 2\n"));
  CHECK(s.alpha == 0.9);
  CHECK(s.n == 50);
  CHECK(s.wall == WallKind::thermal);
  CHECK_THAT(error_of([&] { load_scene_file(s, write_temp("bad", "alpha = = 3\n")); }), Contains("line 1"));
  CHECK_THAT(error_of([&] { load_scene_file(s, write_temp("unknown", "n = 3\nfoo = 2\n")); }), Contains("'foo'"));
  CHECK_THAT(error_of([&] { load_scene_file(s, write_temp("table", "[scene]\nn = 3\n")); }), Contains("flat"));
  CHECK_THAT(error_of([&] { load_scene_file(s, "does/not/exist.toml"); }), Contains("does/not/exist.toml"));
  // typed as the command line is: a number in quotes or a wall without them is refused (issue 41)
  CHECK_THAT(error_of([&] { load_scene_text(s, "alpha = 0.9\nn = \"420\"\n", "typed.toml"); }),
             Contains("scene file 'typed.toml' line 2: key 'n' takes a number, not the string \"420\""));
  CHECK_THAT(error_of([&] { load_scene_text(s, "wall = 3\n", "typed.toml"); }),
             Contains("key 'wall' takes a wall's name in quotes"));
  CHECK_THAT(error_of([&] { load_scene_text(s, "target = 0.5\n", "typed.toml"); }), Contains("takes a string"));
  CHECK_NOTHROW(load_scene_text(s, "target = \"piston.L=1%\"\nalpha = 1\n", "typed.toml"));
  for (const char* name : {"good", "bad", "unknown", "table"})
    std::remove(("scene_test_" + std::string(name) + ".toml").c_str());
}

TEST_CASE("scene files: values keep every digit, and a file and --set read the same", "[scene_file]") {
  SceneParams from_file, from_keys;
  load_scene_text(from_file, "alpha = 0.9123456789012345\nseed = 12345678901\nwall = \"periodic\"\nheight = 40\n",
                  "inline.toml");
  set_scene_key(from_keys, "alpha", "0.9123456789012345");
  set_scene_key(from_keys, "seed", "12345678901");
  set_scene_key(from_keys, "wall", "periodic");
  set_scene_key(from_keys, "height", "40");
  CHECK(scene_as_text(from_file) == scene_as_text(from_keys));
  CHECK(from_file.alpha == 0.9123456789012345);
  CHECK_THAT(error_of([&] { load_scene_text(from_file, "alpha = [1, 2]\n", "arr.toml"); }), Contains("arr.toml"));
}
