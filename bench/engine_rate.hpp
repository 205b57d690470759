// One measure of the engine's speed for the native program and the browser alike (web/demo.cpp
// and bench/engine_rate.cpp): disk-disk collisions per second of the default scene, single
// thread, over `events` events after 2e5 events of its random start. bench/web_speed.sh runs
// both, alternately, and reports the ratio of their medians.
#pragma once

#include <chrono>
#include <cstdint>

#include "core/engine/engine.hpp"

namespace vp::bench {

inline double default_scene_collision_rate(std::uint64_t events) {
  Engine engine(SceneParams{}, 0);
  engine.advance_events(200000);  // past the start's clustering
  const std::uint64_t pairs_before = engine.counters().pair;
  const auto start = std::chrono::steady_clock::now();
  engine.advance_events(events);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return static_cast<double>(engine.counters().pair - pairs_before) / seconds;
}

}  // namespace vp::bench
