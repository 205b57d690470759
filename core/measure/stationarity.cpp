#include "core/measure/stationarity.hpp"

#include <cmath>
#include <functional>
#include <limits>

#include "core/engine/format.hpp"
#include "core/measure/observables.hpp"

namespace vp {

namespace {

// A third has fewer blocks than this: its jackknife error means little, the test is not made.
constexpr std::size_t kMinBlocksPerThird = 3;

struct Headline {
  const char* key;
  Estimator f;
};

std::vector<Headline> headline_estimators(const SceneParams& scene, double z_ref) {
  const int n = scene.n;
  if (!scene.has_piston())
    return {{"bulk.compressibility_factor", [n](const Tally& t) { return compressibility_factor(t, n); }}};
  const double M = scene.piston_mass();
  return {{"piston.L", [z_ref](const Tally& t) { return piston_mean_height(t, z_ref); }},
          {"piston.sigma", [](const Tally& t) { return piston_height_sigma(t); }},
          {"piston.T_P", [M](const Tally& t) { return piston_temperature(t, M); }},
          {"gas.T_P_over_T_L", [M](const Tally& t) { return piston_temperature(t, M) / layer_temperature(t); }}};
}

// Blocks and per-trajectory sums of bins [from, to) of each trajectory's measurement.
struct Part {
  std::vector<Tally> blocks, per_trajectory;
};

Part part_of(const std::vector<TrajectoryResult>& results, std::size_t from, std::size_t to, int block_length) {
  std::vector<std::vector<Tally>> bins;
  Part part;
  for (const auto& r : results) {
    bins.emplace_back(r.bins.begin() + static_cast<std::ptrdiff_t>(from),
                      r.bins.begin() + static_cast<std::ptrdiff_t>(to));
    Tally sum;
    for (const auto& b : bins.back()) sum += b;
    part.per_trajectory.push_back(sum);
  }
  part.blocks = make_blocks(bins, block_length);
  return part;
}

}  // namespace

bool ThirdsComparison::drifts() const {
  return std::fabs(drift_se) > kStationarityLimitSe;
}

bool Stationarity::stationary() const {
  if (!tested) return false;
  for (const auto& q : quantities)
    if (q.drifts()) return false;
  return true;
}

std::vector<std::string> Stationarity::drift_messages() const {
  std::vector<std::string> out;
  for (const auto& q : quantities)
    if (q.drifts())
      out.push_back(q.key + " drifts by " + (q.drift_se > 0 ? "+" : "") + format_number(q.drift_se, 2) +
                    " SE between the measurement's first and last thirds");
  return out;
}

nlohmann::json stationarity_json(const Stationarity& s) {
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["method"] = "each estimate from the first and the last third of every trajectory's measurement";
  j["limit_se"] = kStationarityLimitSe;
  j["tested"] = s.tested;
  j["rough"] = s.rough;
  j["stationary"] = s.tested ? nlohmann::json(s.stationary()) : nlohmann::json(nullptr);
  j["quantities"] = nlohmann::json::object();
  for (const auto& q : s.quantities)
    j["quantities"][q.key] = {{"first", number(q.first.value)},
                              {"first_error", number(q.first.error)},
                              {"last", number(q.last.value)},
                              {"last_error", number(q.last.error)},
                              {"drift_se", number(q.drift_se)}};
  return j;
}

Stationarity test_stationarity(const SceneParams& scene, const std::vector<TrajectoryResult>& results, int block_length,
                               double z_ref) {
  Stationarity out;
  if (results.empty()) return out;
  const std::size_t bins = results.front().bins.size(), third = bins / 3;
  for (const auto& r : results)
    if (r.bins.size() != bins) return out;  // (every trajectory measures the same number of bins)
  if (third < kMinBlocksPerThird) return out;
  // Blocks of the run's length where a third holds enough of them; else shorter ones, three
  // per trajectory's third: their errors are then underestimated (blocks shorter than ten
  // correlation times), so a drift is flagged sooner ("rough"); a run that short is warned of.
  const std::size_t needed_per_trajectory = (kMinBlocksPerThird + results.size() - 1) / results.size();
  const bool rough = third / static_cast<std::size_t>(block_length) < needed_per_trajectory;
  const int length = rough ? static_cast<int>(third / kMinBlocksPerThird) : block_length;
  const Part first = part_of(results, 0, third, length), last = part_of(results, bins - third, bins, length);
  out.rough = rough;
  out.tested = true;
  for (const Headline& h : headline_estimators(scene, z_ref)) {
    ThirdsComparison q;
    q.key = h.key;
    q.first = estimate(first.blocks, first.per_trajectory, h.f);
    q.last = estimate(last.blocks, last.per_trajectory, h.f);
    // the thirds are a third of the measurement apart: independent to within a correlation time
    const double error = std::hypot(q.first.error, q.last.error);
    q.drift_se = error > 0 ? (q.last.value - q.first.value) / error : std::numeric_limits<double>::quiet_NaN();
    out.quantities.push_back(q);
  }
  return out;
}

}  // namespace vp
