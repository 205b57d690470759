// The live demos' tables: presets, sliders, pace and actions, as the viewer and the page read them.
#include <catch2/catch.hpp>
#include <set>

#include "core/measure/live_controls.hpp"
#include "errors.hpp"

using namespace vp;
using Catch::Matchers::Contains;
using vp::test::error_of;

TEST_CASE("presets reset the sliders and the wall, then apply their changes", "[live]") {
  SceneParams base;
  base.n = 100;
  base.seed = 9;
  base.alpha = 0.7;  // a slider moved: the preset puts it back
  base.v_wall = 12;
  const SceneParams heavy = live_preset("heavy", base);
  CHECK(heavy.mass_ratio == 150);
  CHECK(heavy.alpha == SceneParams{}.alpha);
  CHECK(heavy.v_wall == SceneParams{}.v_wall);
  CHECK(heavy.n == 100);  // size and seed are the base's
  CHECK(heavy.seed == 9);
  const SceneParams eq = live_preset("equilibrium", base);
  CHECK(eq.wall == WallKind::thermal);
  CHECK(eq.alpha == 1);
  CHECK(eq.alpha_p == 1);
  CHECK(eq.wall_temperature == 30);
  CHECK(live_preset("default", eq).wall == WallKind::sawtooth);
  for (const auto& name : live_preset_names()) {
    CHECK_NOTHROW(validate_scene(live_preset(name, base)));
    CHECK(live_preset_description(name).size() > 40);
  }
  CHECK_THAT(error_of([&] { live_preset("loud", base); }),
             Contains("preset 'loud' is not one of default, light, heavy, dense, equilibrium"));
}

TEST_CASE("sliders are scene keys, within the scene table's ranges", "[live]") {
  for (const LiveSlider& s : live_sliders()) {
    const SceneKey* key = find_scene_key(s.key);
    REQUIRE(key != nullptr);
    CHECK(key_type(*key) == KeyType::real);
    SceneParams lo, hi;
    lo.alpha = lo.alpha_p = hi.alpha = hi.alpha_p = 1;  // (v_W at a slider's end is fine elastic)
    set_scene_key(lo, s.key, std::to_string(s.min));
    set_scene_key(hi, s.key, std::to_string(s.max));
    CHECK_NOTHROW(validate_scene(lo));
    CHECK_NOTHROW(validate_scene(hi));
    CHECK(s.min < s.max);
  }
  SceneParams thermal;
  thermal.wall = WallKind::thermal;
  CHECK_FALSE(slider_applies(*find_live_slider("v_wall"), thermal));
  CHECK(slider_applies(*find_live_slider("mass_ratio"), thermal));
  CHECK(find_live_slider("n") == nullptr);
}

TEST_CASE("the pace is clamped to its range", "[live]") {
  CHECK(kLivePace.clamp(1e9) == kLivePace.max);
  CHECK(kLivePace.clamp(0) == kLivePace.min);
  CHECK(kLivePace.clamp(kLivePace.initial) == kLivePace.initial);
  CHECK(kLivePace.step > 1);
}

TEST_CASE("actions: unique keys, help and buttons from one table", "[live]") {
  std::set<std::string> keys, typed;
  for (const LiveAction& a : live_actions()) {
    CHECK(keys.insert(a.key).second);
    CHECK(*a.help != '\0');
    const std::string t = a.typed;
    if (t.rfind("Arrow", 0) == 0)  // a key's name (KeyboardEvent.key), not characters
      CHECK(typed.insert(t).second);
    else
      for (char c : t) CHECK(typed.insert(std::string(1, c)).second);  // one action per key
    CHECK(live_action(a.key) == &a);
  }
  CHECK(live_action("x") == nullptr);
  CHECK(live_button_label(*live_action("space"), false) == "Pause (space)");
  CHECK(live_button_label(*live_action("space"), true) == "Resume (space)");
  CHECK(key_label("plus") == "+");
  CHECK(key_label("right") == "Right");
  CHECK(live_help_lines().size() == live_actions().size() + 2);
  CHECK(live_key_names().size() == live_actions().size());
}
