#include "core/research/systematic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The largest excess over the alternatives that give a number; NaN if none does.
double largest_excess(Value main, const std::vector<Value>& alternatives) {
  double worst = kNaN;
  for (const Value& alt : alternatives) {
    const double x = excess_difference(main, alt);
    if (std::isfinite(x)) worst = std::isfinite(worst) ? std::max(worst, x) : x;
  }
  return worst;
}

}  // namespace

bool TeffAnalysis::fit_acceptable() const {
  return main.ok && main.fit.dof > 0 && main.fit.chi2 <= chi2_quantile_95(main.fit.dof);
}

std::vector<LocalSlopeMethod> neighbouring_methods(LocalSlopeMethod m, int points) {
  const int window = m.window == 0 ? points : std::min(m.window, points);
  std::vector<LocalSlopeMethod> out;
  const auto add = [&](int w, int degree) {
    if (w > points || w < 3 || degree < 1 || degree > w - 2) return;  // one degree of freedom left
    if (w == window && degree == m.degree) return;
    out.push_back({w == points && m.window == 0 ? 0 : w, degree});
  };
  add(window - 1, m.degree - 1);
  add(window + 1, m.degree);
  add(window, m.degree + 1);
  return out;
}

TeffAnalysis teff_analysis(const std::vector<const PointData*>& g, const std::string& label, MassLaw law,
                           LocalSlopeMethod local) {
  TeffAnalysis a;
  a.main = teff_group(g, label, law, local);
  for (const LocalSlopeMethod& m : neighbouring_methods(local, static_cast<int>(a.main.points.size()))) {
    TeffGroup alt = teff_group(g, label, law, m);
    if (alt.local.ok) a.local.push_back(std::move(alt));
  }
  return a;
}

double excess_difference(Value a, Value b) {
  if (!(std::isfinite(a.v) && std::isfinite(b.v) && std::isfinite(a.e) && std::isfinite(b.e))) return kNaN;
  const double d = a.v - b.v;
  return std::sqrt(std::max(0.0, d * d - std::fabs(a.e * a.e - b.e * b.e)));
}

Value with_systematic(const TeffAnalysis& a, SlopeMethod m, const GroupQuantity& q) {
  Value v = a.main.has(m) ? q(a.main, m) : Value{kNaN, kNaN};
  std::vector<Value> alternatives;
  if (m == SlopeMethod::fit) {
    if (a.main.has(SlopeMethod::model_free)) alternatives.push_back(q(a.main, SlopeMethod::model_free));
  } else {
    for (const TeffGroup& alt : a.local) alternatives.push_back(q(alt, SlopeMethod::model_free));
    if (a.fit_acceptable()) alternatives.push_back(q(a.main, SlopeMethod::fit));
  }
  v.s = std::isfinite(v.v) ? largest_excess(v, alternatives) : kNaN;
  return v;
}

Value with_systematic(const std::vector<TeffAnalysis>& a, SlopeMethod m, const GroupsQuantity& q) {
  std::vector<const TeffGroup*> main;
  bool all_have = !a.empty(), all_fit = !a.empty();
  std::size_t variants = 0;
  for (const TeffAnalysis& x : a) {
    main.push_back(&x.main);
    all_have = all_have && x.main.has(m);
    all_fit = all_fit && x.fit_acceptable();
    variants = std::max(variants, x.local.size());
  }
  Value v = all_have ? q(main, m) : Value{kNaN, kNaN};
  std::vector<Value> alternatives;
  if (m == SlopeMethod::fit) {
    alternatives.push_back(q(main, SlopeMethod::model_free));
  } else {
    for (std::size_t k = 0; k < variants; ++k) {
      std::vector<const TeffGroup*> alt;
      for (const TeffAnalysis& x : a) alt.push_back(k < x.local.size() ? &x.local[k] : &x.main);
      alternatives.push_back(q(alt, SlopeMethod::model_free));
    }
    if (all_fit) alternatives.push_back(q(main, SlopeMethod::fit));
  }
  v.s = std::isfinite(v.v) ? largest_excess(v, alternatives) : kNaN;
  return v;
}

}  // namespace vp
