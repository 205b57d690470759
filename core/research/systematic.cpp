#include "core/research/systematic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/research/sweep_data.hpp"

namespace vp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The inputs of a point that every estimate is a function of.
constexpr Value TeffPoint::*kInputs[] = {&TeffPoint::L_star, &TeffPoint::sigma_star, &TeffPoint::TP, &TeffPoint::TL};

// An alternative to a method's number: the `local`-th local variant (-1, or one past a group's
// variants: its main group) by method `by`.
struct Alternative {
  int local;
  SlopeMethod by;
};

const TeffGroup& variant(const GroupVariants& g, int local) {
  return local < 0 || local >= static_cast<int>(g.local.size()) ? g.main : g.local[static_cast<std::size_t>(local)];
}

// The alternatives for method m (see systematic.hpp): for the fit, the model-free default; for
// the model-free slopes, the `locals` neighbouring local fits and the law where it fits.
std::vector<Alternative> alternatives_for(SlopeMethod m, std::size_t locals, bool model_free_exists, bool fit_ok) {
  std::vector<Alternative> out;
  if (m == SlopeMethod::fit) {
    if (model_free_exists) out.push_back({-1, SlopeMethod::model_free});
    return out;
  }
  for (std::size_t k = 0; k < locals; ++k) out.push_back({static_cast<int>(k), SlopeMethod::model_free});
  if (fit_ok) out.push_back({-1, SlopeMethod::fit});
  return out;
}

// What an alternative is, for the error budget.
std::string source_of(const TeffGroup& g, const Alternative& alt) {
  if (alt.by == SlopeMethod::fit) return "the fitted law";
  if (alt.local < 0) return "the model-free default";
  return "local fits of degree " + std::to_string(g.local.degree) + " over " +
         (g.local.window == 0 ? std::string("all") : std::to_string(g.local.window)) + " masses";
}

// The largest of two bounds that are finite; NaN if neither is.
double larger(double worst, double x) {
  if (!std::isfinite(x)) return worst;
  return std::isfinite(worst) ? std::max(worst, x) : x;
}

// The variants with one input of one point moved by `by` of its error, their slopes derived again.
GroupVariants moved(const GroupVariants& v, LocalSlopeMethod main_method, const std::vector<LocalSlopeMethod>& methods,
                    std::size_t point, Value TeffPoint::*input, double by) {
  const auto move = [&](TeffGroup g, LocalSlopeMethod method) {
    Value& x = g.points[point].*input;
    x.v += by * x.e;
    g.warnings.clear();
    derive_slopes(g, method);
    return g;
  };
  GroupVariants out;
  out.main = move(v.main, main_method);
  for (std::size_t k = 0; k < v.local.size(); ++k) out.local.push_back(move(v.local[k], methods[k]));
  return out;
}

}  // namespace

double excluded_length_star(const PointData& p) {
  const nlohmann::json& params = p.summary.at("params");
  if (!(params.contains("n") && params.contains("width") && params.contains("diameter"))) return kNaN;
  const double n = p.param("n"), w = p.param("width"), d = p.param("diameter");
  constexpr double kPi = 3.14159265358979323846;
  return (d + n * kPi * d * d / 2 / w) / units_of(p).length;
}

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
  std::vector<LocalSlopeMethod> methods;  // of the alternatives kept
  for (const LocalSlopeMethod& m : neighbouring_methods(local, static_cast<int>(a.main.points.size()))) {
    TeffGroup alt = teff_group(g, label, law, m);
    if (!alt.local.ok) continue;
    a.local.push_back(std::move(alt));
    methods.push_back(m);
  }
  a.ideal = a.main;
  a.ideal.warnings.clear();
  bool known = !a.ideal.points.empty();
  for (TeffPoint& t : a.ideal.points) {
    const double shift = excluded_length_star(*t.p);
    known = known && std::isfinite(shift);
    if (std::isfinite(shift)) t.L_star.v -= shift;
  }
  if (known)
    derive_slopes(a.ideal, local);
  else
    a.ideal = TeffGroup{};  // (no points: no number)
  for (std::size_t i = 0; i < a.main.points.size(); ++i)
    for (Value TeffPoint::*input : kInputs) {
      const double error = (a.main.points[i].*input).e;
      if (!(std::isfinite(error) && error > 0)) continue;  // (T_L where the gas has none)
      a.shifted.push_back(
          {moved(a, local, methods, i, input, -kInputShift), moved(a, local, methods, i, input, kInputShift)});
    }
  return a;
}

double bounded_difference(double d, double variance) {
  if (!(std::isfinite(d) && std::isfinite(variance))) return kNaN;
  return std::sqrt(d * d + variance);
}

std::vector<Difference> differences(const TeffAnalysis& a, SlopeMethod m, const GroupQuantity& q) {
  std::vector<Difference> out;
  if (!(a.main.has(m) && std::isfinite(q(a.main, m).v))) return out;
  for (const Alternative& alt :
       alternatives_for(m, a.local.size(), a.main.has(SlopeMethod::model_free), a.fit_acceptable())) {
    const auto difference = [&](const GroupVariants& g) { return q(g.main, m).v - q(variant(g, alt.local), alt.by).v; };
    double variance = 0;
    for (const auto& [down, up] : a.shifted)
      variance += std::pow((difference(up) - difference(down)) / (2 * kInputShift), 2);
    out.push_back({difference(a), variance, source_of(variant(a, alt.local), alt)});
  }
  if (!a.ideal.points.empty() && a.ideal.has(m)) out.push_back(excluded_volume_line(q(a.main, m).v - q(a.ideal, m).v));
  return out;
}

Difference excluded_volume_line(double d) {
  return {d, 0.0, "the excluded volume", true};
}

double systematic_of(const std::vector<Difference>& lines) {
  double derivative = kNaN, physical = 0;
  bool any_physical = false;
  for (const Difference& x : lines) {
    if (!x.physical) {
      derivative = larger(derivative, x.bound());
    } else if (std::isfinite(x.bound())) {
      physical += x.bound();
      any_physical = true;
    }
  }
  if (!any_physical) return derivative;
  return std::isfinite(derivative) ? derivative + physical : physical;
}

Value with_systematic(const TeffAnalysis& a, SlopeMethod m, const GroupQuantity& q) {
  Value v = a.main.has(m) ? q(a.main, m) : Value{kNaN, kNaN};
  v.s = systematic_of(differences(a, m, q));
  return v;
}

Value with_systematic(const std::vector<TeffAnalysis>& a, SlopeMethod m, const GroupsQuantity& q) {
  std::vector<const GroupVariants*> views;
  bool all_have = !a.empty(), all_fit = !a.empty();
  std::size_t variants = 0;
  for (const TeffAnalysis& x : a) {
    views.push_back(&x);
    all_have = all_have && x.main.has(m);
    all_fit = all_fit && x.fit_acceptable();
    variants = std::max(variants, x.local.size());
  }
  const auto groups = [](const std::vector<const GroupVariants*>& vs, int local) {
    std::vector<const TeffGroup*> out;
    for (const GroupVariants* g : vs) out.push_back(&variant(*g, local));
    return out;
  };
  Value v = all_have ? q(groups(views, -1), m) : Value{kNaN, kNaN};
  v.s = kNaN;
  if (!std::isfinite(v.v)) return v;
  std::vector<Difference> lines;
  for (const Alternative& alt : alternatives_for(m, variants, true, all_fit)) {
    const auto difference = [&](const std::vector<const GroupVariants*>& vs) {
      return q(groups(vs, -1), m).v - q(groups(vs, alt.local), alt.by).v;
    };
    double variance = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (const auto& pair : a[i].shifted) {
        std::vector<const GroupVariants*> down = views, up = views;
        down[i] = &pair[0];
        up[i] = &pair[1];
        variance += std::pow((difference(up) - difference(down)) / (2 * kInputShift), 2);
      }
    lines.push_back({difference(views), variance, ""});
  }
  std::vector<const TeffGroup*> ideal;
  for (const TeffAnalysis& x : a)
    if (!x.ideal.points.empty() && x.ideal.has(m)) ideal.push_back(&x.ideal);
  if (ideal.size() == a.size()) lines.push_back(excluded_volume_line(v.v - q(ideal, m).v));
  v.s = systematic_of(lines);
  return v;
}

}  // namespace vp
