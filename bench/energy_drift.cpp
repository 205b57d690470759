// Numerical error of the elastic closed box (alpha = alpha_P = 1, wall at rest): relative drift
// of the total energy against the number of collisions, with the clock rebased (the default)
// and with one clock for the whole run, side by side in one process (two threads). Also the
// long-run check: validate() (no overlap beyond 1e-9 d, every disk between wall and piston)
// at every report, and the clock's largest value within an epoch.
//
//   build/bench/vibropiston_bench_energy_drift [--collisions 1e8] [--n 420] [--out bench/results/energy_drift.csv]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "core/engine/engine.hpp"

using namespace vp;

namespace {

struct Point {
  double collisions, drift, max_local_time, time;
  bool valid;
};

std::vector<Point> run(const SceneParams& s, bool rebase, double collisions) {
  EngineTuning tuning;
  tuning.never_rebase = !rebase;
  Engine e(s, 0, tuning);
  const double e0 = e.total_energy();
  std::vector<Point> points;
  double next = 1e5, max_local = 0;
  while (static_cast<double>(e.counters().pair) < collisions) {
    e.advance_events(10000);
    max_local = std::max(max_local, e.now());
    if (static_cast<double>(e.counters().pair) >= next) {
      bool valid = true;
      try {
        e.validate();
      } catch (const EngineError& err) {
        valid = false;
        std::fprintf(stderr, "%s: %s\n", rebase ? "rebased" : "one clock", err.what());
      }
      points.push_back({static_cast<double>(e.counters().pair), e.total_energy() / e0 - 1, max_local,
                        e.time_offset() + e.now(), valid});
      next *= std::pow(10.0, 0.25);
    }
  }
  return points;
}

}  // namespace

int main(int argc, char** argv) {
  double collisions = 1e8;
  int n = 420;
  std::string out = "bench/results/energy_drift.csv";
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--collisions") && k + 1 < argc)
      collisions = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--n") && k + 1 < argc)
      n = std::atoi(argv[++k]);
    else if (!std::strcmp(argv[k], "--out") && k + 1 < argc)
      out = argv[++k];
    else {
      std::fprintf(stderr, "usage: %s [--collisions C] [--n N] [--out FILE.csv]\n", argv[0]);
      return 2;
    }
  }
  SceneParams s;
  s.n = n;
  s.width = n / 6.0;
  s.alpha = s.alpha_p = 1;
  s.v_wall = 0;
  std::vector<Point> with, without;
  std::thread a([&] { with = run(s, true, collisions); });
  std::thread b([&] { without = run(s, false, collisions); });
  a.join();
  b.join();
  std::ofstream csv(out);
  csv << "clock,collisions,relative_energy_drift,max_local_time,time,valid\n";
  for (const auto* series : {&with, &without})
    for (const auto& p : *series)
      csv << (series == &with ? "rebased" : "one_clock") << ',' << p.collisions << ',' << p.drift << ','
          << p.max_local_time << ',' << p.time << ',' << (p.valid ? 1 : 0) << '\n';
  std::printf("%12s %16s %16s %12s %12s\n", "collisions", "drift rebased", "drift one clock", "max t rebased",
              "max t one");
  for (std::size_t k = 0; k < std::min(with.size(), without.size()); ++k)
    std::printf(
        "%12.3g %16.3e %16.3e %12.4g %12.4g%s\n", with[k].collisions, with[k].drift, without[k].drift,
        with[k].max_local_time, without[k].max_local_time,
        (with[k].valid && without[k].valid) ? "" : (with[k].valid ? "  (one clock: INVALID)" : "  (rebased: INVALID)"));
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
