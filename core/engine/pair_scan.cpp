#include "core/engine/pair_scan.hpp"

#include <atomic>
#include <cmath>
#include <limits>

namespace vp {

namespace {

// kBit[k] = 1 << k: a table, so the mask is an OR of loaded values, which vectorises (a shift
// by the lane index does not). kFirst[c] = bits 0 .. c-1 (c <= 64): the filters work in whole
// vectors, and the lanes past the count (padding) must not reach a caller.
struct BitTables {
  std::uint64_t bit[64];
  std::uint64_t first[65];
  constexpr BitTables() : bit(), first() {
    for (int k = 0; k < 64; ++k) bit[k] = std::uint64_t{1} << k;
    for (int c = 0; c < 64; ++c) first[c] = bit[c] - 1;
    first[64] = ~std::uint64_t{0};
  }
};
constexpr BitTables kBits;
constexpr const std::uint64_t* kBit = kBits.bit;
constexpr const std::uint64_t* kFirst = kBits.first;

// Partner k moved to `now` (Engine::disk_at's arithmetic). Without gravity (the bulk box)
// the fall terms are zeros and are left out: the same values, a sixth fewer operations.
template <bool kFall = true>
[[gnu::always_inline]] inline void partner_now(const ScanOrigin& o, const PartnerStates& p, int k, double& x, double& z,
                                               double& vx, double& vz) {
  const double dt = o.now - p.t[k];
  x = p.x[k] + p.vx[k] * dt;
  vx = p.vx[k];
  if constexpr (kFall) {
    z = p.z[k] + p.vz[k] * dt - 0.5 * o.gravity * dt * dt;
    vz = p.vz[k] - o.gravity * dt;
  } else {
    z = p.z[k] + p.vz[k] * dt;
    vz = p.vz[k];
  }
}

// disk_disk_time's two rejections (receding: b >= 0; missing: disc <= 0 unless overlapped),
// with its operations.
// `Shift` is a pointer to per-partner shifts or a One (the same shift for all).
struct One {
  double value;
  double operator[](int) const { return value; }
};
template <bool kFall, class Shift>
[[gnu::always_inline]] inline std::uint64_t pair_body(const ScanOrigin& o, const PartnerStates& p, Shift shift_x,
                                                      Shift shift_z) {
  // whole vectors: without that, small cells spend most of their time in the remainder loop
  const int n = PartnerStates::padded(p.count);
  std::uint64_t mask = 0;
  const double d = o.diameter;
  for (int k = 0; k < n; ++k) {
    double x, z, vx, vz;
    partner_now<kFall>(o, p, k, x, z, vx, vz);
    const double dx = x + shift_x[k] - o.x, dz = z + shift_z[k] - o.z, dvx = vx - o.vx, dvz = vz - o.vz;
    const double ahead = dx * dvx + dz * dvz;
    const double v2 = dvx * dvx + dvz * dvz;
    const double excess = dx * dx + dz * dz - d * d;
    const double cross = dx * dvz - dz * dvx;
    const double disc = v2 * d * d - cross * cross;
    const bool may_hit = (ahead < 0) & ((excess <= 0) | (disc > 0));  // bitwise: no masked loads
    mask |= kBit[k] & (0 - static_cast<std::uint64_t>(may_hit));
  }
  return mask & kFirst[p.count];
}

// The first step of disk_disk_time_periodic_x, the one that rejects nearly every partner:
// 1 where the scalar solver might find a contact (it then runs on that partner alone), 0
// where it certainly returns kNever (no relative motion; or steep motion whose nearest image
// line passes d or more away, or lies behind). The same operations as the solver, so the
// filter never drops a contact the solver would find.
[[gnu::always_inline]] inline std::uint64_t periodic_body(const ScanOrigin& o, const PartnerStates& p) {
  // whole vectors: without that, small cells spend most of their time in the remainder loop
  const int n = PartnerStates::padded(p.count);
  std::uint64_t mask = 0;
  const double d = o.diameter, period = o.period;
  for (int k = 0; k < n; ++k) {
    double x, z, vx, vz;
    partner_now(o, p, k, x, z, vx, vz);
    const double dx = x - o.x, dz = z - o.z, ux = vx - o.vx, uz = vz - o.vz;
    const double speed2 = ux * ux + uz * uz;
    const double cross0 = dx * uz - dz * ux;
    const double d2v2 = d * d * speed2;
    const bool steep = 4 * d2v2 < period * period * uz * uz;
    const double centre = -cross0 / (period * uz);
    const bool near = std::fabs(centre) < 1e15;
    const double image = std::trunc(centre + std::copysign(0.5, centre));
    const double cross = cross0 + image * period * uz;
    const double ahead = (dx + image * period) * ux + dz * uz;  // disk_disk_time's b for that image
    // Bitwise, not short-circuit: the partners' positions are then plain (not masked) vector loads.
    const bool miss = (speed2 == 0) | (steep & (!near | (cross * cross >= d2v2) | (ahead >= 0)));
    mask |= kBit[k] & (0 - static_cast<std::uint64_t>(!miss));  // a plain load and an AND, not a masked load
  }
  return mask & kFirst[p.count];
}

// periodic_body over up to three rows, their masks side by side.
[[gnu::always_inline]] inline std::uint64_t rows_body(const ScanOrigin& o, const PartnerStates* rows, int row_count,
                                                      int* first) {
  std::uint64_t survivors = 0;
  for (int r = 0, base = 0; r < row_count; ++r) {
    first[r] = base;
    if (base < 64) survivors |= periodic_body(o, rows[r]) << base;
    base += rows[r].count;
  }
  return survivors;
}

// pair_body with or without the fall terms (o.gravity is 0 exactly only where no gravity acts
// at all); inlined into each build below.
template <class Shift>
[[gnu::always_inline]] inline std::uint64_t pair_any(const ScanOrigin& o, const PartnerStates& p, Shift shift_x,
                                                     Shift shift_z) {
  return o.gravity == 0 ? pair_body<false>(o, p, shift_x, shift_z) : pair_body<true>(o, p, shift_x, shift_z);
}

std::uint64_t pair_generic(const ScanOrigin& o, const PartnerStates& p, const double* sx, const double* sz) {
  return pair_any(o, p, sx, sz);
}
std::uint64_t shifted_generic(const ScanOrigin& o, const PartnerStates& p, double sx, double sz) {
  return pair_any(o, p, One{sx}, One{sz});
}
std::uint64_t periodic_generic(const ScanOrigin& o, const PartnerStates& p) {
  return periodic_body(o, p);
}
std::uint64_t rows_generic(const ScanOrigin& o, const PartnerStates* rows, int n, int* first) {
  return rows_body(o, rows, n, first);
}

// Builds of the same loops for wider vectors, chosen once by what the CPU has. (An AVX-512
// build measured 8% slower than AVX2 on the development machine's Xeon: rows of 8 to 24
// partners fill few 8-lane vectors.)
enum class Isa { generic, avx2 };

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VP_HAVE_X86_BUILDS 1
[[gnu::target("avx2")]] std::uint64_t pair_avx2(const ScanOrigin& o, const PartnerStates& p, const double* sx,
                                                const double* sz) {
  return pair_any(o, p, sx, sz);
}
[[gnu::target("avx2")]] std::uint64_t shifted_avx2(const ScanOrigin& o, const PartnerStates& p, double sx, double sz) {
  return pair_any(o, p, One{sx}, One{sz});
}
[[gnu::target("avx2")]] std::uint64_t periodic_avx2(const ScanOrigin& o, const PartnerStates& p) {
  return periodic_body(o, p);
}
[[gnu::target("avx2")]] std::uint64_t rows_avx2(const ScanOrigin& o, const PartnerStates* rows, int n, int* first) {
  return rows_body(o, rows, n, first);
}
Isa best_isa() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) return Isa::avx2;
  return Isa::generic;
}
#else
#define VP_HAVE_X86_BUILDS 0
Isa best_isa() {
  return Isa::generic;
}
#endif

const Isa available = best_isa();
std::atomic<int> forced{-1};  // tests: a build to use instead (-1: the best available)

Isa isa() {
  const int f = forced.load(std::memory_order_relaxed);
  return f < 0 ? available : static_cast<Isa>(f);
}

}  // namespace

std::uint64_t pair_candidates(const ScanOrigin& o, const PartnerStates& p, const double* shift_x,
                              const double* shift_z) {
  switch (isa()) {
#if VP_HAVE_X86_BUILDS
    case Isa::avx2:
      return pair_avx2(o, p, shift_x, shift_z);
#endif
    default:
      return pair_generic(o, p, shift_x, shift_z);
  }
}

std::uint64_t pair_candidates_shifted(const ScanOrigin& o, const PartnerStates& p, double shift_x, double shift_z) {
  switch (isa()) {
#if VP_HAVE_X86_BUILDS
    case Isa::avx2:
      return shifted_avx2(o, p, shift_x, shift_z);
#endif
    default:
      return shifted_generic(o, p, shift_x, shift_z);
  }
}

std::uint64_t periodic_x_candidates(const ScanOrigin& o, const PartnerStates& p) {
  switch (isa()) {
#if VP_HAVE_X86_BUILDS
    case Isa::avx2:
      return periodic_avx2(o, p);
#endif
    default:
      return periodic_generic(o, p);
  }
}

std::uint64_t periodic_x_candidates_rows(const ScanOrigin& o, const PartnerStates* rows, int row_count, int* first) {
  switch (isa()) {
#if VP_HAVE_X86_BUILDS
    case Isa::avx2:
      return rows_avx2(o, rows, row_count, first);
#endif
    default:
      return rows_generic(o, rows, row_count, first);
  }
}

const char* pair_scan_isa() {
  switch (isa()) {
    case Isa::avx2:
      return "avx2";
    default:
      return "generic";
  }
}

int pair_scan_builds() {
  return static_cast<int>(available) + 1;
}
void pair_scan_force_build(int build) {
  forced = build < 0 || build > static_cast<int>(available) ? -1 : build;
}

}  // namespace vp
