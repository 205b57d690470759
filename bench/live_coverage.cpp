// Do the live readouts' errors cover the truth? 16 seeds of the equilibrium preset after its
// transient, at 800 .. 12800 collisions per particle: how many show an error, and how many of
// those lie within 1 and 2 errors of the truth (68% and 95% of them for honest errors; the
// binomial spread of 16 is about 2 and 1 seeds), for T_P/T_L (exactly 1 there) and, given
// their values from a long run (bench/live_coverage.sh), L* and sigma*_Z.
// Writes bench/results/live_coverage.csv (one row per seed, time and readout).
//   build/bench/vibropiston_bench_live_coverage [SEEDS [L_STAR SIGMA_STAR]]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/measure/live.hpp"
#include "core/measure/live_controls.hpp"

using namespace vp;

namespace {

struct Readout {
  const char* name;
  double truth;  // NaN: not checked
  LiveEstimate (*of)(const LiveSimulation&, double unit);
  std::vector<int> shown, within1, within2;
};

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 16;
  const double nan = std::nan("");
  const std::vector<double> marks = {800, 1600, 3200, 6400, 12800};
  std::vector<Readout> readouts = {
      {"T_P/T_L", 1, [](const LiveSimulation& l, double) { return l.temperature_ratio(); }, {}, {}, {}},
      {"L*",
       argc > 3 ? std::atof(argv[2]) : nan,
       [](const LiveSimulation& l, double unit) {
         const LiveEstimate e = l.mean_height();
         return LiveEstimate{e.value / unit, e.error / unit};
       },
       {},
       {},
       {}},
      {"sigma*_Z",
       argc > 3 ? std::atof(argv[3]) : nan,
       [](const LiveSimulation& l, double unit) {
         const LiveEstimate e = l.height_sigma();
         return LiveEstimate{e.value / unit, e.error / unit};
       },
       {},
       {},
       {}},
  };
  for (Readout& r : readouts) r.shown = r.within1 = r.within2 = std::vector<int>(marks.size(), 0);
  FILE* csv = std::fopen("bench/results/live_coverage.csv", "w");
  if (!csv) {
    std::fprintf(stderr, "live_coverage: cannot write bench/results/live_coverage.csv (run from the checkout)\n");
    return 2;
  }
  std::fprintf(csv, "seed,tau,readout,value,error\n");
  for (int seed = 1; seed <= seeds; ++seed) {
    SceneParams base;
    base.seed = static_cast<std::uint64_t>(seed);
    LiveSimulation live(live_preset("equilibrium", base));
    const double unit = live.scene().wall_temperature / (live.scene().mass * live.scene().gravity);
    while (live.settling()) live.advance(5);
    const double start = live.tau();
    for (std::size_t k = 0; k < marks.size(); ++k) {
      while (live.tau() - start < marks[k]) live.advance(5);
      for (Readout& r : readouts) {
        const LiveEstimate e = r.of(live, unit);
        std::fprintf(csv, "%d,%g,%s,%.8g,%.6g\n", seed, marks[k], r.name, e.value, e.error);
        if (!std::isfinite(e.error) || !std::isfinite(r.truth)) continue;
        ++r.shown[k];
        r.within1[k] += std::fabs(e.value - r.truth) < e.error;
        r.within2[k] += std::fabs(e.value - r.truth) < 2 * e.error;
      }
    }
  }
  std::fclose(csv);
  for (const Readout& r : readouts) {
    if (!std::isfinite(r.truth)) continue;
    std::printf("%s (truth %.6g):\n", r.name, r.truth);
    for (std::size_t k = 0; k < marks.size(); ++k)
      std::printf(
          "  tau %5.0f after the transient: %2d of %d seeds show an error; of those %2d within 1 error, %2d within 2\n",
          marks[k], r.shown[k], seeds, r.within1[k], r.within2[k]);
  }
}
