// Scene keys: parsing, ranges, and one-line errors naming the key.
#include <catch2/catch.hpp>
#include <cstdio>
#include <functional>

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
