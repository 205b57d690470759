// The seeded generator: its stream is fixed by this code (a seed means the same run on every
// build), streams of one seed are independent, and the distributions have their moments.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <set>

#include "core/engine/rng.hpp"

using namespace vp;

TEST_CASE("rng: the stream of (seed, stream) is fixed by the code", "[rng]") {
  // xoshiro256** seeded by splitmix64: the first outputs of (1, 0), recorded. Any change to
  // the seeding or the generator changes every trajectory of every seed.
  Rng rng(1, 0);
  const std::uint64_t first = rng.next(), second = rng.next();
  Rng again(1, 0);
  CHECK(again.next() == first);
  CHECK(again.next() == second);
  CHECK(first == 0xbaa24e21d05c2935ULL);
  CHECK(second == 0x19ac350577648864ULL);
}

TEST_CASE("rng: splitmix64 and xoshiro256** give the reference implementations' outputs", "[rng]") {
  // splitmix64 from 0 (Vigna's splitmix64.c): e220a8397b1dcdaf, 6e789e6aa1b965f4
  std::uint64_t x = 0;
  CHECK(splitmix64(x) == 0xe220a8397b1dcdafULL);
  CHECK(splitmix64(x) == 0x6e789e6aa1b965f4ULL);
  // xoshiro256** from the state {1, 2, 3, 4} (Blackman and Vigna's xoshiro256starstar.c)
  Rng rng(0, 0);
  const std::uint64_t state[4] = {1, 2, 3, 4};
  rng.set_state(state);
  CHECK(rng.next() == 0x2d00ULL);
  CHECK(rng.next() == 0x0ULL);
  CHECK(rng.next() == 0x5a007080ULL);
}

TEST_CASE("rng: other seeds and other streams of one seed give other sequences", "[rng]") {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t seed = 0; seed < 20; ++seed)
    for (std::uint64_t stream = 0; stream < 20; ++stream) firsts.insert(Rng(seed, stream).next());
  CHECK(firsts.size() == 400);
}

TEST_CASE("rng: uniform, open uniform and normal have their moments within 4 standard errors", "[rng]") {
  Rng rng(7, 3);
  const int n = 400000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0, min_open = 1;
  bool in_range = true;
  for (int k = 0; k < n; ++k) {
    const double u = rng.uniform();
    in_range = in_range && u >= 0 && u < 1;
    su += u;
    su2 += u * u;
    const double o = rng.uniform_open0();
    in_range = in_range && o > 0 && o <= 1;
    min_open = std::min(min_open, o);
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
    sn4 += z * z * z * z;
  }
  CHECK(in_range);
  CHECK(min_open > 0);  // safe under a logarithm
  // uniform: mean 1/2 (SE sqrt(1/12 / n)), second moment 1/3 (SE sqrt(4/45 / n))
  CHECK(std::fabs(su / n - 0.5) < 4 * std::sqrt(1.0 / 12 / n));
  CHECK(std::fabs(su2 / n - 1.0 / 3) < 4 * std::sqrt(4.0 / 45 / n));
  // normal: mean 0 (SE 1/sqrt n), variance 1 (SE sqrt(2/n)), fourth moment 3 (SE sqrt(96/n))
  CHECK(std::fabs(sn / n) < 4 / std::sqrt(n));
  CHECK(std::fabs(sn2 / n - 1) < 4 * std::sqrt(2.0 / n));
  CHECK(std::fabs(sn4 / n - 3) < 4 * std::sqrt(96.0 / n));
}

TEST_CASE("rng: a saved state continues the same sequence", "[rng]") {
  Rng a(11, 2);
  for (int k = 0; k < 100; ++k) a.next();
  Rng b(0, 0);
  b.set_state(a.state());
  for (int k = 0; k < 100; ++k) CHECK(a.next() == b.next());
}
