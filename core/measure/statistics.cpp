#include "core/measure/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace vp {

double integrated_autocorrelation_time(const std::vector<std::vector<double>>& series) {
  std::vector<std::vector<double>> centred;
  std::size_t len = 0;
  for (const auto& s : series) {
    if (s.size() < 2) continue;
    double mean = 0;
    for (double v : s) mean += v;
    mean /= static_cast<double>(s.size());
    std::vector<double> c(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) c[i] = s[i] - mean;
    len = std::max(len, c.size());
    centred.push_back(std::move(c));
  }
  if (len < 4) return 0.5;
  // Autocovariance at lag k pooled over the series; computed only up to the window.
  auto autocovariance = [&centred](std::size_t k) {
    double sum = 0, pairs = 0;
    for (const auto& c : centred) {
      for (std::size_t i = 0; i + k < c.size(); ++i) sum += c[i] * c[i + k];
      if (c.size() > k) pairs += static_cast<double>(c.size() - k);
    }
    return pairs > 0 ? sum / pairs : 0.0;
  };
  const double c0 = autocovariance(0);
  if (!(c0 > 0)) return 0.5;
  double tau = 0.5;
  for (std::size_t m = 1; m < len; ++m) {
    tau += autocovariance(m) / c0;
    if (static_cast<double>(m) >= 6 * tau) break;
  }
  return std::max(tau, 0.5);
}

std::vector<Tally> make_blocks(const std::vector<std::vector<Tally>>& bins, int length) {
  std::vector<Tally> blocks;
  length = std::max(1, length);
  for (const auto& traj : bins) {
    const std::size_t full = traj.size() / length;
    if (full == 0) {  // shorter than one block: it is one block
      Tally all;
      for (const auto& b : traj) all += b;
      if (!traj.empty()) blocks.push_back(all);
      continue;
    }
    for (std::size_t k = 0; k < full; ++k) {
      Tally block;
      const std::size_t end = (k + 1 == full) ? traj.size() : (k + 1) * length;
      for (std::size_t i = k * length; i < end; ++i) block += traj[i];
      blocks.push_back(block);
    }
  }
  return blocks;
}

Estimate estimate(const std::vector<Tally>& blocks, const std::vector<Tally>& per_trajectory, const Estimator& f) {
  Estimate e;
  Tally total;
  for (const auto& b : blocks) total += b;
  e.value = f(total);
  const std::size_t n = blocks.size();
  if (n >= 2) {
    std::vector<double> leave(n);
    double mean = 0;
    for (std::size_t k = 0; k < n; ++k) {
      Tally rest = total;
      rest -= blocks[k];
      leave[k] = f(rest);
      mean += leave[k];
    }
    mean /= n;
    double ss = 0;
    for (double v : leave) ss += (v - mean) * (v - mean);
    e.error = std::sqrt((n - 1.0) / n * ss);
  }
  const std::size_t m = per_trajectory.size();
  if (m >= 2) {
    std::vector<double> vals(m);
    double mean = 0;
    for (std::size_t k = 0; k < m; ++k) mean += (vals[k] = f(per_trajectory[k]));
    mean /= m;
    double ss = 0;
    for (double v : vals) ss += (v - mean) * (v - mean);
    e.error_trajectories = std::sqrt(ss / (m - 1) / m);
  }
  return e;
}

void add_correlation(Estimate& e, const std::vector<Tally>& bins, const Estimator& f) {
  const std::size_t n = bins.size();
  if (n < 2 || !(e.error > 0)) return;
  Tally total, rest;
  for (const auto& b : bins) total += b;
  std::vector<double> leave(n);
  double mean = 0;
  for (std::size_t k = 0; k < n; ++k) {
    rest = total;  // (copy-assigned: the histograms' storage is reused)
    rest -= bins[k];
    mean += (leave[k] = f(rest)) / static_cast<double>(n);
  }
  double ss = 0;
  for (double v : leave) ss += (v - mean) * (v - mean);
  const double independent = std::sqrt((n - 1.0) / n * ss);
  if (!(independent > 0)) return;
  e.tau_int_bins = 0.5 * (e.error / independent) * (e.error / independent);
  e.effective_samples = static_cast<double>(n) / (2 * e.tau_int_bins);
}

}  // namespace vp
