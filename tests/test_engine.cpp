// The engine against an independent brute-force oracle, its invariants over long runs, and
// determinism.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <thread>
#include <utility>

#include "core/engine/engine.hpp"
#include "tests/bulk_box.hpp"

using namespace vp;

namespace {

SceneParams small_piston_scene(double alpha, double mass_ratio) {
  SceneParams s;
  s.n = 30;
  s.width = 10;
  s.alpha = alpha;
  s.alpha_p = 0.9;
  s.mass_ratio = mass_ratio;
  s.v_wall = 5;
  s.seed = 11;
  return s;
}

// The oracle: every pair (with periodic images), every disk against wall and piston, from
// positions read off the engine; textbook root formulas, no cells, no queue.
struct Prediction {
  EventKind kind = EventKind::none;
  int a = -1, b = -1;
  double time = INFINITY;
};

Prediction oracle(const Engine& e) {
  const SceneParams& s = e.scene();
  const double t0 = e.now(), d = s.diameter, g = s.gravity;
  const int n = s.n;
  std::vector<double> x(n), z(n), vx(n), vz(n);
  for (int i = 0; i < n; ++i) e.disk_at(i, t0, x[i], z[i], vx[i], vz[i]);
  const double Z = e.piston_height_at(t0), V = e.piston_velocity_at(t0);
  Prediction best;
  auto offer = [&best](double dt, EventKind k, int a, int b) {
    if (dt >= 0 && dt < best.time) best = {k, a, b, dt};
  };
  for (int i = 0; i < n; ++i) {
    // wall: z + vz t - g t^2/2 = d/2, the positive root
    const double h = z[i] - d / 2;
    offer((vz[i] + std::sqrt(vz[i] * vz[i] + 2 * g * std::max(h, 0.0))) / g, EventKind::disk_wall, i, -1);
    // piston: linear relative motion
    if (vz[i] > V) offer((Z - d / 2 - z[i]) / (vz[i] - V), EventKind::disk_piston, i, -1);
  }
  // Pairs: every periodic image the relative motion can reach before the earliest event found
  // so far (nearly horizontal pairs wrap round the box many times), in two passes: the images
  // next to each other first, which bound the horizon for the second.
  auto pairs = [&](bool all_reachable) {
    const double horizon = best.time;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double dx0 = x[j] - x[i], dz = z[j] - z[i];
        const double ux = vx[j] - vx[i], uz = vz[j] - vz[i];
        int lo = -1, hi = 1;
        if (all_reachable && std::isfinite(horizon)) {       // (the wall's event always is, under gravity)
          const double reach = std::fabs(ux) * horizon + d;  // |x travel| before the horizon, and a diameter
          lo = static_cast<int>(std::floor((-dx0 - reach) / s.width)) - 1;
          hi = static_cast<int>(std::ceil((-dx0 + reach) / s.width)) + 1;
        }
        for (int image = lo; image <= hi; ++image) {
          const double dx = dx0 + image * s.width;
          const double a = ux * ux + uz * uz, b = dx * ux + dz * uz, c = dx * dx + dz * dz - d * d;
          if (b >= 0) continue;
          const double disc = b * b - a * c;
          if (disc <= 0) continue;
          offer((-b - std::sqrt(disc)) / a, EventKind::disk_disk, i, j);
        }
      }
  };
  pairs(false);
  pairs(true);
  best.time += t0;
  return best;
}

bool is_collision(EventKind k) {
  return k == EventKind::disk_disk || k == EventKind::disk_wall || k == EventKind::disk_piston;
}

}  // namespace

void compare_with_oracle(EngineTuning tuning) {
  SceneParams s = small_piston_scene(0.9, 5);
  tuning.rebase_every = 997;  // rebase often, to test it too
  Engine e(s, 0, tuning);
  e.advance_events(2000);  // let the gas leave its start
  int compared = 0;
  double worst = 0;
  while (compared < 10000) {
    const Prediction p = oracle(e);
    const double shift0 = e.time_offset();
    double offset_at_event = 0;  // a rebase at the end of the event's step moves the clock after it
    do {
      offset_at_event = e.time_offset();
      REQUIRE(e.step());
    } while (!is_collision(e.last_event().kind));
    const Event& got = e.last_event();
    int a = e.last_event_body(), b = got.partner;
    if (got.kind == EventKind::disk_disk && a > b) std::swap(a, b);
    INFO("event " << compared << " oracle kind " << int(p.kind) << " (" << p.a << "," << p.b << ") t=" << p.time
                  << "; engine kind " << int(got.kind) << " (" << a << "," << b << ") t=" << got.time);
    REQUIRE(got.kind == p.kind);
    REQUIRE(a == p.a);
    if (p.kind == EventKind::disk_disk) REQUIRE(b == p.b);
    const double engine_time = got.time + (offset_at_event - shift0);  // same clock as the oracle
    const double rel = std::fabs(engine_time - p.time) / std::max(1.0, std::fabs(p.time));
    worst = std::max(worst, rel);
    REQUIRE(rel < 1e-9);
    ++compared;
  }
  CHECK(worst < 1e-9);
  CHECK(e.counters().rebases > 5);
}

TEST_CASE("engine predicts the same next collision as a brute-force oracle, small cells", "[engine][oracle]") {
  EngineTuning tuning;
  tuning.column_target = 1.0;  // small cells: many crossings between collisions
  tuning.row_target = 1.0;
  compare_with_oracle(tuning);
}

TEST_CASE("engine predicts the same next collision as a brute-force oracle, one full-width column",
          "[engine][oracle]") {
  EngineTuning tuning;
  tuning.column_target = 1e9;  // nx = 1: neighbours through periodic images
  tuning.row_target = 3.0;
  compare_with_oracle(tuning);
}

TEST_CASE("engine predicts the same next collision as a brute-force oracle, rows following the density",
          "[engine][oracle]") {
  {  // the default grid of this scene: full-width rows of unequal heights, cut again every 4th rebase
    Engine e(small_piston_scene(0.9, 5), 0);
    e.advance_events(2000);
    REQUIRE(e.grid().shape().nx == 1);
    REQUIRE_FALSE(e.grid().shape().row_lo.empty());
  }
  compare_with_oracle(EngineTuning{});
}

TEST_CASE("never_rebase keeps one clock: no rebase, the same collisions to round-off", "[engine][rebase]") {
  // The energy-drift benchmark compares the two clocks; here: the switch does what it says,
  // and a rebase moves only the clock's origin: the same collisions at the same times, to
  // round-off, for the collisions after it (15 here: after that chaos amplifies the round-off
  // about tenfold per collision; 1e-15 after 15 on this scene).
  EngineTuning rebased;
  rebased.rebase_every = 997;
  EngineTuning one_clock = rebased;  // the same rule, switched off
  one_clock.never_rebase = true;
  Engine a(small_piston_scene(0.9, 5), 0, one_clock), b(small_piston_scene(0.9, 5), 0, rebased);
  const auto next_collision = [](Engine& e) {
    do REQUIRE(e.step());
    while (!is_collision(e.last_event().kind));
  };
  const auto bodies = [](const Engine& e) {  // a pair as (lower, higher): either disk may report it
    const int body = e.last_event_body(), partner = e.last_event().partner;
    const bool pair = e.last_event().kind == EventKind::disk_disk;
    return pair ? std::pair(std::min(body, partner), std::max(body, partner)) : std::pair(body, partner);
  };
  int after_rebase = 0;
  for (int k = 0; after_rebase < 15; ++k) {
    next_collision(a);
    next_collision(b);
    INFO("collision " << k << " at " << a.now());
    REQUIRE(a.last_event().kind == b.last_event().kind);
    REQUIRE(bodies(a) == bodies(b));
    if (b.counters().rebases == 0) {
      REQUIRE(a.now() == b.now());  // the same arithmetic until then
    } else {
      ++after_rebase;
      REQUIRE(std::fabs(a.now() - (b.now() + b.time_offset())) <= 1e-12 * a.now());
    }
  }
  CHECK(a.counters().rebases == 0);
  CHECK(a.time_offset() == 0);
  CHECK(b.time_offset() > 0);
}

TEST_CASE("engine predicts the same next collision as a brute-force oracle, two columns", "[engine][oracle]") {
  EngineTuning tuning;
  tuning.column_target = 5.0;  // nx = 2
  tuning.row_target = 2.0;
  compare_with_oracle(tuning);
}

namespace {
void validate_every_event(double alpha) {
  for (double mass_ratio : {1.0, 24.0, 150.0, 1000.0}) {
    SceneParams s = small_piston_scene(alpha, mass_ratio);
    s.v_wall = 5 + 0.05 * mass_ratio;  // keep the heaviest piston from crushing the gas
    EngineTuning tuning;
    tuning.column_target = 3.4;  // large cells: most events are collisions
    tuning.row_target = 10;
    Engine e(s, 1, tuning);
    long piston_events = 0;
    for (int k = 0; k < 1000000; ++k) {
      REQUIRE(e.step());
      e.validate();
      // A disk meets the piston where it touches it: other disks' piston predictions are left
      // out of date at a piston collision and must be caught as such when they pop, not
      // carried out at a distance.
      if (e.last_event().kind == EventKind::disk_piston) {
        double x, z, vx, vz;
        e.disk_at(e.last_event_body(), e.now(), x, z, vx, vz);
        const double gap = e.piston_height_at(e.now()) - s.diameter / 2 - z;
        REQUIRE(std::fabs(gap) < 1e-9 * std::max(1.0, z));
        ++piston_events;
      }
    }
    CHECK(piston_events >= static_cast<long>(e.counters().piston));
    INFO("alpha " << alpha << " mass_ratio " << mass_ratio);
    CHECK(e.counters().pair > 2000);  // not vacuous: collisions of every kind happened
    CHECK(e.counters().piston > 20);
    CHECK(e.counters().wall > 100);
  }
}
}  // namespace

TEST_CASE("validate() holds after every event, alpha 0.85", "[engine][validate]") {
  validate_every_event(0.85);
}
TEST_CASE("validate() holds after every event, alpha 0.95", "[engine][validate]") {
  validate_every_event(0.95);
}
TEST_CASE("validate() holds after every event, alpha 1", "[engine][validate]") {
  validate_every_event(1.0);
}

TEST_CASE("validate() catches an overlap and a disk above the piston", "[engine][validate]") {
  SceneParams s = small_piston_scene(1, 10);
  s.n = 2;
  std::vector<DiskState> disks = {{1, 0.5, 0, 0, 0}, {1.5, 0.5, 0, 0, 0}};  // 0.5 apart
  CHECK_THROWS_AS(Engine(s, disks, PistonState{5, 0, 0}, 0), EngineError);
  disks = {{1, 0.5, 0, 0, 0}, {5, 4.8, 0, 0, 0}};  // second one pokes through a piston at 5
  CHECK_THROWS_AS(Engine(s, disks, PistonState{5, 0, 0}, 0), EngineError);
}

// A sawtooth-heated elastic gas has no steady state: in the viewer's slider test it climbed to
// 6.8e7 d, where a coordinate holds only ~1.5e-8 d and two touching disks read 6e-9 d apart
// too close. validate() allows that round-off, and still catches a real overlap up there.
TEST_CASE("validate() at huge heights: round-off allowed, overlaps caught", "[engine][validate]") {
  SceneParams s = small_piston_scene(1, 10);
  s.n = 2;
  const double z = 6.8e7, gap = 1.2e-8;  // stored as one ulp(z) = 1.5e-8 d too close: round-off
  std::vector<DiskState> disks = {{1, z, 0, 0, 0}, {1, z + 1 - gap, 0, 0, 0}};
  CHECK_NOTHROW(Engine(s, disks, PistonState{z + 10, 0, 0}, 0));
  disks = {{1, z, 0, 0, 0}, {1, z + 1 - 1e-6, 0, 0, 0}};  // a real overlap of 1e-6 d
  CHECK_THROWS_AS(Engine(s, disks, PistonState{z + 10, 0, 0}, 0), EngineError);
  disks = {{1, 0.5, 0, 0, 0}, {1, 1.5 - gap, 0, 0, 0}};  // near the floor the same gap is a real overlap
  CHECK_THROWS_AS(Engine(s, disks, PistonState{5, 0, 0}, 0), EngineError);
}

TEST_CASE("disks and piston starting in contact", "[engine][hard]") {
  SceneParams s = small_piston_scene(0.95, 24);
  s.n = 3;
  // a stack touching the wall, each other and the piston
  std::vector<DiskState> disks = {{2, 0.5, 0, 0, 0}, {2, 1.5, 0, 0, 0}, {2, 2.5, 0, 0, 0}};
  Engine e(s, disks, PistonState{3.0, 0, 0}, 0);
  for (int k = 0; k < 200000; ++k) {
    REQUIRE(e.step());
    e.validate();
  }
  CHECK(e.counters().wall > 0);
}

TEST_CASE("state hash after 1e6 events: same on rerun and on 1 or 2 threads", "[engine][determinism]") {
  SceneParams s = small_piston_scene(0.95, 60);
  s.n = 100;
  s.width = 20;
  auto run = [&s](std::uint64_t stream) {
    Engine e(s, stream);
    e.advance_events(1000000);
    return e.state_hash();
  };
  const std::uint64_t a0 = run(0), a1 = run(1);
  std::uint64_t b0 = 0, b1 = 0;
  std::thread t0([&] { b0 = run(0); });
  std::thread t1([&] { b1 = run(1); });
  t0.join();
  t1.join();
  CHECK(a0 == b0);
  CHECK(a1 == b1);
  CHECK(a0 != a1);  // different streams do differ
}

TEST_CASE("reading positions never changes the trajectory", "[engine][determinism]") {
  SceneParams s = small_piston_scene(0.95, 24);
  Engine plain(s, 2), watched(s, 2);
  for (int k = 0; k < 100000; ++k) {
    plain.step();
    // read every body at a few times between now and the next event
    const double t0 = watched.now(), t1 = watched.next_event_time();
    for (double f : {0.0, 0.3, 0.99}) {
      double x, z, vx, vz;
      for (int i = 0; i < s.n; ++i) watched.disk_at(i, t0 + f * (t1 - t0), x, z, vx, vz);
      (void)watched.piston_height_at(t0 + f * (t1 - t0));
    }
    watched.step();
  }
  CHECK(plain.state_hash() == watched.state_hash());
  // advance_to moves time in steps without touching bodies between events
  Engine stepped(s, 2);
  double t = 0;
  while (stepped.counters().events < 100000) {
    const std::uint64_t ep = stepped.epoch();
    stepped.advance_to(t += 0.01);
    if (stepped.epoch() != ep) t -= stepped.last_shift();
  }
  Engine direct(s, 2);
  direct.advance_events(stepped.counters().events);
  CHECK(stepped.state_hash() == direct.state_hash());
}

// ---- memory order (Engine::renumber) -------------------------------------------------------

namespace {

// The bodies of the engine's last event by id; a collision's two disks as a pair, in either
// order: both disks' slots hold it at the same time, and the tie goes to the lower slot, which
// the memory order renames.
std::pair<int, int> last_event_bodies(const Engine& e) {
  const Event last = e.last_event();
  if (last.kind != EventKind::disk_disk) return {e.last_event_body(), -1};
  return std::minmax(e.last_event_body(), last.partner);
}

// The same scene twice, one engine renumbered every `every` events and one never: after each
// block of events both have the same state (by id), the same last event and the same counts.
void check_memory_order_keeps_trajectory(const SceneParams& s, std::uint64_t every, std::uint64_t events) {
  EngineTuning renumbered, plain;
  renumbered.renumber_every = every;
  plain.never_renumber = true;
  Engine a(s, 3, renumbered), b(s, 3, plain);
  for (std::uint64_t done = 0; done < events; done += 10007) {
    a.advance_events(10007);
    b.advance_events(10007);
    INFO("after " << a.counters().events << " events, " << a.renumberings() << " renumberings");
    REQUIRE(a.state_hash() == b.state_hash());
    REQUIRE(last_event_bodies(a) == last_event_bodies(b));
    REQUIRE(a.counters().pair == b.counters().pair);
  }
  REQUIRE_NOTHROW(a.validate());
  CHECK(a.renumberings() >= events / every);
  CHECK(b.renumberings() == 0);
  // the ids are stable: each disk's state read by id is the same in both
  for (int id = 0; id < s.n; ++id) {
    const DiskState &p = a.disk_state(id), &q = b.disk_state(id);
    REQUIRE((p.x == q.x && p.z == q.z && p.vx == q.vx && p.vz == q.vz && p.t == q.t));
  }
  // and the memory order is the cells' curve order: consecutive indices in the same or a
  // neighbouring cell far more often than in the ids' order
  auto neighbours_in_order = [](const Engine& e, bool by_index) {
    const Grid& g = e.grid();
    int near = 0;
    for (int k = 0; k + 1 < e.disks(); ++k) {
      const int i = by_index ? k : e.internal_index(k), j = by_index ? k + 1 : e.internal_index(k + 1);
      const int ci = g.cell_of(i), cj = g.cell_of(j);
      const int dx = std::abs(g.column(ci) - g.column(cj)), dz = std::abs(g.row(ci) - g.row(cj));
      near += std::min(dx, g.shape().nx - dx) <= 1 && dz <= 1;
    }
    return near;
  };
  a.renumber_now();
  CHECK(neighbours_in_order(a, true) > 0.8 * (s.n - 1));
  CHECK(neighbours_in_order(a, false) < 0.2 * (s.n - 1));
}

}  // namespace

TEST_CASE("memory order leaves the trajectory as it is: bulk box", "[engine][memory-order]") {
  SceneParams s = bulk_box(3000, 0.2);
  s.seed = 5;
  check_memory_order_keeps_trajectory(s, 4000, 200000);
}

TEST_CASE("memory order leaves the trajectory as it is: wide column, thermal wall", "[engine][memory-order]") {
  SceneParams s;
  s.n = 1200;
  s.width = 200;
  s.wall = WallKind::thermal;  // random draws at the wall, in event order
  s.alpha = 0.95;
  s.seed = 9;
  check_memory_order_keeps_trajectory(s, 3000, 200000);
}

TEST_CASE("memory order: automatic from 32768 disks, never below", "[engine][memory-order]") {
  CHECK(Engine(bulk_box(20000, 0.1), 0).renumberings() == 0);
  Engine big(bulk_box(40000, 0.1), 0);
  CHECK(big.renumberings() == 1);  // at the start: a random start's ids are all over the box
  REQUIRE_NOTHROW(big.validate());
}

TEST_CASE("memory order: a checkpoint taken before a renumbering resumes identically", "[engine][memory-order]") {
  const SceneParams s = bulk_box(2000, 0.15);
  EngineTuning t;
  t.renumber_every = 5000;
  Engine whole(s, 1, t), stopped(s, 1, t);
  stopped.advance_events(12345);  // 2 renumberings behind, the third 2655 events ahead
  ArchiveWriter w;
  stopped.serialize(w);
  ArchiveReader r(w.bytes().data(), w.bytes().size());
  std::unique_ptr<Engine> resumed = Engine::restore(s, r);
  resumed->advance_events(50000 - 12345);
  whole.advance_events(50000);
  CHECK(resumed->renumberings() == whole.renumberings());
  CHECK(resumed->renumberings() >= 10);
  CHECK(resumed->state_hash() == whole.state_hash());
  // ids that are not a permutation are refused: the second disk given the first one's id
  // (the ids follow the rng, disks, counts, last collisions and collapse runs, each vector
  // after its 64-bit length)
  const std::size_t n = static_cast<std::size_t>(s.n);
  const std::size_t ids = 32 + (8 + 40 * n) + (8 + 8 * n) + (8 + 8 * n) + (8 + 4 * n) + 8;
  std::string bytes = w.bytes();
  std::int32_t first = 0;
  std::memcpy(&first, bytes.data() + ids, 4);
  std::memcpy(&bytes[ids + 4], &first, 4);
  ArchiveReader bad(bytes.data(), bytes.size());
  CHECK_THROWS_WITH(Engine::restore(s, bad), Catch::Contains("ids are not a permutation"));
}
