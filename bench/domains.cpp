// Region by region (issue 40): the bulk box run sequentially under the time schedule and by
// domains (on one thread or several) from the same start, over the same stretch of time.
// Prints, per cut, the speed against the sequential run's (alternating, medians), the share of
// events near a boundary, the undo records' use (conflicts, events undone, the longest log),
// whether the two end states agree bit for bit (they must), the share of the threads' time
// spent waiting for each other (idle_share), and the heap memory per disk of both engines at
// the end (Engine::memory_bytes), and the medians of both rates (events per second). CSV on
// stdout:
//   vibropiston_bench_domains N PHI COLLISIONS_PER_DISK REPEATS KXxKZ[:THREADS]...
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bulk_box.hpp"
#include "core/engine/constants.hpp"
#include "core/engine/engine.hpp"

using namespace vp;

namespace {

struct Run {
  double seconds = 0;
  std::uint64_t events = 0, hash = 0;
  double bytes_per_disk = 0;
  DomainStats stats;
};

Run run(const SceneParams& scene, int kx, int kz, int threads, double transient_tau, double measured_tau) {
  EngineTuning t;
  t.time_schedule = true;
  t.domains_x = kx;
  t.domains_z = kz;
  t.domain_threads = threads;
  Engine e(scene, 0, t);
  // The same times for every cut: the time of the sequential run's first collisions per disk
  // is not known ahead, so stretch by a fixed time from the mean free time at the start.
  // (the dilute gas's collision rate per disk, 2 n d sqrt(pi T / m), is enough for a scale)
  const double density = scene.n / (scene.width * scene.height);
  const double free_time = 1.0 / (2 * density * scene.diameter * std::sqrt(kPi * scene.wall_temperature / scene.mass));
  const double transient = transient_tau * free_time, measured = measured_tau * free_time;
  e.advance_to(transient);
  const std::uint64_t before = e.counters().events;
  const double absolute_end = e.time_offset() + transient + measured;
  const auto start = std::chrono::steady_clock::now();
  e.advance_to(absolute_end - e.time_offset());
  Run r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.events = e.counters().events - before;
  r.hash = e.state_hash();
  r.stats = e.domain_stats();
  r.bytes_per_disk = static_cast<double>(e.memory_bytes()) / scene.n;
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: %s N PHI COLLISIONS_PER_DISK REPEATS KXxKZ[:THREADS]...\n", argv[0]);
    return 2;
  }
  const double phi = std::atof(argv[2]);
  const SceneParams scene = bulk_box_scene(std::atoi(argv[1]), phi);
  const double tau = std::atof(argv[3]);
  const int repeats = std::max(1, std::atoi(argv[4]));
  std::printf(
      "n,phi,kx,kz,threads,events,rate_ratio,near_share,conflicts_per_million,undone_per_million,longest_log,same_"
      "state,idle_share,bytes_per_disk,sequential_bytes_per_disk,events_per_second,sequential_events_per_second\n");
  for (int a = 5; a < argc; ++a) {
    int kx = 1, kz = 1, threads = 1;
    if (std::sscanf(argv[a], "%dx%d:%d", &kx, &kz, &threads) < 2) {
      std::fprintf(stderr, "cut '%s': expected KXxKZ or KXxKZ:THREADS, e.g. 2x1:2\n", argv[a]);
      return 2;
    }
    std::vector<double> ratios, rates, sequential_rates;
    Run regions, sequential;
    for (int k = 0; k < repeats; ++k) {  // alternating: the machine's drifts fall on both alike
      sequential = run(scene, 1, 1, 1, 2, tau);
      regions = run(scene, kx, kz, threads, 2, tau);
      rates.push_back(regions.events / regions.seconds);
      sequential_rates.push_back(sequential.events / sequential.seconds);
      ratios.push_back(rates.back() / sequential_rates.back());
    }
    const DomainStats& s = regions.stats;
    const double processed = static_cast<double>(s.private_events + s.near_events);
    const double idle_share = s.window_seconds > 0 ? s.idle_seconds / (threads * s.window_seconds) : 0;
    std::printf("%d,%g,%d,%d,%d,%llu,%.4f,%.5f,%.3f,%.3f,%llu,%s,%.4f,%.1f,%.1f,%.0f,%.0f\n", scene.n, phi, kx, kz,
                threads, static_cast<unsigned long long>(regions.events), median(ratios), s.near_events / processed,
                1e6 * s.conflicts / processed, 1e6 * s.rolled_back / processed,
                static_cast<unsigned long long>(s.undo_records_max), regions.hash == sequential.hash ? "yes" : "NO",
                idle_share, regions.bytes_per_disk, sequential.bytes_per_disk, median(rates), median(sequential_rates));
    std::fflush(stdout);
  }
  return 0;
}
