// The event calendar against a brute-force minimum: whatever the times (ties, never, far
// tails, times before the current front), top() is the least (time, slot) and the
// bookkeeping holds.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "core/engine/event_queue.hpp"
#include "core/engine/rng.hpp"

using namespace vp;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The least (time, slot) by brute force.
int least(const std::vector<double>& times) {
  int best = 0;
  for (int s = 1; s < static_cast<int>(times.size()); ++s)
    if (times[s] < times[best]) best = s;
  return best;
}

void expect_top(const EventQueue& q, const std::vector<double>& times) {
  REQUIRE(q.check());
  const int s = least(times);
  if (times[s] == kInf) {
    REQUIRE(q.top_time() == kInf);
  } else {
    REQUIRE(q.top() == s);
    REQUIRE(q.top_time() == times[s]);
  }
}

// Hands serialize() a list of times, as a checkpoint reader would.
struct TimesReader {
  static constexpr bool reading = true;
  std::vector<double> times;
  void io(std::vector<double>& v) { v = times; }
};

}  // namespace

TEST_CASE("event queue: random updates of every kind", "[queue]") {
  const int slots = 200;
  EventQueue q;
  q.reset(slots);
  std::vector<double> times(slots, kInf);
  expect_top(q, times);
  Rng rng(3, 0);
  double front = 0;
  for (int k = 0; k < 20000; ++k) {
    const int slot = static_cast<int>(rng.next() % slots);
    double t;
    switch (rng.next() % 8) {
      case 0:
        t = kInf;
        break;
      case 1:
        t = front;
        break;  // a tie with the front
      case 2:
        t = front + 1e9 * rng.uniform();
        break;  // far beyond the ring
      case 3:
        t = times[least(times)];
        break;  // a tie with the top
      case 4:
        t = front - rng.uniform();
        break;  // before the current bucket
      default:
        t = front + -std::log(rng.uniform_open0());
        break;  // the usual horizon
    }
    if (t == kInf && k % 3) t = front + 1;
    q.update(slot, t);
    times[slot] = t;
    expect_top(q, times);
    if (k % 997 == 0) {
      q.rebuild();
      expect_top(q, times);
    }
    if (k % 50 == 0 && times[least(times)] < kInf) front = times[least(times)];
  }
}

TEST_CASE("event queue: an event loop runs through many years of the ring", "[queue]") {
  // The top body is predicted again ahead (as the engine does), now and then a far one; the
  // popped times never go back and always equal the brute-force minimum.
  const int slots = 64;
  EventQueue q;
  q.reset(slots);
  std::vector<double> times(slots);
  Rng rng(5, 0);
  for (int s = 0; s < slots; ++s) q.update(s, times[s] = -std::log(rng.uniform_open0()));
  q.rebuild();
  double last = -kInf;
  for (int k = 0; k < 200000; ++k) {
    const int s = q.top();
    const double t = q.top_time();
    REQUIRE(s == least(times));
    REQUIRE(t >= last);
    last = t;
    const double ahead = k % 1000 == 0 ? 1e4 : (k % 7 == 0 ? 0.0 : -std::log(rng.uniform_open0()));
    q.update(s, times[s] = t + ahead);
    REQUIRE(q.check());
  }
  REQUIRE(q.check());
}

TEST_CASE("event queue: degenerate widths stay correct", "[queue]") {
  for (double spread : {0.0, 1e-300, 1e-12, 1.0, 1e12}) {
    INFO("spread " << spread);
    const int slots = 100;
    EventQueue q;
    q.reset(slots);
    std::vector<double> times(slots);
    for (int s = 0; s < slots; ++s) q.update(s, times[s] = 5 + spread * (s % 7));
    q.rebuild();
    expect_top(q, times);
    Rng rng(7, 0);
    for (int k = 0; k < 3000; ++k) {
      const int s = q.top();
      q.update(s, times[s] = q.top_time() + spread * rng.uniform() * 3);
      expect_top(q, times);
    }
  }
}

TEST_CASE("event queue: times read from a checkpoint are rebuilt and checked", "[queue]") {
  EventQueue r;
  TimesReader bad{{3, 2, 1, std::nan(""), 5, 6, 7, 8, 9, 10}};
  r.serialize(bad);
  REQUIRE_FALSE(r.consistent(10));
  TimesReader good{{3, 2, 1, 4, 5, 6, 7, 8, 9, kInf}};
  r.serialize(good);
  REQUIRE(r.consistent(10));
  REQUIRE(r.top() == 2);
  REQUIRE(r.top_time() == 1);
  REQUIRE_FALSE(r.consistent(11));
}

TEST_CASE("event queue: far events predicted again and again keep the overflow's index small", "[queue]") {
  // Slots 1..99 at times of order 1 set the width; slot 0 is moved over and over among times
  // far beyond the ring (the overflow). Each move leaves a stale entry in the overflow's index:
  // it must stay bounded by the live overflow, not grow with the number of moves.
  EventQueue q;
  q.reset(100);
  Rng rng(3, 0);
  for (int s = 1; s < 100; ++s) q.update(s, rng.uniform());
  q.rebuild();
  q.update(0, 1e9);
  const std::size_t bytes = q.memory_bytes();
  for (int k = 0; k < 100000; ++k) q.update(0, 1e9 + rng.uniform() * 1e9);
  CHECK(q.memory_bytes() < bytes + 4096);
  CHECK(q.check());
  CHECK(q.top() != 0);  // the far event is not the earliest
  for (int s = 1; s < 100; ++s) q.update(s, kInf);
  CHECK(q.top() == 0);  // and is found once it is the only one left
}

TEST_CASE("event queue: slots placed again and again within the ring keep its size bounded", "[queue]") {
  // Slot 0 moved 10^5 times among buckets ahead of every other event (never poured meanwhile):
  // the queue must not grow with the number of moves (a calendar whose bucket lists are only
  // appended to, with stale entries, would unless it drops them), and every move is checked.
  EventQueue q;
  q.reset(100);
  Rng rng(11, 0);
  for (int s = 1; s < 100; ++s) q.update(s, 1 + rng.uniform());
  q.rebuild();
  const std::size_t bytes = q.memory_bytes();
  for (int k = 0; k < 100000; ++k) {
    q.update(0, 2 + 10 * rng.uniform());  // within the ring's span, later than every other slot
    if (k % 1000 == 0) REQUIRE(q.check());
  }
  CHECK(q.memory_bytes() < bytes + 8192);
  CHECK(q.check());
  // and the events still come out in order, slot 0 last
  double last = -kInf;
  for (int k = 0; k < 99; ++k) {
    REQUIRE(q.top() != 0);
    REQUIRE(q.top_time() >= last);
    last = q.top_time();
    q.update(q.top(), kInf);
  }
  CHECK(q.top() == 0);
}
