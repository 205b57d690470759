// How far events processed region by region can scale (issue 40, deliverable 3): the measured
// quantities of a model, from today's sequential engine. A large box (or a wide column) runs
// WARM collisions per particle, then EVENTS valid events are logged with the cells their
// bodies are in. For each decomposition of the cell grid into KX x KZ domains, each event's
// footprint is the cells it reads and writes (the 3 x 3 cells around each of its bodies: the
// pair scans' reach; the piston, one body over the whole width, touches the cells of every
// column in the rows around its own, where the disks that can reach it are) and it is interior
// if they lie in one domain. The schedule: each domain runs its interior events in
// their order, each event costing one sequential event's time; an event whose footprint spans
// several domains waits until each of them is done with everything before it, costs one
// event plus one synchronisation, and releases them together. That is the best any scheme
// that commits events in time order can do (the domains' next boundary events known in
// advance: perfect lookahead, or speculation that is never rolled back); its parallel time T_K
// against the sequential E gives the bound S_K = E / T_K, its idle share 1 - E / (K T_K).
// The synchronisation's cost is measured here too: two threads handing a flag back and forth
// through one cache line (the least a window's commit costs on this machine).
//   domain_model bulk N PHI WARM EVENTS      (elastic periodic box, packing fraction PHI)
//   domain_model column N WIDTH WARM EVENTS  (the research's driven column, width W)
// Prints one CSV row per decomposition (bench/results/domain_model.csv collects them).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "bench/bulk_box.hpp"
#include "core/engine/engine.hpp"

namespace {

struct LoggedEvent {
  int cells[2];    // the bodies' cells (-1: none; -2: the piston)
  int piston_row;  // the piston's row at the event
};

// One round trip between two threads through an atomic flag, in seconds (median of 5 x 20000).
double handoff_seconds() {
  std::vector<double> runs;
  for (int r = 0; r < 5; ++r) {
    std::atomic<int> flag{0};
    const int trips = 20000;
    std::thread other([&] {
      for (int k = 0; k < trips; ++k) {
        while (flag.load(std::memory_order_acquire) != 1) {
        }
        flag.store(0, std::memory_order_release);
      }
    });
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < trips; ++k) {
      flag.store(1, std::memory_order_release);
      while (flag.load(std::memory_order_acquire) != 0) {
      }
    }
    runs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / trips);
    other.join();
  }
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

struct Decomposition {
  int kx, kz;
};

struct Result {
  double boundary_share, speedup, idle, events_per_sync;
};

// The schedule of the comment above for one decomposition; `sync` in units of one event.
Result schedule(const std::vector<LoggedEvent>& log, const vp::GridShape& g, Decomposition d, double sync) {
  const int domains = d.kx * d.kz;
  std::vector<double> clock(domains, 0.0);
  std::vector<char> touched(domains);
  std::vector<int> list;
  std::uint64_t boundary = 0;
  // the domains' edges balance the load: each column (row) of cells goes to the strip (slab)
  // its share of the events' cells falls in, so that every domain has about as many events
  const auto balanced = [&](int cells, int parts, bool by_row) {
    std::vector<double> load(cells, 0.0);
    for (const LoggedEvent& e : log)
      for (int c : e.cells)
        if (c >= 0) load[by_row ? c / g.nx : c % g.nx] += 1;
    double total = 0;
    for (double x : load) total += x;
    std::vector<int> part(cells);
    double seen = 0;
    for (int k = 0; k < cells; ++k) {
      part[k] = std::min(parts - 1, static_cast<int>((seen + load[k] / 2) / total * parts));
      seen += load[k];
    }
    return part;
  };
  const std::vector<int> strip = balanced(g.nx, d.kx, false), slab = balanced(g.nz, d.kz, true);
  const auto domain_of = [&](int col, int row) {
    col = (col % g.nx + g.nx) % g.nx;
    row = g.periodic_z ? (row % g.nz + g.nz) % g.nz : std::clamp(row, 0, g.nz - 1);
    return slab[row] * d.kx + strip[col];
  };
  const auto touch = [&](int col, int row) {
    const int k = domain_of(col, row);
    if (!touched[k]) touched[k] = 1, list.push_back(k);
  };
  for (const LoggedEvent& e : log) {
    list.clear();
    for (int c : e.cells) {
      if (c == -2)  // the piston: every column, the rows in its reach
        for (int row = e.piston_row - 2; row <= e.piston_row + 1; ++row)
          for (int col = 0; col < g.nx; ++col) touch(col, row);
      if (c < 0) continue;
      const int col = c % g.nx, row = c / g.nx;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dx = -1; dx <= 1; ++dx) touch(col + dx, row + dz);
    }
    if (list.size() == 1) {
      clock[list[0]] += 1;
    } else {
      ++boundary;
      double t = 0;
      for (int k : list) t = std::max(t, clock[k]);
      for (int k : list) clock[k] = t + sync + 1;
    }
    for (int k : list) touched[k] = 0;
  }
  const double T = *std::max_element(clock.begin(), clock.end());
  const double E = static_cast<double>(log.size());
  return {static_cast<double>(boundary) / E, E / T, 1 - E / (domains * T),
          boundary ? E / static_cast<double>(boundary) : E};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6 || (std::strcmp(argv[1], "bulk") != 0 && std::strcmp(argv[1], "column") != 0)) {
    std::fprintf(stderr, "usage: %s bulk N PHI WARM EVENTS | column N WIDTH WARM EVENTS\n", argv[0]);
    return 2;
  }
  const bool bulk = std::strcmp(argv[1], "bulk") == 0;
  vp::SceneParams s;
  s.n = std::atoi(argv[2]);
  if (bulk)
    s = vp::bulk_box_scene(s.n, std::atof(argv[3]));
  else
    s.width = std::atof(argv[3]);
  const double warm = std::atof(argv[4]);
  const long events = std::atol(argv[5]);
  vp::Engine e(s, 0, vp::EngineTuning{});
  e.advance_collisions_per_particle(warm);
  std::vector<LoggedEvent> log;
  log.reserve(static_cast<std::size_t>(events));
  const auto t0 = std::chrono::steady_clock::now();
  // (the log holds cells of one grid: it ends where the grid is built again for a piston that
  // has moved far, which a warmed-up column rarely does)
  const vp::GridShape g = e.grid().shape();
  for (long k = 0; k < events && e.step() && e.grid().shape().nx == g.nx && e.grid().shape().nz == g.nz; ++k) {
    const vp::Event ev = e.last_event();
    const int body = e.last_event_body();
    LoggedEvent l{{-1, -1}, e.piston_row()};
    const auto cell = [&](int id) { return id >= s.n ? -2 : e.grid().cell_of(e.internal_index(id)); };
    if (body >= 0) l.cells[0] = cell(body);
    if (ev.kind == vp::EventKind::disk_disk) l.cells[1] = cell(ev.partner);
    if (ev.kind == vp::EventKind::disk_piston) l.cells[1] = -2;
    log.push_back(l);
  }
  const double logged_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log.size() < static_cast<std::size_t>(events))
    std::printf("# the grid was built again after %zu events: the log ends there\n", log.size());
  // the engine's own cost per event without the log, for the synchronisation in event units
  const std::uint64_t before = e.counters().events;
  const auto t1 = std::chrono::steady_clock::now();
  e.advance_events(static_cast<std::uint64_t>(events));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const double per_event = seconds / static_cast<double>(e.counters().events - before);
  const double handoff = handoff_seconds();
  std::printf("# %s N %d: grid %d x %d cells, %.3g us per event (logged run %.3g), handoff %.3g us = %.3g events\n",
              argv[1], s.n, g.nx, g.nz, per_event * 1e6, logged_seconds / static_cast<double>(log.size()) * 1e6,
              handoff * 1e6, handoff / per_event);
  std::printf("family,n,kx,kz,domains,boundary_share,events_per_sync,speedup_bound,idle_share,sync_events\n");
  // blocks of the bulk box (2 to 64 domains); strips and slabs of a column (under one piston)
  const std::vector<Decomposition> blocks = {{2, 1}, {2, 2}, {4, 2}, {4, 4}, {8, 4}, {8, 8}};
  const std::vector<Decomposition> column = {{2, 1}, {4, 1}, {8, 1},  {16, 1}, {1, 2},
                                             {1, 4}, {1, 8}, {1, 16}, {2, 2},  {4, 4}};
  for (const Decomposition& d : bulk ? blocks : column) {
    if (d.kx > g.nx || d.kz > g.nz) continue;
    const Result r = schedule(log, g, d, handoff / per_event);
    std::printf("%s,%d,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g\n", argv[1], s.n, d.kx, d.kz, d.kx * d.kz, r.boundary_share,
                r.events_per_sync, r.speedup, r.idle, handoff / per_event);
  }
  return 0;
}
