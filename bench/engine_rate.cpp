// The native side of bench/web_speed.sh: prints the default scene's collisions per second.
//   vibropiston_bench_engine_rate [EVENTS]
#include "bench/engine_rate.hpp"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  const double events = argc > 1 ? std::stod(argv[1]) : 2e6;
  std::printf("%.0f\n", vp::bench::default_scene_collision_rate(static_cast<std::uint64_t>(events)));
}
