// Scene keys: parsing, ranges, and one-line errors naming the key.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "core/engine/scene.hpp"
#include "errors.hpp"

using namespace vp;
using Catch::Matchers::Contains;
using vp::test::error_of;

TEST_CASE("defaults are the research's default scene and valid", "[scene]") {
  SceneParams s;
  CHECK(s.n == 420);
  CHECK(s.width == 70);
  CHECK(s.mass_ratio == 60);
  CHECK(s.wall == WallKind::sawtooth);
  CHECK_NOTHROW(validate_scene(s));
  CHECK(scene_as_text(s).size() == scene_keys().size());
}

TEST_CASE("set_scene_key parses every key", "[scene]") {
  SceneParams s;
  set_scene_key(s, "alpha", "0.9");
  set_scene_key(s, "wall", "thermal");
  set_scene_key(s, "n", "12");
  set_scene_key(s, "seed", "77");
  CHECK(s.alpha == 0.9);
  CHECK(s.wall == WallKind::thermal);
  CHECK(s.n == 12);
  CHECK(s.seed == 77);
  for (const auto& [key, text] : scene_as_text(SceneParams{})) CHECK_NOTHROW(set_scene_key(s, key, text));
}

TEST_CASE("bad values name the key and the allowed range", "[scene]") {
  SceneParams s;
  CHECK_THAT(error_of([&] { set_scene_key(s, "nope", "1"); }), Contains("unknown key 'nope'"));
  CHECK_THAT(error_of([&] { set_scene_key(s, "alpha", "abc"); }), Contains("'alpha'"));
  CHECK_THAT(error_of([&] { set_scene_key(s, "alpha", "nan"); }), Contains("'alpha'"));
  CHECK_THAT(error_of([&] { set_scene_key(s, "n", "1e99"); }), Contains("'n'"));
  CHECK_THAT(error_of([&] { set_scene_key(s, "n", "99999999999999999999"); }), Contains("'n'"));
  CHECK_THAT(error_of([&] { set_scene_key(s, "wall", "rubber"); }), Contains("'wall'"));
  auto invalid = [](const char* key, const char* value) {
    SceneParams t;
    set_scene_key(t, key, value);
    return error_of([&] { validate_scene(t); });
  };
  CHECK_THAT(invalid("alpha", "0"), Contains("'alpha'") && Contains("(0, 1]"));
  CHECK_THAT(invalid("alpha", "1.5"), Contains("'alpha'"));
  CHECK_THAT(invalid("alpha_p", "-1"), Contains("'alpha_p'"));
  CHECK_THAT(invalid("mass", "-1"), Contains("'mass'") && Contains("> 0"));
  CHECK_THAT(invalid("mass_ratio", "0"), Contains("'mass_ratio'"));
  CHECK_THAT(invalid("gravity", "0"), Contains("'gravity'"));
  CHECK_THAT(invalid("gravity", "-2"), Contains("'gravity'"));
  CHECK_THAT(invalid("width", "2"), Contains("'width'"));
  CHECK_THAT(invalid("diameter", "0"), Contains("'diameter'"));
  CHECK_THAT(invalid("duration", "0"), Contains("'duration'"));
  CHECK_THAT(invalid("layer", "0"), Contains("'layer'"));
  CHECK_THAT(invalid("tc", "-1"), Contains("'tc'"));
  CHECK_THAT(invalid("v_wall", "-1"), Contains("'v_wall'"));
  SceneParams box;
  box.wall = WallKind::periodic;
  box.height = 1;
  CHECK_THAT(error_of([&] { validate_scene(box); }), Contains("'height'"));
  box.height = 10;
  box.width = 10;
  box.n = 1000;  // packing fraction 7.9: cannot fit
  CHECK_THAT(error_of([&] { validate_scene(box); }), Contains("cannot fit"));
}

TEST_CASE("the scene table drives parsing, printing and checking", "[scene]") {
  SceneParams s;
  for (const SceneKey& key : scene_key_table()) {
    // every key reads back what it printed, and is found by its name
    CHECK(find_scene_key(key.name) == &key);
    CHECK_NOTHROW(set_scene_key(s, key.name, scene_value_text(SceneParams{}, key)));
    CHECK(scene_value_text(s, key) == scene_value_text(SceneParams{}, key));
    CHECK(*key.meaning != '\0');
  }
  CHECK(scene_keys().size() == scene_key_table().size());
  CHECK(range_text(*find_scene_key("alpha")) == "(0, 1]");
  CHECK(range_text(*find_scene_key("mass_ratio")) == "(0, 1e12]");
  CHECK(range_text(*find_scene_key("tc")) == ">= 0 (0 turns the TC model off)");
  CHECK(key_type(*find_scene_key("n")) == KeyType::integer);
  CHECK(key_type(*find_scene_key("seed")) == KeyType::integer);
  CHECK(key_type(*find_scene_key("alpha")) == KeyType::real);
  CHECK(key_type(*find_scene_key("wall")) == KeyType::wall);
  CHECK(key_type(*find_scene_key("dump")) == KeyType::text);
  CHECK(find_scene_key("nope") == nullptr);
}

TEST_CASE("ranges the engine needs are checked before a run", "[scene]") {
  auto invalid = [](const char* key, const char* value) {
    SceneParams t;
    set_scene_key(t, key, value);
    return error_of([&] { validate_scene(t); });
  };
  CHECK_THAT(invalid("width", "1e308"), Contains("'width'") && Contains("<= 1e7 diameters"));
  CHECK_THAT(invalid("v_wall", "0"), Contains("'v_wall' = 0: a floor at rest gives an inelastic gas no energy"));
  SceneParams closed;  // elastic: a floor at rest is a closed box, not a collapse
  set_scene_key(closed, "v_wall", "0");
  set_scene_key(closed, "alpha", "1");
  set_scene_key(closed, "alpha_p", "1");
  CHECK_NOTHROW(validate_scene(closed));
  SceneParams box;
  box.wall = WallKind::periodic;
  box.height = 1e5;
  box.width = 1e5;
  CHECK_THAT(error_of([&] { validate_scene(box); }), Contains("area"));
  // a key of another wall: accepted, but said to be ignored
  SceneParams column;
  CHECK(scene_warnings(column).empty());
  set_scene_key(column, "height", "5");
  set_scene_key(column, "wall_temperature", "3");
  const auto warnings = scene_warnings(column);
  REQUIRE(warnings.size() == 2);
  CHECK_THAT(warnings[0], Contains("'wall_temperature' = 3 is ignored with wall = sawtooth (used only by thermal)"));
  CHECK_THAT(warnings[1], Contains("'height' = 5 is ignored with wall = sawtooth (used only by periodic)"));
  set_scene_key(column, "wall", "periodic");
  set_scene_key(column, "width", "20");
  set_scene_key(column, "n", "20");
  CHECK_NOTHROW(validate_scene(column));
  CHECK(scene_warnings(column).size() == 1);  // (wall_temperature; height is the box's)
}

TEST_CASE("the key table of docs/USAGE.md is the scene table's", "[scene]") {
  std::ifstream file(std::string(VIBROPISTON_SOURCE_DIR) + "/docs/USAGE.md");
  REQUIRE(file);
  std::stringstream text;
  text << file.rdbuf();
  const std::string readme = text.str();
  const std::string begin =
      "<!-- scene keys: begin (made from core/engine/scene.cpp's table; tests/test_scene.cpp) -->\n";
  const std::string end = "<!-- scene keys: end -->";
  const auto a = readme.find(begin), b = readme.find(end);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  const std::string shown = readme.substr(a + begin.size(), b - a - begin.size());
  if (shown != scene_keys_markdown()) {
    std::ofstream("USAGE.scene_keys.md") << scene_keys_markdown();
    FAIL(
        "docs/USAGE.md's key table differs from the scene table: the table to paste between its markers is in "
        "USAGE.scene_keys.md (the test's working directory)");
  }
}
