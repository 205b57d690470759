// The two-stage rule of runs to a target (core/measure/target_rule.hpp): its steps, the keys a
// target may name, and, on AR(1) series measured with the statistics layer's own blocking
// (core/measure/statistics.hpp, blocks of 10 correlation times as core/measure/pooling.cpp
// makes them), that it reaches the requested errors without biasing the estimates.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "core/engine/rng.hpp"
#include "core/measure/observables.hpp"
#include "core/measure/statistics.hpp"
#include "core/measure/target_rule.hpp"

using namespace vp;
using Catch::Matchers::Contains;

namespace {

SceneParams target_scene(const std::string& target) {
  SceneParams s;
  s.target = target;
  s.pilot = 1000;
  s.max_duration = 1e6;
  return s;
}

StageOutcome outcome(double duration, std::size_t blocks, double value, double error, double wanted) {
  StageOutcome o;
  o.duration = duration;
  o.blocks = blocks;
  o.checks.push_back({value, error, wanted});
  return o;
}

}  // namespace

TEST_CASE("target rule: the keys a target may name are the scene's estimates", "[target]") {
  SceneParams s;
  const auto keys = target_keys(s);
  for (const char* k : {"piston.L", "piston.sigma", "piston.ell3", "gas.T_P_over_T_L", "scaled.L_star",
                        "balance.power_in_over_dissipated"})
    CHECK(std::find(keys.begin(), keys.end(), k) != keys.end());
  CHECK(std::find(keys.begin(), keys.end(), "bulk.compressibility_factor") == keys.end());
  s.wall = WallKind::periodic;
  s.height = 100;
  const auto bulk = target_keys(s);
  CHECK(bulk == std::vector<std::string>{"bulk.compressibility_factor"});
  s.target = "piston.L=1";
  CHECK_THROWS_WITH(scene_targets(s), Contains("key 'target'") && Contains("'piston.L' is not an estimate") &&
                                          Contains("known: bulk.compressibility_factor"));
}

TEST_CASE("target rule: pilots grow until their errors rest on enough blocks, then plan with the margin", "[target]") {
  const SceneParams s = target_scene("piston.L=0.5");
  const auto targets = scene_targets(s);
  TargetProgress p = start_targets(s);
  CHECK(p.stage == TargetStage::pilot);
  CHECK(p.stage_duration == 1000);
  const std::size_t enough = kMinPilotBlocks;
  advance_targets(s, targets, outcome(1000, enough / 4, 100, 2.0, 0.5), p);  // a quarter: 4 x 1.25
  CHECK(p.stage == TargetStage::pilot);
  CHECK(p.stage_duration == 5000);
  StageOutcome drifting = outcome(5000, enough, 100, 1.0, 0.5);
  drifting.stationary = false;
  advance_targets(s, targets, drifting, p);  // a drift: twice as long
  CHECK(p.stage_duration == 10000);
  advance_targets(s, targets, outcome(8000, 2 * enough, 100, 1.0, 0.5), p);
  CHECK(p.stage == TargetStage::measurement);
  CHECK(p.planned_duration == Approx(8000 * 4 * kTargetDurationMargin));
  CHECK(p.pilots.size() == 3);
  // met: finished; missed: extended once by what its error asks, then finished
  TargetProgress met = p, missed = p;
  advance_targets(s, targets, outcome(p.planned_duration, 600, 100, 0.49, 0.5), met);
  CHECK(met.stage == TargetStage::finished);
  advance_targets(s, targets, outcome(p.planned_duration, 600, 100, 0.6, 0.5), missed);
  CHECK(missed.stage == TargetStage::extension);
  CHECK(missed.extension_duration == Approx(p.planned_duration * (1.44 * kTargetDurationMargin - 1)));
  advance_targets(s, targets, outcome(p.planned_duration + missed.extension_duration, 700, 100, 0.51, 0.5), missed);
  CHECK(missed.stage == TargetStage::finished);
}

TEST_CASE("target rule: a target beyond max_duration is an error after the pilot, before measuring", "[target]") {
  SceneParams s = target_scene("piston.ell3=0.001");
  s.max_duration = 50000;
  TargetProgress p = start_targets(s);
  CHECK_THROWS_WITH(advance_targets(s, scene_targets(s), outcome(1000, kMinPilotBlocks, 0.1, 0.05, 0.001), p),
                    Contains("'piston.ell3=0.001' needs about 2.8e+06 collisions per particle") &&
                        Contains("above max_duration = 5e+04"));
  TargetProgress q = start_targets(s);
  CHECK_THROWS_WITH(advance_targets(s, scene_targets(s), outcome(1000, kMinPilotBlocks, 0.1, NAN, 0.001), q),
                    Contains("no error"));
}

namespace {

// AR(1) chains x' = phi x + sqrt(1 - phi^2) s noise: mean 0, standard deviation s, integrated
// correlation time (1 + phi) / (2 (1 - phi)) samples.
constexpr double kPhi = 0.9, kSigma = 2.0;
constexpr int kChains = 4, kBinsPerChain = 500;

struct Chain {
  explicit Chain(std::uint64_t seed, std::uint64_t stream) : rng(seed, stream), x(kSigma * rng.normal()) {}
  Rng rng;
  double x;  // stationary from the start
  std::vector<Tally> bins;
  double next() {
    x = kPhi * x + std::sqrt(1 - kPhi * kPhi) * kSigma * rng.normal();
    return x;
  }
};

// `samples` more samples of each chain into bins of `bin` samples (time 1 per sample: z1 and
// z2 are the sums of x and x^2, as the engine integrates Z).
void measure(std::vector<Chain>& chains, double samples, int bin) {
  for (auto& c : chains) {
    for (long i = 0; i < std::lround(samples);) {
      Tally t;
      for (int k = 0; k < bin && i < std::lround(samples); ++k, ++i) {
        const double x = c.next();
        t.time += 1;
        t.z1 += x;
        t.z2 += x * x;
      }
      c.bins.push_back(t);
    }
  }
}

// As pooling does: the slowest correlation time of the bin means, blocks of 10 of it, jackknife.
StageOutcome evaluate(const std::vector<Chain>& chains, double duration, const Target& target, bool sigma) {
  std::vector<std::vector<Tally>> bins;
  std::vector<std::vector<double>> means;
  std::vector<Tally> per_chain;
  for (const auto& c : chains) {
    bins.push_back(c.bins);
    means.emplace_back();
    for (const auto& b : c.bins) means.back().push_back(b.z1 / b.time);
    per_chain.emplace_back();
    for (const auto& b : c.bins) per_chain.back() += b;
  }
  const int length = std::max(1, static_cast<int>(std::ceil(10 * integrated_autocorrelation_time(means))));
  const std::vector<Tally> blocks = make_blocks(bins, length);
  const Estimator f = sigma ? Estimator([](const Tally& t) { return piston_height_sigma(t); })
                            : Estimator([](const Tally& t) { return piston_mean_height(t, 0); });
  const Estimate e = estimate(blocks, per_chain, f);
  StageOutcome o;
  o.duration = duration;
  o.blocks = blocks.size();
  o.checks.push_back({e.value, e.error, target.error});
  return o;
}

struct Ar1Run {
  double value, error, wanted;
  bool extended;
};

// One run to the target by the rule: pilots and the measurement from fresh sums, the
// extension into the same ones; each chain continues where the previous stage left it.
Ar1Run run_to_target(const SceneParams& s, std::uint64_t seed, bool sigma) {
  const std::vector<Target> targets = scene_targets(s);
  std::vector<Chain> chains;
  for (int k = 0; k < kChains; ++k) chains.emplace_back(seed, static_cast<std::uint64_t>(k));
  TargetProgress p = start_targets(s);
  int bin = 1;
  for (;;) {
    double measured = p.stage_duration;
    if (p.stage == TargetStage::extension) {
      measure(chains, p.stage_duration, bin);
      measured = p.planned_duration + p.extension_duration;
    } else {
      bin = std::max(1, static_cast<int>(std::lround(p.stage_duration / kBinsPerChain)));
      for (auto& c : chains) c.bins.clear();
      measure(chains, p.stage_duration, bin);
    }
    const StageOutcome o = evaluate(chains, measured, targets[0], sigma);
    advance_targets(s, targets, o, p);
    if (p.stage == TargetStage::finished)
      return {o.checks[0].value, o.checks[0].error, targets[0].error, p.extension_duration > 0};
  }
}

}  // namespace

// Tolerances: each run's error within 25% of the target (the acceptance of issue 26); the mean
// of 100 runs' estimates within 3 of its standard errors of the exact value.
TEST_CASE("target rule on AR(1) series: errors reach the target, estimates are unbiased", "[target][statistics]") {
  // Exact correlation time 9.5 samples: the 1000-sample pilot has about 40 blocks, the second
  // about 160, and the targets need about 8 times that. (Measured at this commit: errors reached
  // 0.83-1.00 of the target, medians 0.94-0.95; 36-45 of 100 runs extended.)
  for (const bool sigma : {false, true}) {
    const SceneParams s = target_scene(sigma ? "piston.sigma=0.01" : "piston.L=0.02");
    const double exact = sigma ? kSigma : 0;
    std::vector<double> values;
    int extended = 0;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      const Ar1Run r = run_to_target(s, seed, sigma);
      INFO((sigma ? "sigma" : "mean") << ", seed " << seed << ": error " << r.error << ", wanted " << r.wanted);
      CHECK(r.error > 0.75 * r.wanted);
      CHECK(r.error < 1.25 * r.wanted);
      values.push_back(r.value);
      extended += r.extended;
    }
    const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
    double ss = 0;
    for (double v : values) ss += (v - mean) * (v - mean);
    const double se = std::sqrt(ss / (values.size() - 1) / values.size());
    INFO((sigma ? "sigma" : "mean") << ": mean of 100 runs " << mean << " +- " << se << " (exact " << exact << "), "
                                    << extended << " extended");
    CHECK(std::fabs(mean - exact) < 3 * se);
  }
}
