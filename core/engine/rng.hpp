// Seeded random numbers with output fixed by this code, not by the standard library's
// implementation-defined distributions, so a seed means the same run on every build.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/engine/portable_math.hpp"

namespace vp {

inline std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// xoshiro256** (Blackman and Vigna): fast, small state, passes BigCrush.
class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t x = seed ^ (0xd1b54a32d192ed03ULL * (stream + 1));
    for (auto& w : s_) w = splitmix64(x);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in (0, 1]: safe under a logarithm.
  double uniform_open0() { return static_cast<double>((next() >> 11) + 1) * 0x1.0p-53; }
  // Standard normal by Marsaglia's polar method, from + - * /, sqrt and portable_log only, so a
  // seed gives the same numbers on every build (Box-Muller's log and cos differ between C
  // libraries in their last bits). A point uniform in the square, kept once inside the unit
  // disk (pi/4 of the time); one value per call, the pair's second dropped.
  double normal() {
    for (;;) {
      const double u = 2 * uniform() - 1, v = 2 * uniform() - 1;
      const double s = u * u + v * v;
      if (s < 1 && s > 0) return u * std::sqrt(-2 * portable_log(s) / s);
    }
  }
  // The speed off a thermal wall along its normal, in units of the wall's sqrt(T/m): the
  // flux-weighted Maxwellian v exp(-v^2/2), by inversion.
  double wall_normal_speed() { return std::sqrt(-2 * portable_log(uniform_open0())); }
  const std::uint64_t* state() const { return s_; }
  void set_state(const std::uint64_t* s) {
    for (int k = 0; k < 4; ++k) s_[k] = s[k];
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace vp
