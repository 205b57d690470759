// Error bars: integrated autocorrelation times of bin series, blocks sized from them, and
// jackknife over blocks for every estimator (ratios of sums, moments), so nonlinear
// estimators such as <ell^4> get errors from the same mechanism as L.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "core/engine/tally.hpp"

namespace vp {

// An error that cannot be estimated (one block, one trajectory) is NaN, never zero: the
// outputs show it as null (JSON) or n/a (tables).
struct Estimate {
  double value = 0;
  double error = std::numeric_limits<double>::quiet_NaN();  // jackknife over blocks long against the correlation time
  double error_trajectories = std::numeric_limits<double>::quiet_NaN();  // spread of per-trajectory values / sqrt(n)
  // The estimate's own integrated autocorrelation time, in bins, and its effective number of
  // independent samples (add_correlation); NaN where the error does not come from blocks.
  double tau_int_bins = std::numeric_limits<double>::quiet_NaN();
  double effective_samples = std::numeric_limits<double>::quiet_NaN();
};

// Integrated autocorrelation time (in units of the series' spacing), tau = 1/2 + sum rho(k),
// with Sokal's automatic window (the smallest M with M >= 6 tau(M)); pooled over series of
// independent trajectories (each centred on its own mean). 0.5 means uncorrelated.
double integrated_autocorrelation_time(const std::vector<std::vector<double>>& series);

// Blocks span this many integrated correlation times: the blocking estimate of a variance is
// biased low by about tau_int / block length, so 10 keeps it within ~10%.
constexpr double kBlockOverTau = 10.0;
// The block length, in bins, for series whose slowest correlation time is `tau_bins` bins.
inline int block_length_bins(double tau_bins) {
  return std::max(1, static_cast<int>(std::ceil(kBlockOverTau * tau_bins)));
}

// Groups each trajectory's bins into blocks of `length` bins (the remainder joins the last
// block) and pools the blocks of all trajectories.
std::vector<Tally> make_blocks(const std::vector<std::vector<Tally>>& bins, int length);

using Estimator = std::function<double(const Tally&)>;

// Value from the sum of all blocks; error by delete-one jackknife over blocks; trajectory
// spread from per-trajectory sums.
Estimate estimate(const std::vector<Tally>& blocks, const std::vector<Tally>& per_trajectory, const Estimator& f);

// The estimate's integrated autocorrelation time and effective sample count, from its error
// against the error it would have if the bins were independent (a delete-one jackknife over
// single bins): var = 2 tau var_independent, so tau = (error / error_independent)^2 / 2 and
// n_eff = bins / (2 tau). Noisy like the error itself; below 1/2 where the blocks' error
// comes out below the independent one.
void add_correlation(Estimate& e, const std::vector<Tally>& bins, const Estimator& f);

}  // namespace vp
