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
      if (!p->has(group, key)) continue;
      s.points.push_back({p->param("mass_ratio"), p->value(group, key), p->error(group, key)});
      csv << csv_line({p->param("alpha"), p->param("alpha_p"), p->param("mass_ratio"), p->param("v_wall"),
                       p->value(group, key), p->error(group, key), p->value("gas", "max_packing_fraction")});
      md << "| " << p->name << " | " << pm(p->value(group, key), p->error(group, key)) << " |\n";
      out.numbers[p->name][key] = {{"value", p->value(group, key)}, {"error", p->error(group, key)}};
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
    const auto rows = read_csv(p.dir + "/timeseries.csv");
    double tau0 = -1;
    for (std::size_t k = 1; k < rows.size(); ++k) {
      if (rows[k].size() < 4 || rows[k][0] != "0") continue;
      const double tau = std::stod(rows[k][1]), z = std::stod(rows[k][3]) / u.length;
      if (tau0 < 0) tau0 = tau;
      s.points.push_back({tau - tau0, z, -1});
      csv << csv_line({p.param("mass_ratio"), tau - tau0, z});
    }
    plot.series.push_back(s);
    out.markdown +=
        "- " + p.name + ": L* = " + pm(p.value("piston", "L") / u.length, p.error("piston", "L") / u.length) +
        ", σ*_Z = " + pm(p.value("piston", "sigma") / u.length, p.error("piston", "sigma") / u.length) + "\n";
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
    const auto rows = read_csv(p.dir + "/hist_ell.csv");
    for (std::size_t k = 1; k < rows.size(); ++k) {
      if (rows[k].size() < 6) continue;
      const double ell = std::stod(rows[k][2]), pr = std::stod(rows[k][3]), pe = std::stod(rows[k][4]);
      if (pr <= 0) continue;
      s.points.push_back({ell, pr, pe});
      csv << csv_line({p.param("mass_ratio"), ell, pr, pe, std::exp(-0.5 * ell * ell) / std::sqrt(2 * kPi)});
    }
    lin.series.push_back(s);
    log.series.push_back(s);
    out.markdown += "- " + p.name + ": <ℓ³> = " + pm(p.value("piston", "ell3"), p.error("piston", "ell3")) +
                    ", <ℓ⁴> = " + pm(p.value("piston", "ell4"), p.error("piston", "ell4")) + "\n";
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
      out.numbers[p->name] = {{"ell3", {{"value", e3}, {"error", e3e}}}, {"ell4", {{"value", e4}, {"error", e4e}}}};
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
    if (p->value("gas", "max_packing_fraction") <= limit) {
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

void figure_teff(const SweepData& d, FigureOutput& out) {
  Plot pL{"fig8_fit.png", "L* and the fit A ln(1 + B m/M)", "M/m", "L*", true, false, "", {}, {}};
  Plot pTL{"fig8_Teff_over_TL.png", "T_{eff}/T_L against M/m", "M/m", "T_{eff}/T_L", true, false, "", {}, {}};
  Plot pTP{"fig8_Teff_over_TP.png", "T_{eff}/T_P against M/m", "M/m", "T_{eff}/T_P", true, false, "", {}, {}};
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,L_star,L_star_error,dLstar_dmu,dLstar_dmu_error,Teff_star,Teff_star_error,"
         "Teff_over_TL,Teff_over_TL_error,Teff_over_TP,Teff_over_TP_error\n";
  int c = 0;
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group(g, series_label(*g.front(), {"alpha", "alpha_p"}));
    out.markdown += "- " + tg.label + ": " + fit_text(tg) + "\n";
    out.numbers["fits"].push_back(fit_json(tg));
    Plot::Series sl{tg.label, {}}, stl{tg.label, {}}, stp{tg.label, {}};
    for (const auto& t : tg.points) sl.points.push_back({t.mu, t.L_star.v, t.L_star.e});
    pL.series.push_back(sl);
    if (!tg.ok) continue;
    pL.functions.push_back(format_number(tg.fit.params[0], 10) + "*log(1+" + format_number(tg.fit.params[1], 10) +
                           "/x) with lines dt 2 lc " + std::to_string(++c) + " title 'fit'");
    for (const auto& t : tg.points) {
      const Value rl = ratio(t.teff, t.TL), rp = ratio(t.teff, t.TP);
      stl.points.push_back({t.mu, rl.v, rl.e});
      stp.points.push_back({t.mu, rp.v, rp.e});
      csv << csv_line({tg.alpha, tg.alpha_p, t.mu, t.L_star.v, t.L_star.e, t.slope.v, t.slope.e, t.teff.v, t.teff.e,
                       rl.v, rl.e, rp.v, rp.e});
      out.numbers[t.p->name] = {{"Teff_over_TL", ve(rl)}, {"Teff_over_TP", ve(rp)}, {"Teff_star", ve(t.teff)}};
      out.markdown += "  - M/m = " + format_number(t.mu, 6) + ": T_eff/T_L = " + pm(rl.v, rl.e) +
                      ", T_eff/T_P = " + pm(rp.v, rp.e) + "\n";
    }
    pTL.series.push_back(stl);
    pTP.series.push_back(stp);
  }
  add_plot_files(out, csv.str(), {pL, pTL, pTP});
}

double analysis_option(const SweepData& d, const std::string& key, double fallback) {
  if (d.plan.contains("analysis") && d.plan["analysis"].contains(key)) return d.plan["analysis"][key].get<double>();
  return fallback;
}

void figure_plateau(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  std::ostringstream csv;
  csv << "alpha,alpha_p,one_minus_alpha2,b,b_error\n";
  std::map<double, std::vector<std::array<double, 3>>> by_alpha_p;
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group(g, series_label(*g.front(), {"alpha", "alpha_p"}));
    out.numbers["fits"].push_back(fit_json(tg));
    if (!tg.ok) {
      out.warnings.push_back("fig9: " + tg.label + ": " + fit_text(tg));
      continue;
    }
    const Value b = plateau(tg, from);
    if (!std::isfinite(b.v)) continue;
    const double x = 1 - tg.alpha * tg.alpha;
    csv << csv_line({tg.alpha, tg.alpha_p, x, b.v, b.e});
    by_alpha_p[tg.alpha_p].push_back({x, b.v, b.e});
    out.markdown +=
        "- " + tg.label + ": b = " + pm(b.v, b.e) + " (M/m >= " + format_number(from, 6) + "); " + fit_text(tg) + "\n";
  }
  Plot p{"fig9_plateau.png", "plateau b of T_{eff}/T_P against 1 - α^2", "1 - α^2", "b", false, false, "", {}, {}};
  int c = 0;
  for (const auto& [ap, pts] : by_alpha_p) {
    Plot::Series s{"α_P = " + format_number(ap, 6), pts};
    std::sort(s.points.begin(), s.points.end());
    p.series.push_back(s);
    ++c;
    if (pts.size() < 2) continue;
    std::vector<double> x, y, e;
    for (const auto& q : pts) x.push_back(q[0]), y.push_back(q[1]), e.push_back(q[2]);
    const FitResult f = fit_line(x, y, e);
    p.functions.push_back(format_number(f.params[0], 10) + "+" + format_number(f.params[1], 10) +
                          "*x with lines dt 2 lc " + std::to_string(c) +
                          " title 'line fit, α_P = " + format_number(ap, 6) + "'");
    out.markdown += "- straight line, α_P = " + format_number(ap, 6) +
                    ": b = c0 + c1 (1 - α²) with c0 = " + pm(f.params[0], f.error(0)) +
                    ", c1 = " + pm(f.params[1], f.error(1)) + ", chi2/dof = " + format_number(f.chi2, 4) + "/" +
                    std::to_string(f.dof) + "\n";
    out.numbers["line_fits"].push_back({{"alpha_p", ap},
                                        {"intercept", {{"value", f.params[0]}, {"error", f.error(0)}}},
                                        {"slope", {{"value", f.params[1]}, {"error", f.error(1)}}},
                                        {"covariance", f.covariance},
                                        {"chi2", f.chi2},
                                        {"dof", f.dof}});
  }
  add_plot_files(out, csv.str(), {p});
}

void figure_kappa(const SweepData& d, FigureOutput& out) {
  const double from = analysis_option(d, "plateau_mass_ratio", 60);
  Plot pk{"fig10_kappa.png", "κ = -(m/L) dL/dM against M/m", "M/m", "κ", true, true, "", {}, {}};
  Plot pr{
      "fig10_ratio.png", "σ_Z^2 m g_0/(L b T_P) against M/m", "M/m", "σ_Z^2 m g_0 / (L b T_P)", true, true, "", {}, {}};
  std::ostringstream csv;
  csv << "alpha,alpha_p,mass_ratio,kappa,kappa_error,scaled_variance,scaled_variance_error,b\n";
  int c = 0;
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group(g, series_label(*g.front(), {"alpha", "alpha_p"}));
    out.numbers["fits"].push_back(fit_json(tg));
    out.markdown += "- " + tg.label + ": " + fit_text(tg) + "\n";
    if (!tg.ok) continue;
    const Value b = plateau(tg, from);
    Plot::Series sk{tg.label, {}}, sr{tg.label, {}};
    std::vector<double> lx, ly, le;
    for (const auto& t : tg.points) {
      // sigma^2 m g0/(L b T_P) = sigma*^2 / (L* b T_P*) in scaled units
      const double v = t.sigma_star.v * t.sigma_star.v / (t.L_star.v * b.v * t.TP.v);
      const double ve_ =
          v * std::sqrt(std::pow(2 * t.sigma_star.e / t.sigma_star.v, 2) + std::pow(t.L_star.e / t.L_star.v, 2) +
                        std::pow(t.TP.e / t.TP.v, 2) + std::pow(b.e / b.v, 2));
      sk.points.push_back({t.mu, t.kappa.v, t.kappa.e});
      sr.points.push_back({t.mu, v, ve_});
      csv << csv_line({tg.alpha, tg.alpha_p, t.mu, t.kappa.v, t.kappa.e, v, ve_, b.v});
      lx.push_back(std::log(t.mu));
      ly.push_back(std::log(t.kappa.v));
      le.push_back(t.kappa.e / t.kappa.v);
    }
    pk.series.push_back(sk);
    pr.series.push_back(sr);
    if (lx.size() >= 2) {
      const FitResult f = fit_line(lx, ly, le);
      out.markdown += "  - log-log slope of κ against M/m: " + pm(f.params[1], f.error(1)) + " (power law: -0.75)\n";
      out.numbers["kappa_slopes"].push_back({{"alpha", tg.alpha},
                                             {"alpha_p", tg.alpha_p},
                                             {"slope", {{"value", f.params[1]}, {"error", f.error(1)}}},
                                             {"chi2", f.chi2},
                                             {"dof", f.dof}});
      pk.functions.push_back(format_number(std::exp(f.params[0]), 10) + "*x**(" + format_number(f.params[1], 10) +
                             ") with lines dt 3 lc " + std::to_string(++c) + " title 'fit'");
    }
    const double mid = tg.points[tg.points.size() / 2].mu;
    const double kmid = tg.points[tg.points.size() / 2].kappa.v;
    if (c <= 1)
      pk.functions.push_back(format_number(kmid * std::pow(mid, 0.75), 10) +
                             "*x**(-0.75) with lines dt 2 lc rgb 'black' title '(M/m)^{-3/4}'");
  }
  add_plot_files(out, csv.str(), {pk, pr});
}

void figure_joint(const SweepData& d, FigureOutput& out) {
  std::ostringstream gp, csv;
  gp << "# gnuplot script written by vibropiston analyze; run it in this directory\n";
  csv << "point,ell,u,p_joint,p_product\n";
  int k = 0;
  for (const auto& p : d.points) {
    const auto rows = read_csv(p.dir + "/hist_zv.csv");
    const std::string png = "fig11_" + std::to_string(++k) + ".png";
    gp << "$j" << k << " << EOD\n";
    std::string last;
    for (std::size_t r = 1; r < rows.size(); ++r) {
      if (rows[r].size() < 6) continue;
      if (!last.empty() && rows[r][0] != last) gp << "\n";
      last = rows[r][0];
      const double ell = 0.5 * (std::stod(rows[r][0]) + std::stod(rows[r][1]));
      const double u = 0.5 * (std::stod(rows[r][2]) + std::stod(rows[r][3]));
      gp << ell << ' ' << u << ' ' << rows[r][4] << ' ' << rows[r][5] << "\n";
      csv << p.name << ',' << ell << ',' << u << ',' << rows[r][4] << ',' << rows[r][5] << "\n";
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
  csv << "alpha,alpha_p,mass_ratio,Teff_over_Tw,Teff_error,TP_over_Tw,TP_error,TL_over_Tw,TL_error,deviation_se\n";
  bool all_ok = true;
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    const TeffGroup tg = teff_group(g, series_label(*g.front(), {"alpha", "alpha_p"}));
    out.markdown += "- " + fit_text(tg) + "\n";
    out.numbers["fits"].push_back(fit_json(tg));
    if (!tg.ok) {
      all_ok = false;
      continue;
    }
    Plot::Series se{"T_{eff}/T_w", {}}, sp{"T_P/T_w", {}}, sl{"T_L/T_w", {}};
    out.markdown +=
        "\n| M/m | T_eff/T_w | (T_eff/T_w - 1)/SE | relative error | T_P/T_w | T_L/T_w |\n|---|---|---|---|---|---|\n";
    for (const auto& t : tg.points) {
      const double dev = (t.teff.v - 1) / t.teff.e;
      const bool ok = std::abs(dev) < 3 && t.teff.e < 0.05;
      all_ok = all_ok && ok;
      se.points.push_back({t.mu, t.teff.v, t.teff.e});
      sp.points.push_back({t.mu, t.TP.v, t.TP.e});
      sl.points.push_back({t.mu, t.TL.v, t.TL.e});
      csv << csv_line({tg.alpha, tg.alpha_p, t.mu, t.teff.v, t.teff.e, t.TP.v, t.TP.e, t.TL.v, t.TL.e, dev});
      out.markdown += "| " + format_number(t.mu, 6) + " | " + pm(t.teff.v, t.teff.e) + " | " + format_number(dev, 2) +
                      " | " + format_number(100 * t.teff.e, 2) + "% | " + pm(t.TP.v, t.TP.e) + " | " +
                      pm(t.TL.v, t.TL.e) + " |\n";
      out.numbers[t.p->name] = {{"Teff_over_Tw", ve(t.teff)},
                                {"deviation_se", dev},
                                {"TP_over_Tw", ve(t.TP)},
                                {"TL_over_Tw", ve(t.TL)},
                                {"pass", ok}};
    }
    p.series = {se, sp, sl};
  }
  out.numbers["pass"] = all_ok;
  out.markdown +=
      std::string("\nFluctuation-dissipation check (|T_eff/T_w - 1| < 3 SE and error < 5% at every M/m): ") +
      (all_ok ? "**pass**" : "**FAIL**") + "\n";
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
