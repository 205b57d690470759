// Golden trajectories: fixed scenes and seeds, a fixed number of events, and the state hash
// the engine must reach, held as constants. Any change to the order or the round-off of the
// engine's arithmetic changes a hash. A commit that changes one of these constants must say
// why (a deliberate change of the trajectory, e.g. a new collision rule), never "to make the
// test pass"; a refactoring or a speed-up keeps them all. The values hold for IEEE doubles
// without fused multiply-add (-ffp-contract=off, as the build sets), at any optimisation
// level and with either build of the pair filter (AVX2 or generic: the same operations).
// Recorded at 8d8d61e (before issue 9's restructuring) and unchanged by it; recorded again
// once for issue 28: the random start's Maxwellian (Marsaglia's polar method instead of
// Box-Muller) and the thermal wall's draws now come from the engine's own sampler (+ - * /,
// sqrt and portable_log; core/engine/portable_math.hpp), and the rows of wide columns are
// sized with portable_cbrt, so that a seed gives the same trajectory natively and in the
// browser (whose C library's log, cos and pow differ in the last bits). Every start from a
// seed changed with it; the disks' memory order (issue 28 too) changed none of these hashes.
// Recorded again for issue 40: the 2D cells of wide, dilute columns have rows of equal counts
// (their heights follow the density, as the full-width rows' already did), which also lays
// out the random start of every scene under a piston (a tall, dilute start gets those cells
// until the gas has fallen): the three piston scenes' hashes changed, the bulk box's did not.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/engine/constants.hpp"
#include "core/engine/engine.hpp"

using namespace vp;

namespace {

struct Golden {
  const char* name;
  SceneParams scene;
  std::uint64_t events;
  std::uint64_t hash;  // Engine::state_hash() after `events` events of stream 0
};

SceneParams default_scene() {
  return SceneParams{};
}  // assets/scenes/default.toml

SceneParams bulk_box() {  // assets/scenes/bulk_phi0.1.toml
  SceneParams s;
  s.wall = WallKind::periodic;
  s.alpha = 1;
  s.n = 10000;
  s.width = s.height = std::sqrt(s.n * kPi / 4 / 0.1);
  return s;
}

SceneParams wide_column() {  // 20 default columns side by side: 2D cells under the piston
  SceneParams s;
  s.n = 20 * 420;
  s.width = 20 * 70;
  s.seed = 7;
  return s;
}

SceneParams thermal_wall() {  // assets/scenes/equilibrium.toml
  SceneParams s;
  s.n = 100;
  s.width = 50;
  s.wall = WallKind::thermal;
  s.wall_temperature = 100;
  s.alpha = 1;
  s.alpha_p = 1;
  s.mass_ratio = 10;
  s.seed = 3;
  return s;
}

std::string hex(std::uint64_t h) {
  char text[32];
  std::snprintf(text, sizeof text, "0x%016llxULL", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace

TEST_CASE("golden: each scene reaches its recorded state hash", "[golden]") {
  const Golden cases[] = {
      {"default", default_scene(), 300000, 0xb7703393e79b1405ULL},
      {"bulk box", bulk_box(), 300000, 0x3b5f7caca6e882daULL},
      {"wide column", wide_column(), 300000, 0xb78c8981b5a302edULL},
      {"thermal wall", thermal_wall(), 300000, 0x3f3804827a6806ffULL},
  };
  for (const auto& golden : cases) {
    Engine engine(golden.scene, 0);
    engine.advance_events(golden.events);
    engine.validate();
    INFO(golden.name << ": state hash " << hex(engine.state_hash()) << " after " << golden.events << " events");
    CHECK(engine.counters().events == golden.events);
    CHECK(engine.state_hash() == golden.hash);
  }
}
