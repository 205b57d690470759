// The driver of bench/domains_callgrind.sh: a bulk box of N disks at packing fraction PHI, run
// from its start for a while, then one stretch of TAU collisions per disk in measured() alone
// (callgrind's --toggle-collect), sequentially under the time schedule (1 x 1) or region by
// region on one thread (KX x KZ domains). Prints the events measured and the state hash (the
// same for every cut).
//   vibropiston_domains_callgrind N PHI KX KZ TAU
#include <cstdio>
#include <cstdlib>

#include "bench/bulk_box.hpp"
#include "core/engine/engine.hpp"

using namespace vp;

__attribute__((noinline)) void measured(Engine& e, double time) {
  e.advance_to(time);
}

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s N PHI KX KZ TAU\n", argv[0]);
    return 2;
  }
  const SceneParams s = bulk_box_scene(std::atoi(argv[1]), std::atof(argv[2]));
  EngineTuning t;
  t.time_schedule = true;
  t.domains_x = std::atoi(argv[3]);
  t.domains_z = std::atoi(argv[4]);
  Engine e(s, 0, t);
  e.advance_to(0.5);  // away from the start
  const double pairs_per_time = static_cast<double>(e.counters().pair) / e.now();
  const std::uint64_t before = e.counters().events;
  measured(e, e.now() + std::atof(argv[5]) * s.n / 2 / pairs_per_time);
  std::printf("%d x %d: %llu events measured, state hash %016llx\n", t.domains_x, t.domains_z,
              static_cast<unsigned long long>(e.counters().events - before),
              static_cast<unsigned long long>(e.state_hash()));
  return 0;
}
