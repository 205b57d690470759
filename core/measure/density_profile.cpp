#include "core/measure/density_profile.hpp"

#include <algorithm>

#include "core/measure/exact_equilibrium.hpp"

namespace vp {

void DensityProfile::restart(double height) {
  bin_ = std::max(1e-9, height / kBins);
  counts_.assign(kBins, 0.0);
  frames_ = 0;
  exact_.clear();
}

void DensityProfile::add(double z) {
  const auto bin = static_cast<std::size_t>(std::max(0.0, z / bin_));
  if (bin >= counts_.size()) counts_.resize(bin + 1, 0.0);
  counts_[bin] += 1;
}

void DensityProfile::fill(Snapshot& snap, const SceneParams& s, double tau) const {
  if (empty()) return;
  snap.profile_bin = bin_;
  snap.profile_tau = tau;
  snap.profile.clear();
  for (double c : counts_) snap.profile.push_back(c / frames_ / bin_);
  snap.profile_exact.clear();
  if (s.wall != WallKind::thermal || s.alpha != 1 || s.alpha_p != 1) return;
  const int bins = static_cast<int>(snap.profile.size());
  if (static_cast<int>(exact_.size()) != bins)
    exact_ = exact::equilibrium_density_profile(s.n, s.mass_ratio, s.wall_temperature, s.mass, s.effective_gravity(),
                                                s.diameter / 2, exact::hard_disk_b2(s.diameter) / s.width, bin_, bins);
  snap.profile_exact = exact_;
}

}  // namespace vp
