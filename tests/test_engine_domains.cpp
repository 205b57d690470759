// Region by region (core/engine/engine_domains.cpp, core/engine/domains.hpp): the domains'
// cut, and the trajectory against the sequential engine under the same time schedule.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/engine/engine.hpp"
#include "tests/bulk_box.hpp"

using namespace vp;

namespace {

SceneParams domain_box(int n, double phi) {
  SceneParams s = bulk_box(n, phi);
  s.seed = 2026;
  return s;
}

EngineTuning scheduled(int domains_x, int domains_z) {
  EngineTuning t;
  t.time_schedule = true;
  t.domains_x = domains_x;
  t.domains_z = domains_z;
  t.rebase_interval = 7.5;  // a rebase every few collisions per disk, to test it too
  t.renumber_every = 0;     // (the box is below kRenumberFrom: set below where wanted)
  return t;
}

}  // namespace

TEST_CASE("DomainMap: domains in blocks, depth counted to the nearest other domain, periodic") {
  const DomainMap map(16, 8, 2, 1);
  REQUIRE(map.domains() == 2);
  CHECK(map.domain_of(0) == 0);
  CHECK(map.domain_of(7) == 0);
  CHECK(map.domain_of(8) == 1);
  CHECK(map.domain_of(16 * 7 + 15) == 1);
  // Column 0 touches column 15 (the other domain, across the periodic edge): depth 0; column 3
  // lies 3 columns from column 15 and 4 from column 8.
  CHECK(map.depth_of(0) == 0);
  CHECK(map.depth_of(3) == 3);
  CHECK(map.depth_of(4) == 3);
  CHECK(map.depth_of(7) == 0);
  CHECK(map.private_cell(2));
  CHECK_FALSE(map.private_cell(1));
  // Uncut rows do not limit the depth.
  CHECK(map.depth_of(16 * 7 + 3) == 3);
  const DomainMap blocks(16, 16, 2, 2);
  CHECK(blocks.domains() == 4);
  CHECK(blocks.domain_of(16 * 8 + 8) == 3);
  CHECK(blocks.depth_of(16 * 3 + 4) == 3);
  CHECK(blocks.depth_of(16 * 1 + 4) == 1);
}

TEST_CASE("DomainMap: a domain narrower than its private core is refused, naming the key and the range") {
  try {
    DomainMap(20, 20, 4, 1);
    FAIL("no error");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK(what.find("domains_x = 4") != std::string::npos);
    CHECK(what.find("allowed 1 to 3") != std::string::npos);
  }
  CHECK_THROWS_AS(DomainMap(20, 20, 1, 0), std::invalid_argument);
}

TEST_CASE("Engine by domains: only the bulk box") {
  SceneParams column;  // the default scene, under a piston
  CHECK_THROWS_WITH(Engine(column, 0, scheduled(2, 1)), Catch::Contains("periodic bulk box only"));
  Engine e(domain_box(4096, 0.1), 0, scheduled(2, 2));
  CHECK(e.domains() == 4);
}

namespace {

// The tally's sums and counts, bit for bit.
void check_same_tally(const Tally& a, const Tally& b) {
  CHECK(a.pair == b.pair);
  CHECK(a.events == b.events);
  CHECK(a.tc_elastic == b.tc_elastic);
  CHECK(a.virial == b.virial);
  CHECK(a.loss_pair == b.loss_pair);
  CHECK(a.time == b.time);
}

}  // namespace

// The same start run sequentially under the time schedule and region by region: after every
// stretch the same state (hash over the disks by id, the clock, the counts), valid.
TEST_CASE("Engine by domains: the sequential trajectory, bit for bit, for every cut") {
  const double phi = GENERATE(0.1, 0.3);
  const int n = 4096;
  const SceneParams scene = domain_box(n, phi);
  EngineTuning plain = scheduled(1, 1);
  plain.renumber_every = 2 * n;  // the time schedule's renumbering, too
  struct Cut {
    int x, z;
    bool undo_always;
    int threads;
  };
  for (const Cut cut :
       {Cut{2, 1, false, 1}, Cut{2, 2, false, 1}, Cut{1, 4, false, 1}, Cut{4, 4, false, 1}, Cut{2, 2, true, 1},
        Cut{2, 1, false, 2}, Cut{4, 4, false, 2}, Cut{2, 2, true, 2}, Cut{4, 4, false, 3}}) {
    INFO("phi " << phi << ", domains " << cut.x << " x " << cut.z << (cut.undo_always ? ", undoing always" : "")
                << " on " << cut.threads << " threads");
    EngineTuning tuning = scheduled(cut.x, cut.z);
    tuning.renumber_every = 2 * n;
    tuning.undo_always = cut.undo_always;
    tuning.domain_threads = cut.threads;
    Engine regions(scene, 0, tuning);
    Engine reference(scene, 0, plain);
    REQUIRE(regions.state_hash() == reference.state_hash());
    regions.start_measuring(0, nullptr);
    reference.start_measuring(0, nullptr);
    double time = 0;
    for (int stretch = 0; stretch < 6; ++stretch) {
      time += 1.7;
      reference.advance_to(time - reference.time_offset());
      regions.advance_to(time - regions.time_offset());
      INFO("stretch " << stretch << ", t = " << time);
      REQUIRE(regions.counters().events == reference.counters().events);
      CHECK(regions.counters().pair == reference.counters().pair);
      CHECK(regions.counters().crossings == reference.counters().crossings);
      CHECK(regions.counters().stale == reference.counters().stale);
      CHECK(regions.epoch() == reference.epoch());
      CHECK(regions.renumberings() == reference.renumberings());
      REQUIRE(regions.state_hash() == reference.state_hash());
      REQUIRE_NOTHROW(regions.validate());
      // Measured, the collisions' sums in the sequential engine's order whichever thread ran them
      // (and whatever was undone): the same tally.
      regions.flush();
      reference.flush();
      check_same_tally(regions.tally(), reference.tally());
    }
    CHECK(regions.tally().virial > 0);
    CHECK(reference.epoch() >= 1);
    CHECK(reference.tau() > 5);
    const DomainStats& st = regions.domain_stats();
    CHECK(st.private_events > 0);
    CHECK(st.near_events > 0);
    // Undoing always undoes thousands of private events (of crossings, collisions and renewals)
    // and processes them again: the same trajectory all the same.
    if (cut.undo_always) CHECK(st.rolled_back > 1000);
    // 2 domains of 64 x 32 cells: their private cores (depth 2 and more) hold 60 x 32 of them.
    if (cut.x == 2 && cut.z == 1) CHECK(st.private_events > 3 * st.near_events);
  }
}

// step() by domains is the global order over the domains' calendars: the sequential trajectory
// event by event.
TEST_CASE("Engine by domains: step by step, the same events in the same order") {
  const SceneParams scene = domain_box(4096, 0.2);
  Engine sequential(scene, 0, scheduled(1, 1));
  Engine regions(scene, 0, scheduled(2, 2));
  for (int k = 0; k < 60000; ++k) {
    REQUIRE(regions.step());
    REQUIRE(sequential.step());
    if (k % 997 == 0) {
      REQUIRE(regions.last_event().time == sequential.last_event().time);
      REQUIRE(regions.last_event_body() == sequential.last_event_body());
    }
  }
  CHECK(regions.state_hash() == sequential.state_hash());
  // and region by region from there on
  regions.advance_to(regions.now() + 3);
  sequential.advance_to(sequential.now() + 3);
  CHECK(regions.state_hash() == sequential.state_hash());
  CHECK_NOTHROW(regions.validate());
}

TEST_CASE("DomainMap: a crossing is private when both its cells are") {
  const DomainMap map(16, 16, 2, 2);
  const int c = 16 * 2 + 2;  // column 2 and row 2 of 0..7: depth 2; column 1 and row 1 have depth 1
  REQUIRE(map.private_cell(c));
  CHECK(map.private_crossing(c, side_right));
  CHECK_FALSE(map.private_crossing(c, side_left));
  CHECK(map.private_crossing(c, side_up));
  CHECK_FALSE(map.private_crossing(c, side_down));
  CHECK_FALSE(map.private_crossing(16 * 2 + 1, side_right));  // from depth 1: not private
}

// The check of the threads at size: a box of 10^5 disks on 2 threads, validated about
// every 10^3 events over 10^6 events, ends in the sequential engine's state.
TEST_CASE("Engine by domains: 10^5 disks on 2 threads, validated every ~10^3 events for 10^6 events", "[validate]") {
  const SceneParams scene = domain_box(100000, 0.1);
  EngineTuning tuning = scheduled(2, 1);
  tuning.rebase_interval = 0;
  tuning.domain_threads = 2;
  Engine regions(scene, 0, tuning);
  EngineTuning plain = tuning;
  plain.domains_x = 1;
  plain.domain_threads = 1;
  Engine sequential(scene, 0, plain);
  // about 10^3 events per stretch: the event rate of the start (events per unit time) from a first stretch
  regions.advance_to(0.01);
  const double stretch = 0.01 * 1000.0 / static_cast<double>(std::max<std::uint64_t>(regions.counters().events, 1));
  int validations = 0;
  while (regions.counters().events < 1000000) {
    regions.advance_to(regions.now() + stretch);
    REQUIRE_NOTHROW(regions.validate());
    ++validations;
  }
  CHECK(validations > 500);
  sequential.advance_to(regions.now());
  CHECK(sequential.counters().events == regions.counters().events);
  CHECK(sequential.state_hash() == regions.state_hash());
}

// Inelastic under the TC model: the energy lost and the collisions made elastic, summed region by
// region on 2 threads with every undo forced, are the sequential engine's.
TEST_CASE("Engine by domains: an inelastic box measured, the sequential tally bit for bit") {
  SceneParams scene = domain_box(4096, 0.25);
  scene.alpha = 0.8;
  scene.tc = 0.05;
  EngineTuning tuning = scheduled(2, 2);
  tuning.undo_always = true;
  tuning.domain_threads = 2;
  Engine regions(scene, 0, tuning);
  Engine reference(scene, 0, scheduled(1, 1));
  regions.start_measuring(0, nullptr);
  reference.start_measuring(0, nullptr);
  for (double t : {0.5, 1.0, 1.5}) {
    regions.advance_to(t - regions.time_offset());
    reference.advance_to(t - reference.time_offset());
    REQUIRE(regions.state_hash() == reference.state_hash());
    check_same_tally(regions.tally(), reference.tally());
  }
  CHECK(regions.tally().loss_pair > 0);
  CHECK(regions.tally().tc_elastic > 0);
  CHECK(regions.domain_stats().rolled_back > 100);
}

// A checkpoint taken between windows (the domains' calendars written as one, the schedule's
// times with them) resumes on another number of threads, or sequentially under the schedule,
// on the same trajectory; a state of one schedule is refused by an engine of the other.
TEST_CASE("Engine by domains: a checkpoint resumes on the same trajectory, on any number of threads", "[checkpoint]") {
  const SceneParams scene = domain_box(4096, 0.2);
  EngineTuning tuning = scheduled(2, 1);
  tuning.renumber_every = 2 * 4096;
  tuning.domain_threads = 2;
  Engine regions(scene, 0, tuning);
  regions.advance_to(4.0);
  ArchiveWriter w;
  regions.serialize(w);
  regions.advance_to(9.0 - regions.time_offset());
  REQUIRE(regions.renumberings() >= 1);
  EngineTuning three = tuning;
  three.domains_x = 3;  // (a cut of its own: the trajectory is the same for every cut)
  three.domain_threads = 3;
  EngineTuning sequential = tuning;
  sequential.domains_x = 1;
  sequential.domain_threads = 1;
  for (const EngineTuning& t : {tuning, three, sequential}) {
    INFO("domains " << t.domains_x << " on " << t.domain_threads << " threads");
    ArchiveReader r(w.bytes().data(), w.bytes().size());
    std::unique_ptr<Engine> resumed = Engine::restore(scene, r, t);
    CHECK(resumed->domains() == t.domains_x);
    resumed->advance_to(9.0 - resumed->time_offset());
    CHECK(resumed->counters().events == regions.counters().events);
    CHECK(resumed->renumberings() == regions.renumberings());
    CHECK(resumed->state_hash() == regions.state_hash());
  }
  ArchiveReader r(w.bytes().data(), w.bytes().size());
  CHECK_THROWS_WITH(Engine::restore(scene, r), Catch::Contains("written under the time schedule"));
  Engine plain(scene, 0);
  ArchiveWriter pw;
  plain.serialize(pw);
  ArchiveReader pr(pw.bytes().data(), pw.bytes().size());
  CHECK_THROWS_WITH(Engine::restore(scene, pr, tuning), Catch::Contains("written without the time schedule"));
}

namespace {

// The brute-force oracle of the bulk box (periodic both ways): the earliest disk-disk
// collision from the positions read off the engine at now(), over every pair and each image
// its relative motion can reach before the earliest found with the nearest images.
struct PairPrediction {
  int a = -1, b = -1;
  double time = INFINITY;
};

PairPrediction bulk_oracle(const Engine& e) {
  const SceneParams& s = e.scene();
  const int n = s.n;
  const double d = s.diameter;
  std::vector<double> x(n), z(n), vx(n), vz(n);
  for (int i = 0; i < n; ++i) e.disk_at(i, e.now(), x[i], z[i], vx[i], vz[i]);
  PairPrediction best;
  auto images = [&](bool all_reachable) {
    const double horizon = best.time;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double dx0 = x[j] - x[i], dz0 = z[j] - z[i], ux = vx[j] - vx[i], uz = vz[j] - vz[i];
        auto range = [&](double offset, double speed, double period, int& lo, int& hi) {
          lo = -1;
          hi = 1;
          if (!all_reachable || !std::isfinite(horizon)) return;
          const double reach = std::fabs(speed) * horizon + d;
          lo = static_cast<int>(std::floor((-offset - reach) / period)) - 1;
          hi = static_cast<int>(std::ceil((-offset + reach) / period)) + 1;
        };
        int xlo, xhi, zlo, zhi;
        range(dx0, ux, s.width, xlo, xhi);
        range(dz0, uz, s.height, zlo, zhi);
        for (int ix = xlo; ix <= xhi; ++ix)
          for (int iz = zlo; iz <= zhi; ++iz) {
            const double dx = dx0 + ix * s.width, dz = dz0 + iz * s.height;
            const double a = ux * ux + uz * uz, b = dx * ux + dz * uz, c = dx * dx + dz * dz - d * d;
            if (b >= 0) continue;
            const double disc = b * b - a * c;
            if (disc <= 0) continue;
            const double dt = (-b - std::sqrt(disc)) / a;
            if (dt >= 0 && dt < best.time) best = {i, j, dt};
          }
      }
  };
  images(false);
  images(true);
  best.time += e.now();
  return best;
}

}  // namespace

// Region by region on 2 threads (2 x 2 domains, rebases inside), stretch by stretch: no disk-
// disk collision before the oracle's next one, and just after it exactly one more, of the
// oracle's two disks at the oracle's time (their clocks).
TEST_CASE("Engine by domains on 2 threads: the next collision as a brute-force oracle predicts it", "[oracle]") {
  const SceneParams scene = domain_box(256, 0.25);
  EngineTuning tuning = scheduled(2, 2);
  tuning.domain_threads = 2;
  tuning.rebase_interval = 0.9;
  Engine e(scene, 0, tuning);
  REQUIRE(e.domains() == 4);
  e.advance_to(2.0);  // leave the start
  double worst = 0;
  for (int compared = 0; compared < 1500; ++compared) {
    const PairPrediction p = bulk_oracle(e);
    REQUIRE(p.a >= 0);
    const double at = e.time_offset() + p.time;  // absolute
    const double margin = 1e-9 * std::max(1.0, std::fabs(p.time));
    const std::uint64_t pairs = e.counters().pair;
    e.advance_to(at - margin - e.time_offset());
    INFO("collision " << compared << ": the oracle's (" << p.a << ", " << p.b << ") at " << at);
    REQUIRE(e.counters().pair == pairs);
    e.advance_to(at + margin - e.time_offset());
    REQUIRE(e.counters().pair == pairs + 1);
    for (int id : {p.a, p.b}) {
      const double clock = e.time_offset() + e.disk_state(id).t;
      worst = std::max(worst, std::fabs(clock - at) / std::max(1.0, std::fabs(at)));
      REQUIRE(std::fabs(clock - at) <= 2 * margin);
    }
  }
  CHECK(worst < 1e-9);
  CHECK(e.epoch() >= 2);
  CHECK(e.domain_stats().near_events > 100);
}

// Each domain's calendar holds its own bodies only (core/engine/domain_calendar.hpp): the
// domains' memory stays about the sequential engine's whatever their number. (A calendar of
// every body per domain, as before, took 294 / 419 / 667 bytes per disk at 2 / 4 / 8 domains
// against 232 sequentially, at 2 x 10^5 disks.)
TEST_CASE("Engine by domains: 8 domains take about the memory of one calendar", "[engine]") {
  const SceneParams s = domain_box(40000, 0.1);
  Engine sequential(s, 0, scheduled(1, 1));
  Engine eight(s, 0, scheduled(8, 1));
  REQUIRE(eight.domains() == 8);
  sequential.advance_to(0.5);
  eight.advance_to(0.5);
  REQUIRE(eight.state_hash() == sequential.state_hash());
  const double per_disk = static_cast<double>(sequential.memory_bytes()) / s.n;
  const double per_disk_eight = static_cast<double>(eight.memory_bytes()) / s.n;
  INFO("bytes per disk: sequential " << per_disk << ", 8 domains " << per_disk_eight);
  CHECK(per_disk_eight < 1.15 * per_disk);
}
