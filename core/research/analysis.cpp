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
#include "core/measure/stationarity.hpp"
#include "core/research/derived.hpp"
#include "core/research/figures.hpp"
#include "core/research/fit.hpp"
#include "core/research/gnuplot.hpp"
#include "core/research/sweep_data.hpp"

namespace vp {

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

namespace {

// A point's run found not stationary (summary.json's "stationarity"), quantity by quantity:
// its recorded drifts against this program's limit (a summary from a build with another limit
// is judged as today's runs are).
std::vector<std::string> stationarity_warnings(const PointData& p) {
  const nlohmann::json s = p.summary.value("stationarity", nlohmann::json::object());
  if (!s.contains("stationary")) return {};  // (a run from before the test was made)
  if (s["stationary"].is_null()) return {"stationarity not tested (too few bins in a third; run it longer)"};
  std::vector<std::string> out;
  const double limit = kStationarityLimitSe;
  const nlohmann::json quantities = s.value("quantities", nlohmann::json::object());
  for (const auto& [key, q] : quantities.items()) {
    const double drift = q["drift_se"].is_number() ? q["drift_se"].get<double>() : 0.0;
    if (std::abs(drift) > limit)
      out.push_back("not stationary: " + key + " drifts by " + format_number(drift, 2) +
                    " SE between the measurement's first and last thirds (lengthen the transient)");
  }
  return out;
}

// A point run to a target that missed one (summary.json's "target"): which, and by how much.
std::vector<std::string> target_warnings(const PointData& p) {
  std::vector<std::string> out;
  if (!p.summary.contains("target")) return out;
  for (const auto& t : p.summary["target"].value("targets", nlohmann::json::array())) {
    if (t.value("met", true)) continue;
    const auto number = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); };
    out.push_back("target " + t.value("requested", "?") + " not met: error " + format_number(number(t["error"]), 2) +
                  " (wanted " + format_number(number(t["wanted_error"]), 2) +
                  "; the run stops after one extension or at max_duration)");
  }
  return out;
}

// A plot of one summary scalar against M/m, one series per group.
void scalar_vs_mass(const SweepData& d, FigureOutput& out, const std::vector<std::string>& keys,
                    const std::string& group, const std::string& key, const std::string& ylabel, bool logx,
                    const std::string& png, const std::string& title) {
  Plot plot(png, title, "M/m", ylabel);
  plot.logx = logx;
  const std::vector<CsvColumn<PointData>> columns = {
      {"alpha", "", [](const PointData& p) { return p.param("alpha"); }},
      {"alpha_p", "", [](const PointData& p) { return p.param("alpha_p"); }},
      {"mass_ratio", "", [](const PointData& p) { return p.param("mass_ratio"); }},
      {"v_wall", "length/time", [](const PointData& p) { return p.param("v_wall"); }},
      {key, "", [&](const PointData& p) { return p.value(group, key); }},
      {key + "_error", "", [&](const PointData& p) { return p.error(group, key); }},
      {"max_packing_fraction", "", [](const PointData& p) { return p.value("gas", "max_packing_fraction"); }},
  };
  std::ostringstream csv;
  csv << csv_header(columns);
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
      csv << csv_row(columns, *p);
      md << "| " << p->name << " | " << format_value_error(p->value(group, key), p->error(group, key)) << " |\n";
      out.numbers[p->name][key] = ve({p->value(group, key), p->error(group, key)});
    }
    plot.series.push_back(s);
  }
  add_plot_files(out, csv.str(), {plot});
  out.numbers["csv_columns"] = csv_columns_json(columns);
  out.markdown += md.str();
}

namespace {

// The CSVs' columns, one list each (figures.hpp's CsvColumn).
struct TraceRow {
  double mass_ratio, tau, z_star;
};
const std::vector<CsvColumn<TraceRow>> kTraceColumns = {
    {"mass_ratio", "", [](const TraceRow& x) { return x.mass_ratio; }},
    {"tau", "collisions per particle", [](const TraceRow& x) { return x.tau; }},
    {"Z_star", "v_W^2/g0", [](const TraceRow& x) { return x.z_star; }},
};

struct PdfRow {
  double mass_ratio, ell, p, p_error;
};
const std::vector<CsvColumn<PdfRow>> kPdfColumns = {
    {"mass_ratio", "", [](const PdfRow& x) { return x.mass_ratio; }},
    {"ell", "", [](const PdfRow& x) { return x.ell; }},
    {"p", "", [](const PdfRow& x) { return x.p; }},
    {"p_error", "", [](const PdfRow& x) { return x.p_error; }},
    {"gaussian", "", [](const PdfRow& x) { return std::exp(-0.5 * x.ell * x.ell) / std::sqrt(2 * kPi); }},
};

const std::vector<CsvColumn<PointData>> kMomentColumns = {
    {"alpha", "", [](const PointData& p) { return p.param("alpha"); }},
    {"alpha_p", "", [](const PointData& p) { return p.param("alpha_p"); }},
    {"mass_ratio", "", [](const PointData& p) { return p.param("mass_ratio"); }},
    {"ell3", "", [](const PointData& p) { return p.value("piston", "ell3"); }},
    {"ell3_error", "", [](const PointData& p) { return p.error("piston", "ell3"); }},
    {"ell4", "", [](const PointData& p) { return p.value("piston", "ell4"); }},
    {"ell4_error", "", [](const PointData& p) { return p.error("piston", "ell4"); }},
};

// (scaled by each point's own v_W^2/g0)
const std::vector<CsvColumn<PointData>> kVwallColumns = {
    {"v_wall", "length/time", [](const PointData& p) { return p.param("v_wall"); }},
    {"L_star", "v_W^2/g0", [](const PointData& p) { return p.value("piston", "L") / units_of(p).length; }},
    {"L_star_error", "v_W^2/g0", [](const PointData& p) { return p.error("piston", "L") / units_of(p).length; }},
    {"sigma_star", "v_W^2/g0", [](const PointData& p) { return p.value("piston", "sigma") / units_of(p).length; }},
    {"sigma_star_error", "v_W^2/g0",
     [](const PointData& p) { return p.error("piston", "sigma") / units_of(p).length; }},
    {"max_packing_fraction", "", [](const PointData& p) { return p.value("gas", "max_packing_fraction"); }},
};

}  // namespace

void figure_traces(const SweepData& d, FigureOutput& out) {
  Plot plot("fig1_traces.png", "Z*(τ) of the piston", "τ (collisions per particle)", "Z* = Z g_0/v_W^2");
  std::ostringstream csv;
  csv << csv_header(kTraceColumns);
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
      csv << csv_row(kTraceColumns, TraceRow{p.param("mass_ratio"), tau - tau0, z});
    }
    plot.series.push_back(s);
    const Value L{p.value("piston", "L") / u.length, p.error("piston", "L") / u.length};
    const Value sigma{p.value("piston", "sigma") / u.length, p.error("piston", "sigma") / u.length};
    out.markdown += "- " + p.name + ": L* = " + format_value_error(L.v, L.e) +
                    ", σ*_Z = " + format_value_error(sigma.v, sigma.e) + "\n";
    out.numbers[p.name] = {{"L_star", ve(L)}, {"sigma_star", ve(sigma)}};
  }
  add_plot_files(out, csv.str(), {plot});
  out.numbers["csv_columns"] = csv_columns_json(kTraceColumns);
}

void figure_pdf(const SweepData& d, FigureOutput& out) {
  Plot lin("fig2_linear.png", "P(ℓ), linear scale", "ℓ = (Z - L)/σ_Z", "P(ℓ)");
  Plot log("fig2_log.png", "P(ℓ), log scale", "ℓ = (Z - L)/σ_Z", "P(ℓ)");
  log.logy = true;
  log.extra = "set yrange [1e-5:1]\n";
  const std::string gauss = "exp(-x*x/2)/sqrt(2*pi) with lines dt 2 lc rgb 'black' title 'unit Gaussian'";
  lin.functions = log.functions = {gauss};
  std::ostringstream csv;
  csv << csv_header(kPdfColumns);
  for (const auto& p : d.points) {
    Plot::Series s{"M/m = " + p.param_text("mass_ratio"), {}};
    const CsvTable hist = read_csv_table(p.dir + "/hist_ell.csv");
    const int ell_column = hist.column("ell"), p_column = hist.column("p"), error_column = hist.column("p_error");
    for (std::size_t k = 0; k < hist.rows.size(); ++k) {
      const double ell = hist.number(k, ell_column), pr = hist.number(k, p_column);
      const double pe = hist.number(k, error_column);
      if (pr <= 0) continue;
      s.points.push_back({ell, pr, pe});
      csv << csv_row(kPdfColumns, PdfRow{p.param("mass_ratio"), ell, pr, pe});
    }
    lin.series.push_back(s);
    log.series.push_back(s);
    const Value ell3{p.value("piston", "ell3"), p.error("piston", "ell3")};
    const Value ell4{p.value("piston", "ell4"), p.error("piston", "ell4")};
    out.markdown += "- " + p.name + ": <ℓ³> = " + format_value_error(ell3.v, ell3.e) +
                    ", <ℓ⁴> = " + format_value_error(ell4.v, ell4.e) + "\n";
    out.numbers[p.name] = {{"ell3", ve(ell3)}, {"ell4", ve(ell4)}};
  }
  add_plot_files(out, csv.str(), {lin, log});
  out.numbers["csv_columns"] = csv_columns_json(kPdfColumns);
}

void table_moments(const SweepData& d, FigureOutput& out) {
  std::ostringstream csv, md;
  csv << csv_header(kMomentColumns);
  md << "| α | α_P | M/m | <ℓ³> | <ℓ⁴> |\n|---|---|---|---|---|\n";
  Plot p3("table3_ell3.png", "<ℓ^3> against M/m", "M/m", "<ℓ^3>");
  p3.logx = true;
  p3.functions = {"0 with lines dt 2 lc rgb 'black' title 'Gaussian'"};
  Plot p4("table3_ell4.png", "<ℓ^4> against M/m", "M/m", "<ℓ^4>");
  p4.logx = true;
  p4.functions = {"3 with lines dt 2 lc rgb 'black' title 'Gaussian'"};
  for (const auto& g : group_by(d, {"alpha", "alpha_p"})) {
    Plot::Series s3{series_label(*g.front(), {"alpha", "alpha_p"}), {}}, s4 = s3;
    for (const auto* p : g) {
      const double e3 = p->value("piston", "ell3"), e3e = p->error("piston", "ell3");
      const double e4 = p->value("piston", "ell4"), e4e = p->error("piston", "ell4");
      csv << csv_row(kMomentColumns, *p);
      md << "| " << p->param_text("alpha") << " | " << p->param_text("alpha_p") << " | " << p->param_text("mass_ratio")
         << " | " << format_value_error(e3, e3e) << " | " << format_value_error(e4, e4e) << " |\n";
      s3.points.push_back({p->param("mass_ratio"), e3, e3e});
      s4.points.push_back({p->param("mass_ratio"), e4, e4e});
      out.numbers[p->name] = {{"ell3", ve({e3, e3e})}, {"ell4", ve({e4, e4e})}};
    }
    p3.series.push_back(s3);
    p4.series.push_back(s4);
  }
  add_plot_files(out, csv.str(), {p3, p4});
  out.numbers["csv_columns"] = csv_columns_json(kMomentColumns);
  out.markdown += md.str();
}

void figure_vwall(const SweepData& d, FigureOutput& out) {
  std::ostringstream csv;
  csv << csv_header(kVwallColumns);
  Plot ps("fig4_sigma_star.png", "σ*_Z against v_W (dilute limit: constant)", "v_W", "σ*_Z = σ_Z g_0/v_W^2");
  ps.logx = true;
  Plot pl("fig4_L_star.png", "L* against v_W (dilute limit: constant)", "v_W", "L* = L g_0/v_W^2");
  pl.logx = true;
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
    csv << csv_row(kVwallColumns, *p);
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
  out.numbers["csv_columns"] = csv_columns_json(kVwallColumns);
  if (ys.size() >= 2) {
    const auto ms = weighted_mean(ys, es), ml = weighted_mean(yl, el);
    const int dof = static_cast<int>(ys.size()) - 1;
    out.markdown += "v_W independence over the " + std::to_string(ys.size()) +
                    " dilute points: σ*_Z = " + format_value_error(ms[0], ms[1]) + " (chi2/dof about the mean " +
                    format_number(ms[2], 3) + "/" + std::to_string(dof) +
                    "), L* = " + format_value_error(ml[0], ml[1]) + " (chi2/dof " + format_number(ml[2], 3) + "/" +
                    std::to_string(dof) + ")\n";
    out.numbers["sigma_star_mean"] = {{"value", ms[0]}, {"error", ms[1]}, {"chi2", ms[2]}, {"dof", dof}};
    out.numbers["L_star_mean"] = {{"value", ml[0]}, {"error", ml[1]}, {"chi2", ml[2]}, {"dof", dof}};
  }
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
    out.markdown += "- " + p.name + ": corr(Z, V) = " + format_value_error(cv.v, cv.e) +
                    " (zero in any steady state), corr(Z, V²) = " + format_value_error(cv2.v, cv2.e) +
                    ", total-variation distance joint vs product = " + format_number(dist, 3) + "\n";
    out.numbers[p.name] = {{"corr_z_v", ve(cv)}, {"corr_z_v2", ve(cv2)}, {"joint_product_distance", dist}};
  }
  out.files.push_back({"fig11.csv", csv.str()});
  out.files.push_back({"fig11.gp", gp.str()});
  out.gnuplot_script = "fig11.gp";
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

// A profile too short to decide anything (issue 41): where a point's errors rest on fewer than
// this many blocks, or its run was found not stationary, the report gives the numbers but no
// conclusion, and says so (a smoke profile's 4 to 6 blocks made verdicts that read as science).
constexpr int kMinBlocksToDecide = 32;

bool decisive_point(const PointData& p) {
  const nlohmann::json& s = p.summary;
  const auto& errors = s.value("errors", nlohmann::json::object());
  // (a summary without the count, synthetic or from before it was written, is judged on the rest)
  if (errors.contains("blocks") && errors["blocks"].is_number() && errors["blocks"].get<double>() < kMinBlocksToDecide)
    return false;
  const auto& stationarity = s.value("stationarity", nlohmann::json::object());
  return !stationarity.contains("stationary") || stationarity["stationary"] == true;
}

// A verdict's or a conclusion's line of a report section.
bool verdict_line(const std::string& line) {
  static const char* const kMarks[] = {"The research's conclusion",
                                       "Fluctuation-dissipation check",
                                       "Joint test",
                                       "Method check",
                                       ": holds",
                                       "does not hold",
                                       "undecided",
                                       "**FAIL**",
                                       "**pass**"};
  for (const char* mark : kMarks)
    if (line.find(mark) != std::string::npos) return true;
  return false;
}

void mark_if_undecisive(const SweepData& d, FigureOutput& out) {
  int weak = 0;
  for (const auto& p : d.points) weak += !decisive_point(p);
  out.numbers["decides"] = weak == 0;
  if (weak == 0) {
    out.markdown += out.claims;
    return;
  }
  std::istringstream in(out.markdown);
  std::string kept, line;
  while (std::getline(in, line))
    if (!verdict_line(line)) kept += line + "\n";
  out.markdown = "**This profile checks the pipeline; it decides nothing:** " + std::to_string(weak) + " of " +
                 std::to_string(d.points.size()) + " points have errors from fewer than " +
                 std::to_string(kMinBlocksToDecide) +
                 " blocks or were not stationary, so the numbers below are shown without any conclusion.\n\n" + kept;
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
    {"", figure_own},  // a plan of one's own, with no research figure
};

}  // namespace

FigureOutput analyze_sweep(const SweepData& d) {
  FigureOutput out;
  const std::string fig = d.plan.value("figure", "");
  out.id = fig.empty() ? d.plan.value("plan", "plan") : fig == "fdt" ? "fdt" : fig == "3" ? "table3" : "fig" + fig;
  out.title = d.plan.value("title", "");
  const double limit = d.plan.value("max_packing_fraction", 1.0);
  for (const auto& name : d.missing) out.warnings.push_back(out.id + ": point " + name + " has no result yet");
  for (const auto& p : d.points) {
    const double phi = p.value("gas", "max_packing_fraction");
    if (phi > limit)
      out.warnings.push_back(out.id + ": point " + p.name + " is not dilute: max packing fraction " +
                             format_number(phi, 3) + " > " + format_number(limit, 3) + " (the plan's threshold)");
    for (const std::string& w : stationarity_warnings(p))
      out.warnings.push_back(out.id + ": point " + p.name + ": " + w);
    for (const std::string& w : target_warnings(p)) out.warnings.push_back(out.id + ": point " + p.name + ": " + w);
  }
  if (d.points.empty()) {
    out.warnings.push_back(out.id + ": no finished points");
    return out;
  }
  const auto entry =
      std::find_if(std::begin(kFigures), std::end(kFigures), [&](const FigureEntry& f) { return fig == f.figure; });
  if (entry == std::end(kFigures)) throw InputError("plan.json: unknown figure '" + fig + "'");
  entry->draw(d, out);
  mark_if_undecisive(d, out);
  return out;
}

}  // namespace vp
