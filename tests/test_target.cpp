// The scene key `target`: KEY=ERROR items, absolute or relative, and one-line errors for the
// rest.
#include <catch2/catch.hpp>

#include "core/engine/scene.hpp"
#include "core/engine/target.hpp"

using namespace vp;
using Catch::Matchers::Contains;

TEST_CASE("target: items, absolute and relative, and their canonical text", "[target]") {
  const auto t = parse_targets(" piston.ell3=0.02 ,scaled.L_star = 0.1% ");
  REQUIRE(t.size() == 2);
  CHECK(t[0].key == "piston.ell3");
  CHECK(t[0].error == 0.02);
  CHECK_FALSE(t[0].relative);
  CHECK(t[1].key == "scaled.L_star");
  CHECK(t[1].error == Approx(0.001).epsilon(1e-15));
  CHECK(t[1].relative);
  CHECK(targets_text(t) == "piston.ell3=0.02, scaled.L_star=0.1%");
  CHECK(parse_targets("").empty());
  CHECK(parse_targets("  ").empty());
}

TEST_CASE("target: bad items name the key, the item and the rule", "[target]") {
  for (const char* bad : {"piston.L", "=0.1", "piston.L=0", "piston.L=-1", "piston.L=abc", "piston.L=100%",
                          "piston.L=inf", "piston.L=0.1,", "piston.L=0.1, piston.L=0.2", "piston.L=1e999"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_targets(bad), Contains("key 'target'") && Contains("allowed: KEY=ERROR"));
  }
}

TEST_CASE("target: the scene checks the syntax and what goes with it", "[target][scene]") {
  SceneParams s;
  set_scene_key(s, "target", "piston.L=0.5%");
  CHECK(s.has_target());
  CHECK_NOTHROW(validate_scene(s));
  SceneParams bad = s;
  bad.target = "piston.L=0.5%%";
  CHECK_THROWS_WITH(validate_scene(bad), Contains("key 'target'"));
  bad = s;
  bad.dump = "t.xyz";
  CHECK_THROWS_WITH(validate_scene(bad), Contains("'target', 'dump'"));
  bad = s;
  bad.pilot = 2 * bad.max_duration;
  CHECK_THROWS_WITH(validate_scene(bad), Contains("key 'pilot'"));
  // a duration beside a target is ignored, and said so; pilot keys without one too
  s.duration = 123;
  REQUIRE(scene_warnings(s).size() == 1);
  CHECK_THAT(scene_warnings(s)[0], Contains("'duration'") && Contains("ignored with a target"));
  SceneParams plain;
  plain.pilot = 10;
  REQUIRE(scene_warnings(plain).size() == 1);
  CHECK_THAT(scene_warnings(plain)[0], Contains("'pilot'") && Contains("without a target"));
}
