// Do the live readouts' errors cover the truth? 16 seeds of the equilibrium preset (T_P/T_L is
// exactly 1 there), after its transient, at 800, 1600, 3200, 6400 and 12800 collisions per
// particle: how many show an error, and how many of those lie within 1 and 2 errors of 1
// (68% and 95% of them for honest errors; the binomial spread of 16 is about 2 and 1 seeds).
// Writes bench/results/live_coverage.csv (one row per seed and time).
//   build/bench/vibropiston_bench_live_coverage [SEEDS]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/measure/live.hpp"
#include "core/measure/live_controls.hpp"

using namespace vp;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 16;
  const std::vector<double> marks = {800, 1600, 3200, 6400, 12800};
  std::vector<int> shown(marks.size()), within1(marks.size()), within2(marks.size());
  FILE* csv = std::fopen("bench/results/live_coverage.csv", "w");
  if (!csv) {
    std::fprintf(stderr, "live_coverage: cannot write bench/results/live_coverage.csv (run from the checkout)\n");
    return 2;
  }
  std::fprintf(csv, "seed,tau,tp_over_tl,error\n");
  for (int seed = 1; seed <= seeds; ++seed) {
    SceneParams base;
    base.seed = static_cast<std::uint64_t>(seed);
    LiveSimulation live(live_preset("equilibrium", base));
    while (live.settling()) live.advance(5);
    const double start = live.tau();
    for (std::size_t k = 0; k < marks.size(); ++k) {
      while (live.tau() - start < marks[k]) live.advance(5);
      const LiveEstimate r = live.temperature_ratio();
      std::fprintf(csv, "%d,%g,%.6g,%.6g\n", seed, marks[k], r.value, r.error);
      if (!std::isfinite(r.error)) continue;
      ++shown[k];
      within1[k] += std::fabs(r.value - 1) < r.error;
      within2[k] += std::fabs(r.value - 1) < 2 * r.error;
    }
  }
  std::fclose(csv);
  for (std::size_t k = 0; k < marks.size(); ++k)
    std::printf(
        "tau %5.0f after the transient: %2d of %d seeds show an error; of those %2d within 1 error, %2d within 2\n",
        marks[k], shown[k], seeds, within1[k], within2[k]);
}
