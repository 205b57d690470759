// One timed run of a large elastic bulk box, for bench/large_ab.sh (compiled there against
// each revision's core/engine): N disks at packing fraction PHI, WARM collisions per particle,
// then MEASURE more timed. Prints the rate, the start-up, the memory per disk and the state
// hash, so that two builds are compared on the same trajectory.
//   large_ab N PHI WARM MEASURE
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bench/bulk_box.hpp"
#include "core/engine/engine.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s N PHI WARM MEASURE\n", argv[0]);
    return 2;
  }
  const double phi = std::atof(argv[2]), warm = std::atof(argv[3]), measure = std::atof(argv[4]);
  const vp::SceneParams s = vp::bulk_box_scene(std::atoi(argv[1]), phi);
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  vp::Engine e(s, 0, vp::EngineTuning{});
  const double start = std::chrono::duration<double>(clock::now() - t_start).count();
  e.advance_collisions_per_particle(warm);
  const vp::Counters c0 = e.counters();
  const auto t0 = clock::now();
  e.advance_collisions_per_particle(warm + measure);
  const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
  const vp::Counters c1 = e.counters();
  std::printf("%.6g %.3f %.1f %016llx\n", static_cast<double>(c1.pair - c0.pair) / seconds, start,
              static_cast<double>(e.memory_bytes()) / s.n, static_cast<unsigned long long>(e.state_hash()));
  return 0;
}
