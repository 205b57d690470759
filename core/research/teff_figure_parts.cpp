#include "core/research/teff_figure_parts.hpp"

#include "core/engine/format.hpp"
#include "core/research/fit.hpp"

namespace vp {

namespace {

// Synthetic sweeps of the method check (core/research/method_check.hpp): the bias of kappa's
// slope to about a twentieth of one sweep's statistical spread.
constexpr int kMethodCheckDraws = 400;

// An (alpha, alpha_P) group's analysis with the plan's law and local-slope options; its
// warnings go to the figure's.
struct SlopeOptions {
  MassLaw law = MassLaw::log;
  LocalSlopeMethod local;
};

SlopeOptions slope_options(const SweepData& d) {
  SlopeOptions o;
  if (d.plan.contains("analysis") && d.plan["analysis"].contains("law"))
    mass_law_from_key(d.plan["analysis"]["law"].get<std::string>(), o.law);
  o.local.window = static_cast<int>(analysis_option(d, "derivative_window", o.local.window));
  o.local.degree = static_cast<int>(analysis_option(d, "derivative_degree", o.local.degree));
  return o;
}

TeffAnalysis teff_analysis_of(const SweepData& d, const std::vector<const PointData*>& g, FigureOutput& out) {
  const SlopeOptions o = slope_options(d);
  TeffAnalysis a = teff_analysis(g, series_label(*g.front(), {"alpha", "alpha_p"}), o.law, o.local);
  for (const auto& w : a.main.warnings) out.warnings.push_back(out.id + ": " + w);
  if (!a.main.local.ok)
    out.warnings.push_back(out.id + ": " + a.main.label + ": " + std::to_string(a.main.points.size()) +
                           " masses with errors: a derivative dL*/dM needs at least 3");
  return a;
}

// Point i's quantity f by method m (NaN where the group lacks the method or the point).
GroupQuantity at_point(std::size_t i, Value (*f)(const TeffPoint&, SlopeMethod)) {
  return [i, f](const TeffGroup& g, SlopeMethod m) {
    return g.has(m) && i < g.points.size() ? f(g.points[i], m) : kNoValue;
  };
}
Value slope_of(const TeffPoint& t, SlopeMethod m) {
  return t.by(m).slope;
}
Value teff_of(const TeffPoint& t, SlopeMethod m) {
  return t.by(m).teff;
}
Value over_TL_of(const TeffPoint& t, SlopeMethod m) {
  return ratio(t.by(m).teff, t.TL);
}
Value over_TP_of(const TeffPoint& t, SlopeMethod m) {
  return ratio(t.by(m).teff, t.TP);
}
Value kappa_of(const TeffPoint& t, SlopeMethod m) {
  return t.by(m).kappa;
}

Value slope_param(const FitResult& f) {
  return f.converged ? Value{f.params[1], f.error(1)} : kNoValue;
}

}  // namespace

double analysis_option(const SweepData& d, const std::string& key, double fallback) {
  if (d.plan.contains("analysis") && d.plan["analysis"].contains(key)) return d.plan["analysis"][key].get<double>();
  return fallback;
}

// Which derivative to believe: both on synthetic sweeps from laws that fit the group's data
// (core/research/method_check.hpp), recorded in the figure's "method_check".
MethodBias method_check_of(const SweepData& d, const TeffGroup& tg, FigureOutput& out) {
  std::vector<const PointData*> points;
  for (const TeffPoint& t : tg.points) points.push_back(t.p);
  const SlopeOptions o = slope_options(d);
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  const MethodBias check = check_methods(points, o.law, o.local, kMethodCheckDraws, 26, from);
  nlohmann::json j = method_check_json(check);
  j["alpha"] = tg.alpha;
  j["alpha_p"] = tg.alpha_p;
  out.numbers["method_check"].push_back(j);
  return check;
}

std::vector<TeffAnalysis> analyses_of(const SweepData& d, FigureOutput& out) {
  std::vector<TeffAnalysis> all;
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) all.push_back(teff_analysis_of(d, g, out));
  return all;
}

std::string method_title(const std::string& label, SlopeMethod m) {
  return label + " (" + slope_method_label(m) + ")";
}

// "0.040 ± 0.028 (stat) ± 0.010 (sys)"
std::string derived_text(Value v) {
  return format_value_errors(v.v, v.e, v.s);
}

// ---- computing ------------------------------------------------------------------------

std::vector<PointNumbers> point_numbers(const TeffAnalysis& a) {
  std::vector<PointNumbers> rows;
  for (std::size_t i = 0; i < a.main.points.size(); ++i) {
    PointNumbers r{&a.main.points[i], {}, {}, {}, {}, {}};
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      r.slope[k] = with_systematic(a, m, at_point(i, slope_of));
      r.teff[k] = with_systematic(a, m, at_point(i, teff_of));
      r.over_TL[k] = with_systematic(a, m, at_point(i, over_TL_of));
      r.over_TP[k] = with_systematic(a, m, at_point(i, over_TP_of));
      r.kappa[k] = with_systematic(a, m, at_point(i, kappa_of));
    }
    rows.push_back(r);
  }
  return rows;
}

// The claims' group quantities, with systematic errors.
GroupQuantity trend_quantity(double from) {
  return [from](const TeffGroup& g, SlopeMethod k) {
    return g.has(k) ? slope_param(teff_over_tp_trend(g, k, from)) : kNoValue;
  };
}
Value trend_of(const TeffAnalysis& a, SlopeMethod m, double from) {
  return with_systematic(a, m, trend_quantity(from));
}
GroupQuantity plateau_quantity(double from) {
  return [from](const TeffGroup& g, SlopeMethod k) { return g.has(k) ? plateau(g, from, k) : kNoValue; };
}
Value plateau_of(const TeffAnalysis& a, SlopeMethod m, double from) {
  return with_systematic(a, m, plateau_quantity(from));
}
GroupQuantity kappa_slope_quantity(double from, double to) {
  return [from, to](const TeffGroup& g, SlopeMethod k) {
    return g.has(k) ? slope_param(kappa_power_law(g, k, from, to)) : kNoValue;
  };
}
namespace {
// Each mass's own systematic error on kappa (its derivative's budget, largest at the grid's
// ends, where the local fits extrapolate) moves the equal-weights slope by its lever
// (x_i - mean x)/S_xx times its share of ln kappa; added linearly, whatever their signs, they
// bound what the masses' biases can do to the slope together. An alternative estimate of the
// whole slope can miss this: its biases at the masses partly cancel in the slope.
Difference masses_own_line(const TeffAnalysis& a, const std::vector<PointNumbers>& rows, SlopeMethod m, double from,
                           double to) {
  const std::string source = "the masses' own systematic errors through the slope";
  const std::vector<std::size_t> idx = kappa_points(a.main, m, from, to);
  if (idx.size() < 2) return {std::nan(""), 0.0, source};
  const int k = method_index(m);
  double mean = 0, sxx = 0, bound = 0;
  for (std::size_t i : idx) mean += std::log(a.main.points[i].mu) / idx.size();
  for (std::size_t i : idx) sxx += std::pow(std::log(a.main.points[i].mu) - mean, 2);
  for (std::size_t i : idx) {
    const Value kappa = i < rows.size() ? rows[i].kappa[k] : kNoValue;
    bound += std::fabs((std::log(a.main.points[i].mu) - mean) / sxx) * kappa.s / kappa.v;
  }
  return {bound, 0.0, source};
}
}  // namespace

std::vector<Difference> kappa_slope_budget(const TeffAnalysis& a, const std::vector<PointNumbers>& rows, SlopeMethod m,
                                           double from, double to) {
  std::vector<Difference> lines = differences(a, m, kappa_slope_quantity(from, to));
  if (!lines.empty()) lines.push_back(masses_own_line(a, rows, m, from, to));
  return lines;
}

Value kappa_slope_of(const TeffAnalysis& a, const std::vector<PointNumbers>& rows, SlopeMethod m, double from,
                     double to) {
  Value v = a.main.has(m) ? kappa_slope_quantity(from, to)(a.main, m) : kNoValue;
  v.s = systematic_of(kappa_slope_budget(a, rows, m, from, to));
  return v;
}

std::array<Value, 2> by_method(const std::function<Value(SlopeMethod)>& f) {
  return {f(SlopeMethod::fit), f(SlopeMethod::model_free)};
}

void add_stand_in_biases(const MethodBias& check, QuantityBias StandInCheck::*of, int k, Value& v,
                         std::vector<Difference>& budget) {
  for (std::size_t i = 0; i < check.checks.size(); ++i) {
    const Value& bias = (check.checks[i].*of).bias[k];
    if (!(std::isfinite(bias.v) && std::isfinite(bias.e))) continue;
    const Difference line{bias.v, bias.e * bias.e,
                          "the bias on stand-in law " + std::to_string(i + 1) + " (" + format_number(bias.v, 2) + ")"};
    budget.push_back(line);
  }
  if (std::isfinite(v.v)) v.s = systematic_of(budget);
}

Value with_stand_in_biases(const TeffAnalysis& a, SlopeMethod m, const GroupQuantity& q, const MethodBias& check,
                           QuantityBias StandInCheck::*of, std::vector<Difference>& lines) {
  lines = differences(a, m, q);
  Value v = a.main.has(m) ? q(a.main, m) : kNoValue;
  v.s = std::nan("");
  add_stand_in_biases(check, of, method_index(m), v, lines);
  return v;
}

void add_point_stand_in_biases(const MethodBias& check, const TeffAnalysis& a, std::vector<PointNumbers>& rows) {
  struct Field {
    std::array<Value, 2> PointNumbers::*of;
    Value (*quantity)(const TeffPoint&, SlopeMethod);
  };
  const Field fields[] = {{&PointNumbers::slope, slope_of},
                          {&PointNumbers::teff, teff_of},
                          {&PointNumbers::over_TL, over_TL_of},
                          {&PointNumbers::over_TP, over_TP_of},
                          {&PointNumbers::kappa, kappa_of}};
  if (!check.done()) return;
  for (const StandInCheck& c : check.checks)
    if (c.slope_bias.size() != rows.size()) return;  // (the check's points are the rows')
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (SlopeMethod m : kSlopeMethods) {
      const int k = method_index(m);
      for (const Field& f : fields) {
        Value& v = (rows[i].*f.of)[k];
        if (!std::isfinite(v.v)) continue;
        std::vector<Difference> lines = differences(a, m, at_point(i, f.quantity));
        // each number is dL*/dmu's or its inverse's multiple: its relative bias is the
        // derivative's, up to the sign (which a bound does not need)
        for (std::size_t s = 0; s < check.checks.size(); ++s) {
          const Value& bias = check.checks[s].slope_bias[i][k];
          if (std::isfinite(bias.v) && std::isfinite(bias.e))
            lines.push_back(
                {bias.v * v.v, std::pow(bias.e * v.v, 2), "the bias on stand-in law " + std::to_string(s + 1)});
        }
        v.s = systematic_of(lines);
      }
    }
}

std::string budget_text(Value v, const std::vector<Difference>& lines) {
  const auto error = [](double x) { return std::isfinite(x) ? format_number(x, 2) : std::string("n/a"); };
  std::string text = "statistical " + error(v.e);
  for (const Difference& line : lines) text += "; " + line.source + " " + error(line.bound());
  return text + "; systematic " + error(v.s);
}

}  // namespace vp
