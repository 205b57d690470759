// Engine throughput, single thread unless stated, for the targets of the performance issue:
//   bulk   : 10^4 elastic disks, periodic box, packing fraction 0.1
//   piston : the default scene of `vibropiston run`
//   growth : the piston scene with N = 420, 4200, 42000 and W scaled so N/W = 6
//   threads: parallel trajectories of the default scene on 1 and 2 threads
//   large  : bulk boxes of 10^4, 10^5, 10^6 disks (cost per collision against 10^4, start-up)
//   order  : bulk boxes of 10^5 and 10^6 disks with and without the memory order (Engine::renumber),
//            alternating in this process, after a transient of 8 collisions per particle
//   columns: the wide-column target's ratio, N = 42000 against 4200 (N/W = 6, M/m = 60): both
//            engines kept alive and timed in turn, --repeat rounds, the median of the rounds'
//            ratios (a shared machine's load then falls on both sizes of a round alike)
// Each figure is the median of --repeat runs, all measured in this one process; results
// go to bench/results/throughput.csv and stdout.
//
//   build/bench/vibropiston_bench_throughput [--repeat 5] [--quick] [--only NAME] [--out bench/results/throughput.csv]
// --only bulk|piston|growth|threads|large|order|columns runs one group (for profiling; the CSV then
// holds that group). large, order and columns run only when asked for.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/bulk_box.hpp"
#include "core/engine/engine.hpp"
#include "core/measure/run.hpp"

using namespace vp;

namespace {

struct Sample {
  double collisions_per_second, events_per_second, bytes_per_disk;
  double crossings_per_collision, stale_per_collision;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Warm up for `transient` collisions per particle, then time `measure` collisions per particle.
Sample measure_engine(const SceneParams& s, double transient, double measure, std::uint64_t stream,
                      double* start_seconds = nullptr, EngineTuning tuning = {}) {
  const auto t_start = std::chrono::steady_clock::now();
  Engine e(s, stream, tuning);
  if (start_seconds) *start_seconds = seconds_since(t_start);
  e.advance_collisions_per_particle(transient);
  const Counters c0 = e.counters();
  const auto t0 = std::chrono::steady_clock::now();
  e.advance_collisions_per_particle(transient + measure);
  const double secs = seconds_since(t0);
  const Counters c1 = e.counters();
  const double pairs = static_cast<double>(c1.pair - c0.pair);
  return {pairs / secs, (c1.events - c0.events) / secs, static_cast<double>(e.memory_bytes()) / s.n,
          (c1.crossings - c0.crossings) / pairs, (c1.stale - c0.stale) / pairs};
}

// The piston column N disks wide at N/W = 6 (the growth and columns groups).
SceneParams wide_column(int n) {
  SceneParams s;
  s.n = n;
  s.width = n / 6.0;
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row {
  std::string name;
  int n, threads;
  double collisions_per_second, events_per_second, bytes_per_disk;
};

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  bool quick = false;
  std::string out = "bench/results/throughput.csv";
  std::string only;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--repeat") && k + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++k]));
    else if (!std::strcmp(argv[k], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[k], "--out") && k + 1 < argc)
      out = argv[++k];
    else if (!std::strcmp(argv[k], "--only") && k + 1 < argc)
      only = argv[++k];
    else {
      std::fprintf(stderr,
                   "usage: %s [--repeat N] [--quick] [--only bulk|piston|growth|threads|large|order|columns] [--out "
                   "FILE.csv]\n",
                   argv[0]);
      return 2;
    }
  }
  if (!only.empty() && only != "bulk" && only != "piston" && only != "growth" && only != "threads" && only != "large" &&
      only != "order" && only != "columns") {
    std::fprintf(stderr, "--only: '%s' is not one of bulk, piston, growth, threads, large, order, columns\n",
                 only.c_str());
    return 2;
  }
  // The large systems run only when asked for (a minute or more each at 10^6 disks).
  auto wanted = [&](const char* group) {
    const bool on_request =
        !std::strcmp(group, "large") || !std::strcmp(group, "order") || !std::strcmp(group, "columns");
    return only.empty() ? !on_request : only == group;
  };
  const double scale = quick ? 0.2 : 1.0;
  std::vector<Row> rows;
  auto run = [&](const std::string& name, const SceneParams& s, double transient, double measure) {
    std::vector<double> c, ev, b, cross, stale;
    for (int r = 0; r < repeat; ++r) {
      const Sample x = measure_engine(s, transient, measure * scale, static_cast<std::uint64_t>(r));
      c.push_back(x.collisions_per_second);
      ev.push_back(x.events_per_second);
      b.push_back(x.bytes_per_disk);
      cross.push_back(x.crossings_per_collision);
      stale.push_back(x.stale_per_collision);
    }
    rows.push_back({name, s.n, 1, median(c), median(ev), median(b)});
    std::printf(
        "%-28s N=%-6d 1 thread : %6.3f M collisions/s  %6.3f M events/s  %5.0f bytes/disk  per collision: %.2f "
        "crossings, %.2f stale\n",
        name.c_str(), s.n, median(c) / 1e6, median(ev) / 1e6, median(b), median(cross), median(stale));
    std::fflush(stdout);
  };

  const SceneParams bulk = bulk_box_scene(10000, 0.1);
  if (wanted("bulk")) run("bulk phi=0.1", bulk, 10, 200);

  SceneParams piston;  // the default scene
  if (wanted("piston")) run("piston default", piston, 1000, 2000);

  // Growth, as asked (M/m = 60 fixed: the lid weighs ever less per width, the column grows
  // taller and more dilute) and with M/m scaled with N (the same state per unit width).
  for (bool scaled_lid : {false, true})
    for (int n : wanted("growth") ? std::vector<int>{420, 4200, 42000} : std::vector<int>{}) {
      SceneParams g = wide_column(n);
      if (scaled_lid) g.mass_ratio = 60.0 * n / 420;
      const double transient = n > 20000 ? 100 : (n > 2000 ? 300 : 1000);
      run(scaled_lid ? "growth N/W=6, M/m ~ N" : "growth N/W=6, M/m=60", g, transient, n > 20000 ? 30 : 300);
    }

  // Parallel trajectories: the same total work on 1 and 2 threads.
  for (int threads : wanted("threads") ? std::vector<int>{1, 2} : std::vector<int>{}) {
    std::vector<double> c;
    for (int r = 0; r < repeat; ++r) {
      SceneParams s;
      s.transient = 200;
      s.duration = 2000 * scale;
      s.trajectories = 2;
      RunOptions o;
      o.threads = threads;
      const RunOutput res = run_scene(s, o);
      c.push_back(res.summary["perf"]["collisions_per_second"].get<double>());
    }
    rows.push_back({"default run, 2 trajectories", piston.n, threads, median(c), 0, 0});
    std::printf("%-28s N=%-6d %d thread%s: %6.3f M collisions/s (whole run)\n", "default run, 2 trajectories", piston.n,
                threads, threads > 1 ? "s" : " ", median(c) / 1e6);
    std::fflush(stdout);
  }
  if (wanted("threads")) {
    const double speedup = rows[rows.size() - 1].collisions_per_second / rows[rows.size() - 2].collisions_per_second;
    std::printf("2 threads / 1 thread: %.2f\n", speedup);
  }

  // Large bulk boxes (issue 10): the cost per collision against N = 10^4, and the start-up of
  // the random placement. The same number of collisions is timed at every size (after a
  // transient of a few collisions per particle that forgets the placement), so the larger
  // boxes are timed over fewer collisions per particle.
  for (double phi : wanted("large") ? std::vector<double>{0.1, 0.3} : std::vector<double>{}) {
    double base_rate = 0;
    for (int n : {10000, 100000, 1000000}) {
      const SceneParams s = bulk_box_scene(n, phi);
      const double collisions = 4e6 * scale;
      std::vector<double> c, ev, b, start;
      for (int r = 0; r < repeat; ++r) {
        double start_seconds = 0;
        const Sample x =
            measure_engine(s, quick ? 1.0 : 3.0, 2 * collisions / n, static_cast<std::uint64_t>(r), &start_seconds);
        c.push_back(x.collisions_per_second);
        ev.push_back(x.events_per_second);
        b.push_back(x.bytes_per_disk);
        start.push_back(start_seconds);
      }
      char name[64];
      std::snprintf(name, sizeof name, "large bulk phi=%.1f", phi);
      rows.push_back({name, n, 1, median(c), median(ev), median(b)});
      if (n == 10000) base_rate = median(c);
      std::printf(
          "%-28s N=%-7d 1 thread : %6.3f M collisions/s  cost %.2fx of N=1e4  %5.0f bytes/disk  start-up %.2f s\n",
          name, n, median(c) / 1e6, base_rate / median(c), median(b), median(start));
      std::fflush(stdout);
    }
  }

  // The memory order's gain (issue 28): the same boxes renumbered (the default from 32768 disks)
  // and kept in the ids' order, alternately, timed over 4 collisions per particle after 8 (the
  // random start's order has gone by then in the plain engine, as in any long run).
  for (int n : wanted("order") ? std::vector<int>{100000, 1000000} : std::vector<int>{}) {
    const SceneParams s = bulk_box_scene(n, 0.1);
    std::vector<double> on, off;
    for (int r = 0; r < repeat; ++r)
      for (bool renumbered : {false, true}) {
        EngineTuning t;
        t.never_renumber = !renumbered;
        const double c =
            measure_engine(s, quick ? 2.0 : 8.0, quick ? 1.0 : 4.0, static_cast<std::uint64_t>(r), nullptr, t)
                .collisions_per_second;
        (renumbered ? on : off).push_back(c);
      }
    rows.push_back({"order bulk phi=0.1, ids' order", n, 1, median(off), 0, 0});
    rows.push_back({"order bulk phi=0.1, memory order", n, 1, median(on), 0, 0});
    std::printf("%-28s N=%-7d 1 thread : ids' order %6.3f, memory order %6.3f M collisions/s: ratio %.2f\n",
                "order bulk phi=0.1", n, median(off) / 1e6, median(on) / 1e6, median(on) / median(off));
    std::fflush(stdout);
  }

  // The wide columns' target (issue 40: 42000 within 1.3x of 4200). Each size warmed past its
  // start (1000 and 300 collisions per disk), then the two engines timed in turn over the same
  // number of collisions, 100 and 10 per disk: the ratio of one round's two rates is a pair
  // measured under one load.
  if (wanted("columns")) {
    Engine small(wide_column(4200), 0), large(wide_column(42000), 0);
    small.advance_collisions_per_particle(quick ? 200 : 1000);
    large.advance_collisions_per_particle(quick ? 60 : 300);
    for (const Engine* e : {&small, &large})  // how far each has settled: its lid and its grid
      std::printf("columns N=%d after %.0f collisions per disk: piston at %.0f d, grid %d x %d\n", e->disks(),
                  2.0 * static_cast<double>(e->counters().pair) / e->disks(), e->piston_height_at(e->now()),
                  e->grid().shape().nx, e->grid().shape().nz);
    auto timed = [](Engine& e, double collisions_per_disk) {
      const Counters c0 = e.counters();
      const auto t0 = std::chrono::steady_clock::now();
      e.advance_collisions_per_particle(static_cast<double>(c0.pair) * 2 / e.disks() + collisions_per_disk);
      return static_cast<double>(e.counters().pair - c0.pair) / seconds_since(t0);
    };
    std::vector<double> small_rates, large_rates, ratios;
    for (int r = 0; r < repeat; ++r) {
      small_rates.push_back(timed(small, 100 * scale));
      large_rates.push_back(timed(large, 10 * scale));
      ratios.push_back(small_rates.back() / large_rates.back());
      std::printf("columns round %d: N=4200 %6.3f, N=42000 %6.3f M collisions/s: ratio %.2f\n", r + 1,
                  small_rates.back() / 1e6, large_rates.back() / 1e6, ratios.back());
      std::fflush(stdout);
    }
    rows.push_back({"columns N/W=6, M/m=60", 4200, 1, median(small_rates), 0, 0});
    rows.push_back({"columns N/W=6, M/m=60", 42000, 1, median(large_rates), 0, 0});
    std::printf("columns N/W=6, M/m=60: cost per collision at 42000 against 4200, median of %d rounds' ratios: %.2f\n",
                repeat, median(ratios));
  }

  std::ofstream csv(out);
  csv << "benchmark,n,threads,collisions_per_second,events_per_second,bytes_per_disk,repeats\n";
  for (const auto& r : rows)
    csv << '"' << r.name << "\"," << r.n << ',' << r.threads << ',' << r.collisions_per_second << ','
        << r.events_per_second << ',' << r.bytes_per_disk << ',' << repeat << '\n';
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
