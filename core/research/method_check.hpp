// Which derivative dL*/dM to believe where the two disagree: both methods run on synthetic
// sweeps drawn from a stand-in law, a law that fits the sweep's own L*(M/m) (the research's
// law with a first-order correction, A ln(1 + B/mu) (1 + C/mu)), with the sweep's grid and
// errors. The method whose results come back unbiased on the stand-in is the one the sweep's
// result rests on; the other's bias is what it does to these data. (The stand-in is one law
// the data allow, not the truth: a method unbiased on it is unbiased on laws like it.)
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/research/derived.hpp"
#include "core/research/sweep_data.hpp"

namespace vp {

// A law L*(mu) that fits a sweep's L* (chi2 within its 95% quantile, at least 2 degrees of
// freedom left), standing in for the truth.
struct StandIn {
  std::string formula;
  double chi2 = 0;
  int dof = 0;
  std::function<double(double)> L, slope;  // L*(mu) and dL*/dmu
};

// One derived number's bias by method over the draws: mean (method - truth) with its standard
// error, and the spread of one draw's value (the statistical error a sweep would see).
struct QuantityBias {
  std::array<Value, 2> bias{};
  std::array<double, 2> spread{};
  // One sweep's statistical spread, the larger of the two methods': the stand-in is itself
  // known only to about that (it was fitted to noisy data), so a smaller bias is no finding.
  double yardstick() const;
  // Biased: beyond 3 of its own standard errors and beyond the yardstick.
  bool biased(int method) const;
};

// Both methods on synthetic sweeps from one stand-in.
struct StandInCheck {
  StandIn law;
  int draws = 0;
  QuantityBias kappa_slope;  // kappa's log-log slope
  QuantityBias trend;        // the slope of T_eff/T_P against ln(M/m) over the trend's masses
  QuantityBias plateau;      // the plateau b of T_eff/T_P over the same masses
  // Per point: mean relative bias of dL*/dmu (a T_eff's relative bias is its negative), by method.
  std::vector<std::array<Value, 2>> slope_bias;
};

struct MethodBias {
  std::vector<double> mu;                // the group's masses
  std::vector<StandInCheck> checks;      // one per stand-in that fits
  std::vector<std::string> not_fitting;  // the candidate stand-ins that do not fit, as text
  bool done() const { return !checks.empty(); }
};

// A column in equilibrium: N disks, and the length their excluded volume adds to L to first
// order in density, d + N B2/W (B2 = pi d^2/2), in the thermal wall's units T_w/(m g0).
struct EquilibriumColumn {
  int n = 0;  // 0: not in equilibrium
  double excluded_length = 0;
};

// The candidate stand-ins: the research's law with a first-order correction,
// A ln(1 + B/mu) (1 + C/mu), and polynomials of ln L* in ln mu of degree 4 and 5 (one and two
// above the model-free method's local cubics, so that their truncation shows); in equilibrium
// (`equilibrium.n` > 0) first the exact law, c + psi(N + 1 + mu) - psi(mu) (thermal units), the
// truth itself up to the disks' excluded volume. Those that fit.
// With the data's model-free `kappa` at each mass also a law whose kappa's exponent drifts as
// the data's (ln kappa a cubic in ln(M/m), fitted to the L*), outside both estimators' families.
std::vector<StandIn> stand_ins(const std::vector<double>& mu, const std::vector<double>& y,
                               const std::vector<double>& err, std::vector<std::string>& not_fitting,
                               const EquilibriumColumn& equilibrium = {}, const std::vector<double>& kappa = {});

// The check on the group's points with the analysis's law and local-slope method; draws are
// seeded from `seed` (deterministic).
// `trend_from`: the lightest M/m of the T_eff/T_P trend and plateau.
MethodBias check_methods(const std::vector<const PointData*>& group, MassLaw law, LocalSlopeMethod local, int draws,
                         std::uint64_t seed, double trend_from = 0);

// analysis.json's "method_check": {"stand_ins": [{formula, chi2, dof, draws, kappa_slope_bias:
// {fit, model_free} ({bias, error, spread, biased}), trend_bias, plateau_bias (the same), slope_bias: [{mass_ratio,
// fit, model_free}]}], "not_fitting": [text]}.
nlohmann::json method_check_json(const MethodBias& b);
// One line for the report: T_eff's relative bias from the derivative alone at each mass, by
// method, on each stand-in.
std::string teff_bias_text(const MethodBias& b);
// Which derivative a number rests on, from the check: the one the other's bias is at least 3
// times larger than on every stand-in ("the model-free derivative, much the less biased:
// ..."), either (neither biased), or neither alone. `of` picks the number.
std::string resting_text(const MethodBias& b, QuantityBias StandInCheck::*of);
// The same for each mass's T_eff: the method whose largest bias over the masses is at least 3
// times smaller than the other's on every stand-in, or either.
std::string teff_resting_text(const MethodBias& b);
// One line for the report: which method comes back biased on each stand-in.
std::string method_check_text(const MethodBias& b);

}  // namespace vp
