#include "core/research/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "core/engine/constants.hpp"
#include "core/engine/format.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/run_output.hpp"
#include "core/research/derived.hpp"
#include "core/research/fit.hpp"
#include "core/research/gnuplot.hpp"
#include "core/research/sweep_data.hpp"

namespace vp {

namespace {

// A figure's files: its CSV and the gnuplot script drawing `plots`, named after the figure,
// and the PNGs that script writes.
void add_plot_files(FigureOutput& out, const std::string& csv, const std::vector<Plot>& plots) {
  out.files.push_back({out.id + ".csv", csv});
  out.files.push_back({out.id + ".gp", gnuplot(plots)});
  out.gnuplot_script = out.id + ".gp";
  for (const auto& plot : plots) out.pngs.push_back(plot.png);
}

std::string csv_line(const std::vector<double>& v) {
  std::ostringstream os;
  os << std::setprecision(10);
  for (std::size_t k = 0; k < v.size(); ++k) os << (k ? "," : "") << v[k];
  return os.str() + "\n";
}

// A plot of one summary scalar against M/m, one series per group.
void scalar_vs_mass(const SweepData& d, FigureOutput& out, const std::vector<std::string>& keys,
                    const std::string& group, const std::string& key, const std::string& ylabel, bool logx,
                    const std::string& png, const std::string& title) {
  Plot plot{png, title, "M/m", ylabel, logx, false, "", {}, {}};
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,v_wall," << key << "," << key << "_error,max_packing_fraction\n";
  std::ostringstream md;
  md << "| point | " << ylabel << " |\n|---|---|\n";
  for (const auto& g : group_by(d, keys)) {
    Plot::Series s{series_label(*g.front(), keys), {}};
    for (const auto* p : g) {
      if (!p->has(group, key)) {
        out.warnings.push_back(out.id + ": point " + p->name + " left out: '" + p->dir + "/summary.json' has no " +
                               group + "." + key);
        continue;
      }
      s.points.push_back({p->param("mass_ratio"), p->value(group, key), p->error(group, key)});
      csv << csv_line({p->param("alpha"), p->param("alpha_p"), p->param("mass_ratio"), p->param("v_wall"),
                       p->value(group, key), p->error(group, key), p->value("gas", "max_packing_fraction")});
      md << "| " << p->name << " | " << pm(p->value(group, key), p->error(group, key)) << " |\n";
      out.numbers[p->name][key] = ve({p->value(group, key), p->error(group, key)});
    }
    plot.series.push_back(s);
  }
  add_plot_files(out, csv.str(), {plot});
  out.markdown += md.str();
}

void figure_traces(const SweepData& d, FigureOutput& out) {
  Plot plot{"fig1_traces.png",
            "Z*(τ) of the piston",
            "τ (collisions per particle)",
            "Z* = Z g_0/v_W^2",
            false,
            false,
            "",
            {},
            {}};
  std::ostringstream csv;
  csv << "mass_ratio,tau,Z_star\n";
  for (const auto& p : d.points) {
    const ScaledUnits u = units_of(p);
    Plot::Series s{"M/m = " + p.param_text("mass_ratio"), {}};
    const CsvTable series = read_csv_table(p.dir + "/timeseries.csv");
    const int trajectory = series.column("trajectory"), tau_column = series.column("tau"),
              z_column = series.column("Z");
    double tau0 = -1;
    for (std::size_t k = 0; k < series.rows.size(); ++k) {
      if (series.text(k, trajectory) != "0") continue;  // the first trajectory's trace
      const double tau = series.number(k, tau_column), z = series.number(k, z_column) / u.length;
      if (tau0 < 0) tau0 = tau;
      s.points.push_back({tau - tau0, z, -1});
      csv << csv_line({p.param("mass_ratio"), tau - tau0, z});
    }
    plot.series.push_back(s);
    const Value L{p.value("piston", "L") / u.length, p.error("piston", "L") / u.length};
    const Value sigma{p.value("piston", "sigma") / u.length, p.error("piston", "sigma") / u.length};
    out.markdown += "- " + p.name + ": L* = " + pm(L.v, L.e) + ", σ*_Z = " + pm(sigma.v, sigma.e) + "\n";
    out.numbers[p.name] = {{"L_star", ve(L)}, {"sigma_star", ve(sigma)}};
  }
  add_plot_files(out, csv.str(), {plot});
}

void figure_pdf(const SweepData& d, FigureOutput& out) {
  Plot lin{"fig2_linear.png", "P(ℓ), linear scale", "ℓ = (Z - L)/σ_Z", "P(ℓ)", false, false, "", {}, {}};
  Plot log{"fig2_log.png", "P(ℓ), log scale", "ℓ = (Z - L)/σ_Z", "P(ℓ)", false, true, "set yrange [1e-5:1]\n", {}, {}};
  const std::string gauss = "exp(-x*x/2)/sqrt(2*pi) with lines dt 2 lc rgb 'black' title 'unit Gaussian'";
  lin.functions = log.functions = {gauss};
  std::ostringstream csv;
  csv << "mass_ratio,ell,p,p_error,gaussian\n";
  for (const auto& p : d.points) {
    Plot::Series s{"M/m = " + p.param_text("mass_ratio"), {}};
    const CsvTable hist = read_csv_table(p.dir + "/hist_ell.csv");
    const int ell_column = hist.column("ell"), p_column = hist.column("p"), error_column = hist.column("p_error");
    for (std::size_t k = 0; k < hist.rows.size(); ++k) {
      const double ell = hist.number(k, ell_column), pr = hist.number(k, p_column);
      const double pe = hist.number(k, error_column);
      if (pr <= 0) continue;
      s.points.push_back({ell, pr, pe});
      csv << csv_line({p.param("mass_ratio"), ell, pr, pe, std::exp(-0.5 * ell * ell) / std::sqrt(2 * kPi)});
    }
    lin.series.push_back(s);
    log.series.push_back(s);
    const Value ell3{p.value("piston", "ell3"), p.error("piston", "ell3")};
    const Value ell4{p.value("piston", "ell4"), p.error("piston", "ell4")};
    out.markdown += "- " + p.name + ": <ℓ³> = " + pm(ell3.v, ell3.e) + ", <ℓ⁴> = " + pm(ell4.v, ell4.e) + "\n";
    out.numbers[p.name] = {{"ell3", ve(ell3)}, {"ell4", ve(ell4)}};
  }
  add_plot_files(out, csv.str(), {lin, log});
}

void table_moments(const SweepData& d, FigureOutput& out) {
  std::ostringstream csv, md;
  csv << "alpha,alpha_p,mass_ratio,ell3,ell3_error,ell4,ell4_error\n";
  md << "| α | α_P | M/m | <ℓ³> | <ℓ⁴> |\n|---|---|---|---|---|\n";
  Plot p3{"table3_ell3.png",
          "<ℓ^3> against M/m",
          "M/m",
          "<ℓ^3>",
          true,
          false,
          "",
          {},
          {"0 with lines dt 2 lc rgb 'black' title 'Gaussian'"}};
  Plot p4{"table3_ell4.png",
          "<ℓ^4> against M/m",
          "M/m",
          "<ℓ^4>",
          true,
          false,
          "",
          {},
          {"3 with lines dt 2 lc rgb 'black' title 'Gaussian'"}};
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    Plot::Series s3{series_label(*g.front(), {"alpha", "alpha_p"}), {}}, s4 = s3;
    for (const auto* p : g) {
      const double e3 = p->value("piston", "ell3"), e3e = p->error("piston", "ell3");
      const double e4 = p->value("piston", "ell4"), e4e = p->error("piston", "ell4");
      csv << csv_line({p->param("alpha"), p->param("alpha_p"), p->param("mass_ratio"), e3, e3e, e4, e4e});
      md << "| " << p->param_text("alpha") << " | " << p->param_text("alpha_p") << " | " << p->param_text("mass_ratio")
         << " | " << pm(e3, e3e) << " | " << pm(e4, e4e) << " |\n";
      s3.points.push_back({p->param("mass_ratio"), e3, e3e});
      s4.points.push_back({p->param("mass_ratio"), e4, e4e});
      out.numbers[p->name] = {{"ell3", ve({e3, e3e})}, {"ell4", ve({e4, e4e})}};
    }
    p3.series.push_back(s3);
    p4.series.push_back(s4);
  }
  add_plot_files(out, csv.str(), {p3, p4});
  out.markdown += md.str();
}

void figure_vwall(const SweepData& d, FigureOutput& out) {
  std::ostringstream csv;
  csv << "v_wall,L_star,L_star_error,sigma_star,sigma_star_error,max_packing_fraction\n";
  Plot ps{"fig4_sigma_star.png",
          "σ*_Z against v_W (dilute limit: constant)",
          "v_W",
          "σ*_Z = σ_Z g_0/v_W^2",
          true,
          false,
          "",
          {},
          {}};
  Plot pl{
      "fig4_L_star.png", "L* against v_W (dilute limit: constant)", "v_W", "L* = L g_0/v_W^2", true, false, "", {}, {}};
  Plot::Series ss{"σ*_Z", {}}, sl{"L*", {}};
  std::vector<double> ys, es, yl, el;
  std::vector<const PointData*> sorted;
  for (const auto& p : d.points) sorted.push_back(&p);
  std::sort(sorted.begin(), sorted.end(), [](auto a, auto b) { return a->param("v_wall") < b->param("v_wall"); });
  const double limit = d.plan.value("max_packing_fraction", 1.0);
  for (const auto* p : sorted) {
    const ScaledUnits u = units_of(*p);
    const Value L{p->value("piston", "L") / u.length, p->error("piston", "L") / u.length};
    const Value s{p->value("piston", "sigma") / u.length, p->error("piston", "sigma") / u.length};
    csv << csv_line({p->param("v_wall"), L.v, L.e, s.v, s.e, p->value("gas", "max_packing_fraction")});
    ss.points.push_back({p->param("v_wall"), s.v, s.e});
    sl.points.push_back({p->param("v_wall"), L.v, L.e});
    const bool has_errors = std::isfinite(s.e) && s.e > 0 && std::isfinite(L.e) && L.e > 0;
    if (!has_errors)
      out.warnings.push_back(out.id + ": point " + p->name +
                             " left out of the means: no error of L* or sigma* (too few blocks; run it longer)");
    if (has_errors && p->value("gas", "max_packing_fraction") <= limit) {
      ys.push_back(s.v), es.push_back(s.e), yl.push_back(L.v), el.push_back(L.e);
    }
  }
  ps.series = {ss};
  pl.series = {sl};
  add_plot_files(out, csv.str(), {ps, pl});
  if (ys.size() >= 2) {
    const auto ms = weighted_mean(ys, es), ml = weighted_mean(yl, el);
    const int dof = static_cast<int>(ys.size()) - 1;
    out.markdown += "v_W independence over the " + std::to_string(ys.size()) +
                    " dilute points: σ*_Z = " + pm(ms[0], ms[1]) + " (chi2/dof about the mean " +
                    format_number(ms[2], 3) + "/" + std::to_string(dof) + "), L* = " + pm(ml[0], ml[1]) +
                    " (chi2/dof " + format_number(ml[2], 3) + "/" + std::to_string(dof) + ")\n";
    out.numbers["sigma_star_mean"] = {{"value", ms[0]}, {"error", ms[1]}, {"chi2", ms[2]}, {"dof", dof}};
    out.numbers["L_star_mean"] = {{"value", ml[0]}, {"error", ml[1]}, {"chi2", ml[2]}, {"dof", dof}};
  }
}

double analysis_option(const SweepData& d, const std::string& key, double fallback) {
  if (d.plan.contains("analysis") && d.plan["analysis"].contains(key)) return d.plan["analysis"][key].get<double>();
  return fallback;
}

// An (alpha, alpha_P) group's T_eff, kappa and slopes by both methods, with the plan's law and
// local-slope options; its warnings go to the figure's.
TeffGroup teff_group_of(const SweepData& d, const std::vector<const PointData*>& g, FigureOutput& out) {
  MassLaw law = MassLaw::log;
  if (d.plan.contains("analysis") && d.plan["analysis"].contains("law"))
    mass_law_from_key(d.plan["analysis"]["law"].get<std::string>(), law);
  LocalSlopeMethod local;
  local.window = static_cast<int>(analysis_option(d, "derivative_window", local.window));
  local.degree = static_cast<int>(analysis_option(d, "derivative_degree", local.degree));
  TeffGroup tg = teff_group(g, series_label(*g.front(), {"alpha", "alpha_p"}), law, local);
  for (const auto& w : tg.warnings) out.warnings.push_back(out.id + ": " + w);
  if (!tg.local.ok)
    out.warnings.push_back(out.id + ": " + tg.label + ": " + std::to_string(tg.points.size()) +
                           " masses with errors: a derivative dL*/dM needs at least 3");
  return tg;
}

std::string method_title(const std::string& label, SlopeMethod m) {
  return label + " (" + slope_method_label(m) + ")";
}

void figure_teff(const SweepData& d, FigureOutput& out) {
  Plot pL{"fig8_fit.png", "L* and the fitted law", "M/m", "L*", true, false, "", {}, {}};
  Plot pTL{"fig8_Teff_over_TL.png",
           "T_{eff}/T_L against M/m (fit and model-free dL/dM)",
           "M/m",
           "T_{eff}/T_L",
           true,
           false,
           "",
           {},
           {}};
  Plot pTP{"fig8_Teff_over_TP.png",
           "T_{eff}/T_P against M/m (fit and model-free dL/dM)",
           "M/m",
           "T_{eff}/T_P",
           true,
           false,
           "",
           {},
           {}};
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,L_star,L_star_error,dLstar_dmu,dLstar_dmu_error,Teff_star,Teff_star_error,"
         "Teff_over_TL,Teff_over_TL_error,Teff_over_TP,Teff_over_TP_error,dLstar_dmu_model_free,"
         "dLstar_dmu_model_free_error,Teff_star_model_free,Teff_star_model_free_error,Teff_over_TL_model_free,"
         "Teff_over_TL_model_free_error,Teff_over_TP_model_free,Teff_over_TP_model_free_error\n";
  int c = 0;
  int flat_count[2][2] = {{0, 0}, {0, 0}};  // per method: groups not flat, flat
  std::string conclusion;
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group_of(d, g, out);
    out.markdown += "- " + tg.label + ": " + fit_text(tg) + "\n";
    out.numbers["fits"].push_back(fit_json(tg));
    Plot::Series sl{tg.label, {}};
    for (const auto& t : tg.points) sl.points.push_back({t.mu, t.L_star.v, t.L_star.e});
    pL.series.push_back(sl);
    ++c;
    if (tg.ok) {
      std::string law = format_number(tg.fit.params[0], 10) + "*log(1+" + format_number(tg.fit.params[1], 10) + "/x)";
      if (tg.law == MassLaw::log_corrected) law += "*(1+" + format_number(tg.fit.params[2], 10) + "/x)";
      pL.functions.push_back(law + " with lines dt 2 lc " + std::to_string(c) + " title 'fit'");
    }
    if (tg.points.empty()) continue;
    out.markdown +=
        "\n  | M/m | T_eff/T_L (fit) | T_eff/T_L (model-free) | T_eff/T_P (fit) | T_eff/T_P (model-free) |\n"
        "  |---|---|---|---|---|\n";
    for (SlopeMethod m : kSlopeMethods) {
      if (!tg.has(m)) continue;
      Plot::Series stl{method_title(tg.label, m), {}}, stp{method_title(tg.label, m), {}};
      for (const auto& t : tg.points) {
        const Value rl = ratio(t.by(m).teff, t.TL), rp = ratio(t.by(m).teff, t.TP);
        if (std::isfinite(rl.v)) stl.points.push_back({t.mu, rl.v, rl.e});
        if (std::isfinite(rp.v)) stp.points.push_back({t.mu, rp.v, rp.e});
      }
      pTL.series.push_back(stl);
      pTP.series.push_back(stp);
    }
    for (const auto& t : tg.points) {
      const Value rl[2] = {ratio(t.fit.teff, t.TL), ratio(t.model_free.teff, t.TL)};
      const Value rp[2] = {ratio(t.fit.teff, t.TP), ratio(t.model_free.teff, t.TP)};
      const Value nan{std::nan(""), std::nan("")};
      auto pick = [&](SlopeMethod m, Value v) { return tg.has(m) ? v : nan; };
      const Value f_slope = pick(SlopeMethod::fit, t.fit.slope), f_teff = pick(SlopeMethod::fit, t.fit.teff),
                  f_rl = pick(SlopeMethod::fit, rl[0]), f_rp = pick(SlopeMethod::fit, rp[0]);
      const Value m_slope = pick(SlopeMethod::model_free, t.model_free.slope),
                  m_teff = pick(SlopeMethod::model_free, t.model_free.teff),
                  m_rl = pick(SlopeMethod::model_free, rl[1]), m_rp = pick(SlopeMethod::model_free, rp[1]);
      csv << csv_line({tg.alpha,  tg.alpha_p, t.mu,     t.L_star.v, t.L_star.e, f_slope.v, f_slope.e,
                       f_teff.v,  f_teff.e,   f_rl.v,   f_rl.e,     f_rp.v,     f_rp.e,    m_slope.v,
                       m_slope.e, m_teff.v,   m_teff.e, m_rl.v,     m_rl.e,     m_rp.v,    m_rp.e});
      out.numbers[t.p->name] = {{"dLstar_dmu", both_json(f_slope, m_slope)},
                                {"Teff_star", both_json(f_teff, m_teff)},
                                {"Teff_over_TL", both_json(f_rl, m_rl)},
                                {"Teff_over_TP", both_json(f_rp, m_rp)}};
      out.markdown += "  | " + format_number(t.mu, 6) + " | " + pm(f_rl.v, f_rl.e) + " | " + pm(m_rl.v, m_rl.e) +
                      " | " + pm(f_rp.v, f_rp.e) + " | " + pm(m_rp.v, m_rp.e) + " |\n";
    }
    out.markdown += "\n";
    // The research's conclusion: T_eff/T_P does not depend on M/m.
    nlohmann::json trend = {{"alpha", tg.alpha}, {"alpha_p", tg.alpha_p}};
    std::string line = "  - T_eff/T_P against ln(M/m) (the research: flat):";
    for (SlopeMethod m : kSlopeMethods) {
      const FitResult f = tg.has(m) ? teff_over_tp_trend(tg, m) : FitResult{};
      if (!f.converged) continue;
      const double dev = f.params[1] / f.error(1);
      const bool flat = std::abs(dev) < 2;
      ++flat_count[m == SlopeMethod::fit ? 0 : 1][flat ? 1 : 0];
      conclusion += std::string(" ") + tg.label + ", " + slope_method_label(m) + ": " + pm(f.params[1], f.error(1)) +
                    " (" + format_number(dev, 2) + " SE: " + (flat ? "holds" : "does not hold") + ");";
      trend["slope"][slope_method_key(m)] = ve({f.params[1], f.error(1)});
      trend["deviation_se"][slope_method_key(m)] = dev;
      trend["flat"][slope_method_key(m)] = flat;
      line += std::string(" ") + slope_method_label(m) + " slope " + pm(f.params[1], f.error(1)) + " (" +
              format_number(dev, 2) + " SE: " + (flat ? "flat" : "not flat") + ");";
    }
    if (trend.contains("slope")) {
      out.numbers["trends"].push_back(trend);
      out.markdown += line + "\n";
    }
  }
  out.markdown +=
      "\n**The research's conclusion, T_eff/T_P flat in M/m** (slope against ln(M/m) within 2 SE of 0):" + conclusion;
  for (SlopeMethod m : kSlopeMethods) {
    const int k = m == SlopeMethod::fit ? 0 : 1;
    out.markdown += std::string(" ") + slope_method_label(m) + " holds in " + std::to_string(flat_count[k][1]) +
                    " of " + std::to_string(flat_count[k][0] + flat_count[k][1]) + " groups;";
  }
  out.markdown += "\n";
  add_plot_files(out, csv.str(), {pL, pTL, pTP});
}

void figure_plateau(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  std::ostringstream csv;
  csv << "alpha,alpha_p,one_minus_alpha2,b,b_error,b_model_free,b_model_free_error\n";
  // per method, per alpha_P: (1 - alpha^2, b, error)
  std::map<double, std::vector<std::array<double, 3>>> by_alpha_p[2];
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group_of(d, g, out);
    out.numbers["fits"].push_back(fit_json(tg));
    if (!tg.ok) out.warnings.push_back("fig9: " + tg.label + ": " + fit_text(tg));
    const Value b[2] = {tg.ok ? plateau(tg, from, SlopeMethod::fit) : Value{std::nan(""), std::nan("")},
                        tg.local.ok ? plateau(tg, from, SlopeMethod::model_free) : Value{std::nan(""), std::nan("")}};
    if (!std::isfinite(b[0].v) && !std::isfinite(b[1].v)) continue;
    const double x = 1 - tg.alpha * tg.alpha;
    csv << csv_line({tg.alpha, tg.alpha_p, x, b[0].v, b[0].e, b[1].v, b[1].e});
    for (int k = 0; k < 2; ++k)
      if (std::isfinite(b[k].v)) by_alpha_p[k][tg.alpha_p].push_back({x, b[k].v, b[k].e});
    out.numbers["plateaus"].push_back({{"alpha", tg.alpha}, {"alpha_p", tg.alpha_p}, {"b", both_json(b[0], b[1])}});
    out.markdown += "- " + tg.label + ": b = " + pm(b[0].v, b[0].e) + " (fit), " + pm(b[1].v, b[1].e) +
                    " (model-free), M/m >= " + format_number(from, 6) + "; " + fit_text(tg) + "\n";
  }
  Plot p{"fig9_plateau.png", "plateau b of T_{eff}/T_P against 1 - α^2", "1 - α^2", "b", false, false, "", {}, {}};
  std::map<double, nlohmann::json> lines;  // per alpha_P
  std::string conclusion;
  int c = 0;
  for (SlopeMethod m : kSlopeMethods) {
    const int k = m == SlopeMethod::fit ? 0 : 1;
    for (const auto& [ap, pts] : by_alpha_p[k]) {
      Plot::Series s{method_title("α_P = " + format_number(ap, 6), m), pts};
      std::sort(s.points.begin(), s.points.end());
      p.series.push_back(s);
      ++c;
      if (pts.size() < 2) continue;
      std::vector<double> x, y, e;
      for (const auto& q : pts) x.push_back(q[0]), y.push_back(q[1]), e.push_back(q[2]);
      const FitResult f = inflated(fit_line(x, y, e));
      p.functions.push_back(format_number(f.params[0], 10) + "+" + format_number(f.params[1], 10) +
                            "*x with lines dt 2 lc " + std::to_string(c) + " title " +
                            gp_quote(method_title("line, α_P = " + format_number(ap, 6), m)));
      out.markdown += "- straight line, α_P = " + format_number(ap, 6) + ", " + slope_method_label(m) +
                      ": b = c0 + c1 (1 - α²) with c0 = " + pm(f.params[0], f.error(0)) +
                      ", c1 = " + pm(f.params[1], f.error(1)) + ", chi2/dof = " + format_number(f.chi2, 4) + "/" +
                      std::to_string(f.dof) + "\n";
      nlohmann::json& line = lines[ap];
      const char* key = slope_method_key(m);
      line["alpha_p"] = ap;
      line["intercept"][key] = ve({f.params[0], f.error(0)});
      line["slope"][key] = ve({f.params[1], f.error(1)});
      line["covariance"][key] = f.covariance;
      line["chi2"][key] = f.chi2;
      line["dof"][key] = f.dof;
      // The research's conclusion: b is a straight line in 1 - alpha^2.
      const double limit = chi2_quantile_95(f.dof);
      const bool straight = f.dof > 0 && f.chi2 <= limit;
      line["straight"][key] = straight;
      conclusion +=
          std::string(" ") + slope_method_label(m) + ", α_P = " + format_number(ap, 6) + ": chi2/dof " +
          format_number(f.chi2, 3) + "/" + std::to_string(f.dof) +
          (f.dof > 0 ? " (95% limit " + format_number(limit, 3) + "): " + (straight ? "holds" : "does not hold")
                     : std::string(": too few points to test")) +
          ";";
    }
  }
  if (!conclusion.empty()) out.markdown += "\n**The research's conclusion, b linear in 1 - α²**:" + conclusion + "\n";
  for (auto& [ap, line] : lines) out.numbers["line_fits"].push_back(line);
  add_plot_files(out, csv.str(), {p});
}

void figure_kappa(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  Plot pk{
      "fig10_kappa.png", "κ = -(m/L) dL/dM against M/m (fit and model-free dL/dM)", "M/m", "κ", true, true, "", {}, {}};
  Plot pr{
      "fig10_ratio.png", "σ_Z^2 m g_0/(L b T_P) against M/m", "M/m", "σ_Z^2 m g_0 / (L b T_P)", true, true, "", {}, {}};
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,kappa,kappa_error,scaled_variance,scaled_variance_error,b,kappa_model_free,"
         "kappa_model_free_error,scaled_variance_model_free,scaled_variance_model_free_error,b_model_free\n";
  int c = 0;
  bool reference_drawn = false;
  std::string conclusion;
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group_of(d, g, out);
    out.numbers["fits"].push_back(fit_json(tg));
    out.markdown += "- " + tg.label + ": " + fit_text(tg) + "\n";
    const Value nan{std::nan(""), std::nan("")};
    Value b[2] = {nan, nan};
    std::vector<std::array<Value, 2>> kappa(tg.points.size(), {nan, nan}), scaled(tg.points.size(), {nan, nan});
    nlohmann::json slope_json = {{"alpha", tg.alpha}, {"alpha_p", tg.alpha_p}};
    for (SlopeMethod m : kSlopeMethods) {
      if (!tg.has(m)) continue;
      const int k = m == SlopeMethod::fit ? 0 : 1;
      b[k] = plateau(tg, from, m);
      Plot::Series sk{method_title(tg.label, m), {}}, sr{method_title(tg.label, m), {}};
      for (std::size_t i = 0; i < tg.points.size(); ++i) {
        const TeffPoint& t = tg.points[i];
        if (!std::isfinite(t.by(m).kappa.v)) continue;
        kappa[i][k] = t.by(m).kappa;
        // sigma^2 m g0/(L b T_P) = sigma*^2 / (L* b T_P*) in scaled units
        const double v = t.sigma_star.v * t.sigma_star.v / (t.L_star.v * b[k].v * t.TP.v);
        const double e =
            v * std::sqrt(std::pow(2 * t.sigma_star.e / t.sigma_star.v, 2) + std::pow(t.L_star.e / t.L_star.v, 2) +
                          std::pow(t.TP.e / t.TP.v, 2) + std::pow(b[k].e / b[k].v, 2));
        scaled[i][k] = {v, e};
        sk.points.push_back({t.mu, t.by(m).kappa.v, t.by(m).kappa.e});
        if (std::isfinite(v)) sr.points.push_back({t.mu, v, e});
      }
      pk.series.push_back(sk);
      pr.series.push_back(sr);
      ++c;
      const FitResult f = kappa_power_law(tg, m);
      const char* key = slope_method_key(m);
      if (!f.converged) continue;
      out.markdown += "  - log-log slope of κ against M/m (" + std::string(slope_method_label(m)) +
                      "): " + pm(f.params[1], f.error(1)) +
                      " (power law: -0.75), chi2/dof = " + format_number(f.chi2, 4) + "/" + std::to_string(f.dof) +
                      "\n";
      slope_json["slope"][key] = ve({f.params[1], f.error(1)});
      slope_json["chi2"][key] = f.chi2;
      slope_json["dof"][key] = f.dof;
      // The research's conclusion: kappa ~ (M/m)^(-3/4).
      const double dev = (f.params[1] + 0.75) / f.error(1);
      slope_json["deviation_se_from_three_quarters"][key] = dev;
      conclusion += std::string(" ") + tg.label + ", " + slope_method_label(m) + ": " + pm(f.params[1], f.error(1)) +
                    ", " + format_number(dev, 2) + " SE from -3/4 (" + (std::abs(dev) < 2 ? "holds" : "does not hold") +
                    ");";
      pk.functions.push_back(format_number(std::exp(f.params[0]), 10) + "*x**(" + format_number(f.params[1], 10) +
                             ") with lines dt 3 lc " + std::to_string(c) + " title " +
                             gp_quote(method_title("power law", m)));
    }
    if (slope_json.contains("slope")) out.numbers["kappa_slopes"].push_back(slope_json);
    for (std::size_t i = 0; i < tg.points.size(); ++i) {
      const TeffPoint& t = tg.points[i];
      csv << csv_line({tg.alpha, tg.alpha_p, t.mu, kappa[i][0].v, kappa[i][0].e, scaled[i][0].v, scaled[i][0].e, b[0].v,
                       kappa[i][1].v, kappa[i][1].e, scaled[i][1].v, scaled[i][1].e, b[1].v});
      out.numbers[t.p->name] = {{"kappa", both_json(kappa[i][0], kappa[i][1])},
                                {"scaled_variance", both_json(scaled[i][0], scaled[i][1])}};
    }
    if (!reference_drawn && !tg.points.empty() && tg.local.ok) {
      const TeffPoint& mid = tg.points[tg.points.size() / 2];
      if (std::isfinite(mid.model_free.kappa.v)) {
        pk.functions.push_back(format_number(mid.model_free.kappa.v * std::pow(mid.mu, 0.75), 10) +
                               "*x**(-0.75) with lines dt 2 lc rgb 'black' title '(M/m)^{-3/4}'");
        reference_drawn = true;
      }
    }
  }
  if (!conclusion.empty())
    out.markdown +=
        "\n**The research's conclusion, κ ∝ (M/m)^(-3/4)** (log-log slope within 2 SE of -3/4):" + conclusion + "\n";
  add_plot_files(out, csv.str(), {pk, pr});
}

void figure_joint(const SweepData& d, FigureOutput& out) {
  std::ostringstream gp, csv;
  gp << std::setprecision(10);  // the histogram's digits as hist_zv.csv has them
  csv << std::setprecision(10);
  gp << "# gnuplot script written by vibropiston analyze; run it in this directory\n";
  csv << "point,ell,u,p_joint,p_product\n";
  int k = 0;
  for (const auto& p : d.points) {
    const CsvTable hist = read_csv_table(p.dir + "/hist_zv.csv");
    const int ell_lo = hist.column("ell_lo"), ell_hi = hist.column("ell_hi"), u_lo = hist.column("u_lo"),
              u_hi = hist.column("u_hi"), joint = hist.column("p_joint"), product = hist.column("p_product");
    const std::string png = "fig11_" + std::to_string(++k) + ".png";
    gp << "$j" << k << " << EOD\n";
    std::string last;
    for (std::size_t r = 0; r < hist.rows.size(); ++r) {
      if (!last.empty() && hist.text(r, ell_lo) != last) gp << "\n";  // a new row of the grid
      last = hist.text(r, ell_lo);
      const double ell = 0.5 * (hist.number(r, ell_lo) + hist.number(r, ell_hi));
      const double u = 0.5 * (hist.number(r, u_lo) + hist.number(r, u_hi));
      const double pj = hist.number(r, joint), pp = hist.number(r, product);
      gp << ell << ' ' << u << ' ' << pj << ' ' << pp << "\n";
      csv << p.name << ',' << ell << ',' << u << ',' << pj << ',' << pp << "\n";
    }
    gp << "EOD\nreset\nset terminal pngcairo size 1200,560 enhanced font 'DejaVu Sans,12'\n"
       << "set output '" << png << "'\nset multiplot layout 1,2 title " << gp_quote(p.name) << "\n"
       << "set xlabel 'ℓ = (Z - L)/σ_Z'\nset ylabel 'u = V/σ_V'\nset view map\nset contour base\n"
       << "set cntrparam levels discrete 0.001,0.003,0.01,0.03,0.1\nunset surface\nset key off\n"
       << "set title 'joint P(ℓ, u)'\nsplot $j" << k << " using 1:2:3 with lines\n"
       << "set title 'product P(ℓ) P(u)'\nsplot $j" << k << " using 1:2:4 with lines\nunset multiplot\nunset output\n";
    out.pngs.push_back(png);
    const Value cv{p.value("zv", "corr_z_v"), p.error("zv", "corr_z_v")};
    const Value cv2{p.value("zv", "corr_z_v2"), p.error("zv", "corr_z_v2")};
    const double dist = p.summary["zv"].value("joint_product_distance", std::nan(""));
    out.markdown += "- " + p.name + ": corr(Z, V) = " + pm(cv.v, cv.e) +
                    " (zero in any steady state), corr(Z, V²) = " + pm(cv2.v, cv2.e) +
                    ", total-variation distance joint vs product = " + format_number(dist, 3) + "\n";
    out.numbers[p.name] = {{"corr_z_v", ve(cv)}, {"corr_z_v2", ve(cv2)}, {"joint_product_distance", dist}};
  }
  out.files.push_back({"fig11.csv", csv.str()});
  out.files.push_back({"fig11.gp", gp.str()});
  out.gnuplot_script = "fig11.gp";
}

void figure_fdt(const SweepData& d, FigureOutput& out) {
  Plot p{"fdt_Teff.png",
         "equilibrium: T_{eff}/T_w, T_P/T_w, T_L/T_w (all 1)",
         "M/m",
         "temperature / T_w",
         true,
         false,
         "",
         {},
         {"1 with lines dt 2 lc rgb 'black' title 'T_w'"}};
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,Teff_over_Tw,Teff_error,TP_over_Tw,TP_error,TL_over_Tw,TL_error,deviation_se,"
         "Teff_over_Tw_model_free,Teff_model_free_error,deviation_se_model_free\n";
  bool all_ok[2] = {true, true};
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group_of(d, g, out);
    out.markdown += "- " + fit_text(tg) + "\n";
    out.numbers["fits"].push_back(fit_json(tg));
    for (SlopeMethod m : kSlopeMethods) all_ok[m == SlopeMethod::fit ? 0 : 1] &= tg.has(m);
    Plot::Series se[2] = {{"T_{eff}/T_w (fit)", {}}, {"T_{eff}/T_w (model-free)", {}}}, sp{"T_P/T_w", {}},
                 sl{"T_L/T_w", {}};
    out.markdown +=
        "\n| M/m | T_eff/T_w (fit) | dev/SE | error | T_eff/T_w (model-free) | dev/SE | error | T_P/T_w | T_L/T_w "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& t : tg.points) {
      double dev[2];
      bool ok[2];
      std::string cells;
      for (SlopeMethod m : kSlopeMethods) {
        const int k = m == SlopeMethod::fit ? 0 : 1;
        const Value te = tg.has(m) ? t.by(m).teff : Value{std::nan(""), std::nan("")};
        dev[k] = (te.v - 1) / te.e;
        ok[k] = std::abs(dev[k]) < 3 && te.e < 0.05;  // (false for NaN)
        all_ok[k] = all_ok[k] && ok[k];
        if (std::isfinite(te.v)) se[k].points.push_back({t.mu, te.v, te.e});
        cells += " | " + pm(te.v, te.e) + " | " + format_number(dev[k], 2) + " | " + format_number(100 * te.e, 2) + "%";
      }
      sp.points.push_back({t.mu, t.TP.v, t.TP.e});
      sl.points.push_back({t.mu, t.TL.v, t.TL.e});
      const Value f = tg.has(SlopeMethod::fit) ? t.fit.teff : Value{std::nan(""), std::nan("")};
      const Value mf = tg.has(SlopeMethod::model_free) ? t.model_free.teff : Value{std::nan(""), std::nan("")};
      csv << csv_line(
          {tg.alpha, tg.alpha_p, t.mu, f.v, f.e, t.TP.v, t.TP.e, t.TL.v, t.TL.e, dev[0], mf.v, mf.e, dev[1]});
      out.markdown +=
          "| " + format_number(t.mu, 6) + cells + " | " + pm(t.TP.v, t.TP.e) + " | " + pm(t.TL.v, t.TL.e) + " |\n";
      out.numbers[t.p->name] = {
          {"Teff_over_Tw", both_json(f, mf)},
          {"deviation_se", {{"fit", finite_or_null(dev[0])}, {"model_free", finite_or_null(dev[1])}}},
          {"TP_over_Tw", ve(t.TP)},
          {"TL_over_Tw", ve(t.TL)},
          {"pass", {{"fit", ok[0]}, {"model_free", ok[1]}}}};
    }
    p.series = {se[0], se[1], sp, sl};
  }
  out.numbers["pass"] = {{"fit", all_ok[0]}, {"model_free", all_ok[1]}};
  out.markdown += "\nFluctuation-dissipation check (|T_eff/T_w - 1| < 3 SE and error < 5% at every M/m): fit-based " +
                  std::string(all_ok[0] ? "**pass**" : "**FAIL**") + ", model-free " +
                  (all_ok[1] ? "**pass**" : "**FAIL**") + "\n";
  add_plot_files(out, csv.str(), {p});
}

void figure_sigma_over_L(const SweepData& d, FigureOutput& out) {
  scalar_vs_mass(d, out, {"alpha"}, "piston", "sigma_over_L", "σ_Z/L", true, out.id + "_sigma_over_L.png", out.title);
}

void figure_sigma_over_L_alpha_p(const SweepData& d, FigureOutput& out) {
  scalar_vs_mass(d, out, {"alpha", "alpha_p"}, "piston", "sigma_over_L", "σ_Z/L", true, out.id + "_sigma_over_L.png",
                 out.title);
}

void figure_TP_over_TL(const SweepData& d, FigureOutput& out) {
  scalar_vs_mass(d, out, {"alpha", "alpha_p"}, "gas", "T_P_over_T_L", "T_P/T_L", true, "fig7_TP_over_TL.png",
                 out.title);
}

// The table of figures: a plan's "figure" field names the function that draws it.
struct FigureEntry {
  const char* figure;
  void (*draw)(const SweepData&, FigureOutput&);
};

constexpr FigureEntry kFigures[] = {
    {"1", figure_traces},     {"2", figure_pdf},          {"3", table_moments},
    {"4", figure_vwall},      {"5", figure_sigma_over_L}, {"6", figure_sigma_over_L_alpha_p},
    {"7", figure_TP_over_TL}, {"8", figure_teff},         {"9", figure_plateau},
    {"10", figure_kappa},     {"11", figure_joint},       {"fdt", figure_fdt},
};

}  // namespace

FigureOutput analyze_sweep(const SweepData& d) {
  FigureOutput out;
  const std::string fig = d.plan.value("figure", "");
  out.id = fig == "fdt" ? "fdt" : fig == "3" ? "table3" : "fig" + fig;
  out.title = d.plan.value("title", "");
  const double limit = d.plan.value("max_packing_fraction", 1.0);
  for (const auto& name : d.missing) out.warnings.push_back(out.id + ": point " + name + " has no result yet");
  for (const auto& p : d.points) {
    const double phi = p.value("gas", "max_packing_fraction");
    if (phi > limit)
      out.warnings.push_back(out.id + ": point " + p.name + " is not dilute: max packing fraction " +
                             format_number(phi, 3) + " > " + format_number(limit, 3) + " (the plan's threshold)");
  }
  if (d.points.empty()) {
    out.warnings.push_back(out.id + ": no finished points");
    return out;
  }
  const auto entry =
      std::find_if(std::begin(kFigures), std::end(kFigures), [&](const FigureEntry& f) { return fig == f.figure; });
  if (entry == std::end(kFigures)) throw InputError("plan.json: unknown figure '" + fig + "'");
  entry->draw(d, out);
  return out;
}

}  // namespace vp
