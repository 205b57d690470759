// The effective temperature's figures (8-10) and the exact equilibrium check: each group's
// T_eff by both derivatives of L*(M/m), its plateau b, kappa and kappa's slope.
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
#include "core/research/figures.hpp"
#include "core/research/fit.hpp"
#include "core/research/gnuplot.hpp"
#include "core/research/sweep_data.hpp"

namespace vp {

namespace {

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

}  // namespace

void figure_teff(const SweepData& d, FigureOutput& out) {
  Plot pL("fig8_fit.png", "L* and the fitted law", "M/m", "L*");
  pL.logx = true;
  Plot pTL("fig8_Teff_over_TL.png", "T_{eff}/T_L against M/m (fit and model-free dL/dM)", "M/m", "T_{eff}/T_L");
  pTL.logx = true;
  Plot pTP("fig8_Teff_over_TP.png", "T_{eff}/T_P against M/m (fit and model-free dL/dM)", "M/m", "T_{eff}/T_P");
  pTP.logx = true;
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
      ++flat_count[method_index(m)][flat ? 1 : 0];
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
    const int k = method_index(m);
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
  Plot p("fig9_plateau.png", "plateau b of T_{eff}/T_P against 1 - α^2", "1 - α^2", "b");
  std::map<double, nlohmann::json> lines;  // per alpha_P
  std::string conclusion;
  int c = 0;
  for (SlopeMethod m : kSlopeMethods) {
    const int k = method_index(m);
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
  Plot pk("fig10_kappa.png", "κ = -(m/L) dL/dM against M/m (fit and model-free dL/dM)", "M/m", "κ");
  pk.logx = true;
  pk.logy = true;
  Plot pr("fig10_ratio.png", "σ_Z^2 m g_0/(L b T_P) against M/m", "M/m", "σ_Z^2 m g_0 / (L b T_P)");
  pr.logx = true;
  pr.logy = true;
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
      const int k = method_index(m);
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

void figure_fdt(const SweepData& d, FigureOutput& out) {
  Plot p("fdt_Teff.png", "equilibrium: T_{eff}/T_w, T_P/T_w, T_L/T_w (all 1)", "M/m", "temperature / T_w");
  p.logx = true;
  p.functions = {"1 with lines dt 2 lc rgb 'black' title 'T_w'"};
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,Teff_over_Tw,Teff_error,TP_over_Tw,TP_error,TL_over_Tw,TL_error,deviation_se,"
         "Teff_over_Tw_model_free,Teff_model_free_error,deviation_se_model_free\n";
  bool all_ok[2] = {true, true};
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group_of(d, g, out);
    out.markdown += "- " + fit_text(tg) + "\n";
    out.numbers["fits"].push_back(fit_json(tg));
    for (SlopeMethod m : kSlopeMethods) all_ok[method_index(m)] &= tg.has(m);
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
        const int k = method_index(m);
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

}  // namespace vp
