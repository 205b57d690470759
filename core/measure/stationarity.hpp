// Whether a run's measurement was stationary: each headline estimate from the first and the
// last third of every trajectory's measurement, their difference against its error. A run
// still relaxing (a heavy piston after too short a transient) drifts between the thirds; a
// blocked error bar, honest for a stationary series, would hide that.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/engine/scene.hpp"
#include "core/measure/statistics.hpp"
#include "core/measure/trajectory.hpp"

namespace vp {

// A drift of more than this many combined standard errors between the thirds: the run warns.
// Four quantities per run, and a sweep of a hundred runs or more: at 4 a stationary run is
// flagged with probability about 3e-4 (normal tails; the blocked errors' own uncertainty makes
// it somewhat more), a sweep of 130 points about 3% of the time; at 3 a sweep would warn of
// one point in most sweeps.
constexpr double kStationarityLimitSe = 4;

struct ThirdsComparison {
  std::string key;       // the estimate's path in summary.json, e.g. "piston.L"
  Estimate first, last;  // from the first and the last third of the measurement
  double drift_se = 0;   // (last - first) / combined error; NaN where it cannot be estimated
  bool drifts() const;   // |drift_se| > kStationarityLimitSe
};

struct Stationarity {
  bool tested = false;  // false: too few bins in a third to estimate an error
  bool rough = false;   // blocks shorter than the run's (too short a run): errors underestimated
  std::vector<ThirdsComparison> quantities;
  bool stationary() const;  // tested and no quantity drifts
  // "piston.L drifts by +4.1 SE between the measurement's first and last thirds" for each
  // drifting quantity.
  std::vector<std::string> drift_messages() const;
};

// summary.json's "stationarity": {"method", "limit_se", "tested", "rough", "stationary" (null when not
// tested), "quantities": {key: {"first", "first_error", "last", "last_error", "drift_se"}}}.
nlohmann::json stationarity_json(const Stationarity& s);

// The thirds compared for the scene's headline estimates (with a piston: L, sigma_Z, T_P and
// T_P/T_L; the periodic box: its compressibility factor), with blocks of `block_length` bins.
Stationarity test_stationarity(const SceneParams& scene, const std::vector<TrajectoryResult>& results, int block_length,
                               double z_ref);

}  // namespace vp
