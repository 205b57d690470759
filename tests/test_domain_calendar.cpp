// Domains' calendars (core/engine/domain_calendar.hpp) against one calendar of every body:
// bodies moving between domains, held only while their times are finite, must pop in the
// order the one calendar gives them, ties included (to the lower body, not the lower slot).
#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/engine/domain_calendar.hpp"
#include "core/engine/event_queue.hpp"
#include "core/engine/rng.hpp"

using namespace vp;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Domains {
  std::vector<std::int32_t> slot_of;
  std::vector<DomainCalendar> calendars;
  std::vector<int> domain_of;  // each body's domain
  Domains(int bodies, int domains, int expected) : slot_of(bodies, -1), calendars(domains), domain_of(bodies, 0) {
    for (DomainCalendar& c : calendars) c.reset(&slot_of, expected);
  }
  // The first (time, body) over the domains, as Engine::global_head takes it.
  std::pair<double, int> head() const {
    std::pair<double, int> best{kInf, std::numeric_limits<int>::max()};
    for (const DomainCalendar& c : calendars) best = std::min(best, std::make_pair(c.top_time(), c.top()));
    return best;
  }
};

}  // namespace

TEST_CASE("domain calendars: the one calendar's order, ties to the lower body, as bodies move", "[queue]") {
  const int bodies = 300, domains = 4;
  EventQueue one;
  one.reset(bodies);
  Domains d(bodies, domains, 8);  // room for 8 each: the calendars must grow
  std::vector<double> times(bodies, kInf);
  Rng rng(5, 0);
  double front = 0;
  long ties = 0, moves = 0;
  for (int k = 0; k < 40000; ++k) {
    const int body = static_cast<int>(rng.next() % bodies);
    double t = front + 10 * rng.uniform();
    const std::uint64_t kind = rng.next() % 10;
    if (kind == 0) t = kInf;                        // let go
    if (kind == 1) t = times[rng.next() % bodies];  // a tie with another body (or never)
    if (kind == 1 && t < kInf) ++ties;
    if (kind == 2) {  // the body moves to another domain: the old one lets it go first
      const int to = static_cast<int>(rng.next() % domains);
      if (to != d.domain_of[body]) {
        d.calendars[static_cast<std::size_t>(d.domain_of[body])].update(body, kInf);
        d.domain_of[body] = to;
        ++moves;
      }
    }
    times[body] = t;
    one.update(body, t);
    d.calendars[static_cast<std::size_t>(d.domain_of[body])].update(body, t);
    if (kind == 3 && one.top_time() < kInf) {  // pop the front, as an event loop does
      front = one.top_time();
    }
    REQUIRE(one.check());
    const auto head = d.head();
    REQUIRE(head.first == one.top_time());
    if (head.first < kInf) REQUIRE(head.second == one.top());
    if (k % 997 == 0) {
      for (const DomainCalendar& c : d.calendars) REQUIRE(c.check());
      for (int b = 0; b < bodies; ++b)
        for (int c = 0; c < domains; ++c)
          REQUIRE(d.calendars[static_cast<std::size_t>(c)].time_of(b) ==
                  (c == d.domain_of[b] ? times[static_cast<std::size_t>(b)] : kInf));
    }
  }
  CHECK(ties > 1000);
  CHECK(moves > 1000);
  int held = 0;
  for (const DomainCalendar& c : d.calendars) held += c.held();
  int finite = 0;
  for (double t : times) finite += t < kInf;
  CHECK(held == finite);  // a body at never holds no slot
}

TEST_CASE("domain calendars: renamed bodies keep their times and take their new names' ties", "[queue]") {
  const int bodies = 64;
  Domains d(bodies, 2, 4);
  std::vector<double> times(bodies);
  for (int b = 0; b < bodies; ++b) {
    times[b] = static_cast<double>(b % 8);  // eight bodies at each time: ties everywhere
    d.domain_of[b] = b % 2;
    d.calendars[static_cast<std::size_t>(b % 2)].update(b, times[b]);
  }
  // body b becomes new_of_old[b] (a reversal); the shared places are cleared first
  std::vector<int> new_of_old(bodies);
  for (int b = 0; b < bodies; ++b) new_of_old[b] = bodies - 1 - b;
  std::fill(d.slot_of.begin(), d.slot_of.end(), -1);
  for (DomainCalendar& c : d.calendars) c.rename(new_of_old);
  for (const DomainCalendar& c : d.calendars) REQUIRE(c.check());
  // time 0 is held by old bodies 0, 8, ..., 56, now 63, 55, ..., 7: the lowest new name is 7
  const auto head = d.head();
  CHECK(head.first == 0);
  CHECK(head.second == 7);
  for (int b = 0; b < bodies; ++b)
    CHECK(d.calendars[static_cast<std::size_t>(b % 2)].time_of(new_of_old[b]) == times[b]);
  // and each calendar's slots are in its bodies' new order
  for (const DomainCalendar& c : d.calendars) {
    int last = -1;
    for (int body = 0; body < bodies; ++body) {
      if (!c.holds(body)) continue;
      CHECK(d.slot_of[static_cast<std::size_t>(body)] > last);
      last = d.slot_of[static_cast<std::size_t>(body)];
    }
  }
}
