#include "core/pair_scan.hpp"

#include <atomic>
#include <cmath>
#include <limits>

namespace vp {

namespace {

// The count rounded up to whole vectors (PartnerBatch::kLanes): the lanes past the count hold
// harmless values (PartnerBatch::pad) and their results are ignored. Without this, small
// batches spend most of their time in the compiler's scalar remainder loop.
[[gnu::always_inline]] inline int padded_count(const PartnerBatch& b) {
  return (b.count + PartnerBatch::kLanes - 1) / PartnerBatch::kLanes * PartnerBatch::kLanes;
}

// Partner k moved to `now` (Engine::disk_at's arithmetic).
[[gnu::always_inline]] inline void partner_now(const ScanOrigin& o, const PartnerBatch& b, int k, double& x, double& z,
                                               double& vx, double& vz) {
  const double dt = o.now - b.t[k];
  x = b.x[k] + b.vx[k] * dt;
  z = b.z[k] + b.vz[k] * dt - 0.5 * o.gravity * dt * dt;
  vx = b.vx[k];
  vz = b.vz[k] - o.gravity * dt;
}

// disk_disk_time's two rejections (receding: b >= 0; missing: disc <= 0 unless overlapped),
// with its operations.
[[gnu::always_inline]] inline void pair_body(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out) {
  const int n = padded_count(b);
  const double d = o.diameter;
  for (int k = 0; k < n; ++k) {
    double x, z, vx, vz;
    partner_now(o, b, k, x, z, vx, vz);
    const double dx = x + b.sx[k] - o.x, dz = z + b.sz[k] - o.z, dvx = vx - o.vx, dvz = vz - o.vz;
    const double ahead = dx * dvx + dz * dvz;
    const double v2 = dvx * dvx + dvz * dvz;
    const double excess = dx * dx + dz * dz - d * d;
    const double cross = dx * dvz - dz * dvx;
    const double disc = v2 * d * d - cross * cross;
    out[k] = (ahead < 0 && (excess <= 0 || disc > 0)) ? 1 : 0;
  }
}

// The first step of disk_disk_time_periodic_x, the one that rejects nearly every partner:
// 1 where the scalar solver might find a contact (it then runs on that partner alone), 0
// where it certainly returns kNever (no relative motion; or steep motion whose nearest image
// line passes d or more away, or lies behind). The same operations as the solver, so the
// filter never drops a contact the solver would find.
[[gnu::always_inline]] inline void periodic_body(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out) {
  const int n = padded_count(b);
  const double d = o.diameter, period = o.period;
  for (int k = 0; k < n; ++k) {
    double x, z, vx, vz;
    partner_now(o, b, k, x, z, vx, vz);
    const double dx = x - o.x, dz = z + b.sz[k] - o.z, ux = vx - o.vx, uz = vz - o.vz;
    const double speed2 = ux * ux + uz * uz;
    const double cross0 = dx * uz - dz * ux;
    const double d2v2 = d * d * speed2;
    const bool steep = 4 * d2v2 < period * period * uz * uz;
    const double centre = -cross0 / (period * uz);
    const bool near = std::fabs(centre) < 1e15;
    const double image = std::trunc(centre + std::copysign(0.5, centre));
    const double cross = cross0 + image * period * uz;
    const double ahead = (dx + image * period) * ux + dz * uz;  // disk_disk_time's b for that image
    const bool miss = speed2 == 0 || (steep && (!near || cross * cross >= d2v2 || ahead >= 0));
    out[k] = miss ? 0 : 1;
  }
}

void pair_generic(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out) { pair_body(o, b, out); }
void periodic_generic(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out) { periodic_body(o, b, out); }

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VP_HAVE_AVX2_BUILD 1
[[gnu::target("avx2")]] void pair_avx2(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out) {
  pair_body(o, b, out);
}
[[gnu::target("avx2")]] void periodic_avx2(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out) {
  periodic_body(o, b, out);
}
bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
#else
#define VP_HAVE_AVX2_BUILD 0
bool cpu_has_avx2() { return false; }
#endif

std::atomic<bool> force_generic{false};
const bool have_avx2 = cpu_has_avx2();

bool use_avx2() { return have_avx2 && !force_generic.load(std::memory_order_relaxed); }

}  // namespace

void pair_candidates(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out) {
#if VP_HAVE_AVX2_BUILD
  if (use_avx2()) return pair_avx2(o, b, out);
#endif
  pair_generic(o, b, out);
}

void periodic_x_candidates(const ScanOrigin& o, const PartnerBatch& b, std::uint64_t* out) {
#if VP_HAVE_AVX2_BUILD
  if (use_avx2()) return periodic_avx2(o, b, out);
#endif
  periodic_generic(o, b, out);
}

const char* pair_scan_isa() { return use_avx2() ? "avx2" : "generic"; }
void pair_scan_force_generic(bool generic) { force_generic = generic; }

}  // namespace vp
