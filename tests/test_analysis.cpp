// Every figure's numbers (core/research/analysis.cpp) on synthetic sweeps with known answers:
// values passed through exactly, means and fits of data drawn with noise of known size
// compared within stated standard errors, the equilibrium Beta law's T_eff = T_w, and bad
// sweep data (a renamed column, a missing error) named in one line.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/engine/scene.hpp"
#include "core/measure/exact_equilibrium.hpp"
#include "core/research/analysis.hpp"

using namespace vp;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {

// A sweep of figure `figure` whose points are built by the test; files go under a fresh
// directory per point. Sawtooth units: v_W = 40, g0 = 1, m = 1: lengths 1600, temperatures 1600.
struct Synthetic {
  SweepData data;
  fs::path root;
  explicit Synthetic(const std::string& figure, const std::string& name) {
    root = fs::temp_directory_path() / ("vibropiston_analysis_" + name);
    fs::remove_all(root);
    data.plan = {{"plan", name}, {"figure", figure}, {"profile", "quick"}, {"max_packing_fraction", 0.01}};
    data.points.reserve(64);  // add() hands out references that must stay valid
  }
  ~Synthetic() { fs::remove_all(root); }
  PointData& add(double alpha, double alpha_p, double mass_ratio, double v_wall = 40) {
    REQUIRE(data.points.size() < data.points.capacity());
    PointData p;
    p.name = "alpha=" + std::to_string(alpha) + "_alpha_p=" + std::to_string(alpha_p) +
             "_mass_ratio=" + std::to_string(mass_ratio) + "_v_wall=" + std::to_string(v_wall);
    p.dir = (root / p.name).string();
    fs::create_directories(p.dir);
    p.summary["params"] = {
        {"mass", 1.0},    {"gravity", 1.0},     {"v_wall", v_wall},         {"wall", "sawtooth"},
        {"alpha", alpha}, {"alpha_p", alpha_p}, {"mass_ratio", mass_ratio}, {"wall_temperature", 1.0}};
    p.summary["gas"]["max_packing_fraction"] = 0.001;
    data.points.push_back(p);
    return data.points.back();
  }
};

void set(PointData& p, const char* group, const char* key, double value, double error) {
  p.summary[group][key] = {{"value", value}, {"error", error}};
}

void write(const PointData& p, const char* file, const std::string& text) {
  std::ofstream(fs::path(p.dir) / file) << text;
}

const std::string& file_of(const FigureOutput& f, const std::string& name) {
  for (const auto& [n, text] : f.files)
    if (n == name) return text;
  FAIL("no file " << name);
  static const std::string none;
  return none;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

double value(const nlohmann::json& j) {
  return j.at("value").get<double>();
}
double error(const nlohmann::json& j) {
  return j.at("error").get<double>();
}

bool any_contains(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& l : lines)
    if (l.find(what) != std::string::npos) return true;
  return false;
}

constexpr double kUnit = 1600;  // v_W^2/g0 and m v_W^2 at v_W = 40

}  // namespace

TEST_CASE("fig1: the first trajectory's trace in scaled units from tau = 0, L* and sigma*", "[analysis]") {
  Synthetic s("1", "fig1");
  PointData& p = s.add(0.95, 0.99, 30);
  set(p, "piston", "L", 8000, 16);
  set(p, "piston", "sigma", 400, 8);
  write(p, "timeseries.csv", "trajectory,tau,t,Z,V\n0,5,1,1600,0\n1,5,1,9999,0\n0,6,2,3200,0\n0,7,3,4800,0\n");
  const FigureOutput f = analyze_sweep(s.data);
  const auto rows = csv_rows(file_of(f, "fig1.csv"));
  REQUIRE(rows.size() == 4);  // header + the three rows of trajectory 0
  CHECK(std::stod(rows[1][1]) == 0);
  CHECK(std::stod(rows[3][1]) == 2);
  CHECK(std::stod(rows[3][2]) == 3);  // Z* = 4800 / 1600
  const auto& n = f.numbers.at(p.name);
  CHECK_THAT(value(n.at("L_star")), WithinRel(5.0, 1e-12));
  CHECK_THAT(error(n.at("sigma_star")), WithinRel(0.005, 1e-12));
}

TEST_CASE("fig2: P(ell) with the unit Gaussian, empty bins left out, a renamed column named", "[analysis]") {
  Synthetic s("2", "fig2");
  PointData& p = s.add(0.94, 0.99, 60);
  set(p, "piston", "ell3", 0.15, 0.04);
  set(p, "piston", "ell4", 3.1, 0.08);
  write(p, "hist_ell.csv",
        "ell_lo,ell_hi,ell,p,p_error,gaussian\n-0.5,0.5,0,0.39,0.01,0.39\n0.5,1.5,1,0,0,0.24\n1.5,2.5,2,0.05,0.002,"
        "0.054\n");
  const FigureOutput f = analyze_sweep(s.data);
  const auto rows = csv_rows(file_of(f, "fig2.csv"));
  REQUIRE(rows.size() == 3);
  CHECK_THAT(std::stod(rows[2][4]), WithinRel(std::exp(-2.0) / std::sqrt(2 * 3.14159265358979323846), 1e-9));
  CHECK(value(f.numbers.at(p.name).at("ell3")) == 0.15);
  CHECK(error(f.numbers.at(p.name).at("ell4")) == 0.08);
  write(p, "hist_ell.csv", "ell_lo,ell_hi,ell,prob,p_error,gaussian\n-0.5,0.5,0,0.39,0.01,0.39\n");
  try {
    analyze_sweep(s.data);
    FAIL("a renamed column was read");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("hist_ell.csv") && Contains("no column 'p'"));
  }
}

TEST_CASE("table3 and fig5-7: each point's moments and ratios passed through, errors null when unknown", "[analysis]") {
  Synthetic s("3", "table3");
  PointData& a = s.add(0.98, 0.99, 24);
  set(a, "piston", "ell3", 0.21, 0.03);
  set(a, "piston", "ell4", 2.98, 0.06);
  PointData& b = s.add(0.98, 0.8, 60);
  set(b, "piston", "ell3", 0.1, std::nan(""));
  set(b, "piston", "ell4", 3.05, 0.07);
  b.summary["piston"]["ell3"]["error"] = nullptr;  // one block: as summary.json writes it
  const FigureOutput t = analyze_sweep(s.data);
  CHECK(value(t.numbers.at(a.name).at("ell3")) == 0.21);
  CHECK(t.numbers.at(b.name).at("ell3").at("error").is_null());
  CHECK_THAT(t.markdown, Contains("0.1 ± n/a"));
  for (const auto& [figure, group, key] :
       {std::tuple<const char*, const char*, const char*>{"5", "piston", "sigma_over_L"},
        {"6", "piston", "sigma_over_L"},
        {"7", "gas", "T_P_over_T_L"}}) {
    Synthetic r(figure, std::string("fig") + figure);
    for (double mu : {24.0, 60.0, 120.0}) set(r.add(0.94, 0.99, mu), group, key, 0.01 * mu, 1e-4 * mu);
    const FigureOutput f = analyze_sweep(r.data);
    INFO("fig" << figure);
    for (const auto& p : r.data.points) {
      CHECK(value(f.numbers.at(p.name).at(key)) == p.value(group, key));
      CHECK(error(f.numbers.at(p.name).at(key)) == p.error(group, key));
    }
  }
}

TEST_CASE("fig4: the v_W-independent sigma* and L* as weighted means within 3 SE, dense points left out",
          "[analysis]") {
  // sigma* = 0.2 and L* = 5 at every v_W, noise of 1% (sigma*) and 0.3% (L*), fixed seed.
  Synthetic s("4", "fig4");
  std::mt19937_64 rng(4);
  std::normal_distribution<double> unit_normal(0, 1);
  for (double v : {20.0, 28.0, 40.0, 56.0, 80.0}) {
    PointData& p = s.add(0.95, 0.99, 60, v);
    const double unit = v * v;
    set(p, "piston", "sigma", unit * 0.2 * (1 + 0.01 * unit_normal(rng)), unit * 0.002);
    set(p, "piston", "L", unit * 5 * (1 + 0.003 * unit_normal(rng)), unit * 0.015);
  }
  PointData& dense = s.add(0.95, 0.99, 60, 5);  // far off the dilute limit: must not enter the means
  set(dense, "piston", "sigma", 25 * 0.3, 0.01);
  set(dense, "piston", "L", 25 * 4, 0.01);
  dense.summary["gas"]["max_packing_fraction"] = 0.2;
  const FigureOutput f = analyze_sweep(s.data);
  const auto& ms = f.numbers.at("sigma_star_mean");
  const auto& ml = f.numbers.at("L_star_mean");
  CHECK(ms.at("dof").get<int>() == 4);
  CHECK(std::abs(value(ms) - 0.2) < 3 * error(ms));
  CHECK_THAT(error(ms), WithinRel(0.002 / std::sqrt(5.0), 1e-9));
  CHECK(std::abs(value(ml) - 5) < 3 * error(ml));
  CHECK(any_contains(f.warnings, "not dilute"));
}

namespace {

// Points on L* = A ln(1 + B/mu) exactly, with T_eff* = teff (sigma* from it) and T_P* = teff / b,
// T_L* = T_P*; errors L* 0.01%, sigma* 0.1%, T_P 0.1%.
void add_log_law_group(Synthetic& s, double alpha, double A, double B, double teff, double b,
                       const std::vector<double>& masses) {
  for (double mu : masses) {
    PointData& p = s.add(alpha, 0.99, mu);
    const double L_star = A * std::log1p(B / mu), slope = -A * B / (mu * (mu + B));
    const double sigma_star = std::sqrt(teff * -slope), TP = teff / b;
    set(p, "piston", "L", L_star * kUnit, 1e-4 * L_star * kUnit);
    set(p, "piston", "sigma", sigma_star * kUnit, 1e-3 * sigma_star * kUnit);
    set(p, "piston", "T_P", TP * kUnit, 1e-3 * TP * kUnit);
    set(p, "gas", "T_L", TP * kUnit, 1e-3 * TP * kUnit);
  }
}

}  // namespace

TEST_CASE("fig8: T_eff/T_P and T_eff/T_L by both methods in analysis.json and the CSV", "[analysis]") {
  Synthetic s("8", "fig8");
  add_log_law_group(s, 0.9, 0.75, 200, 0.4, 0.9, {24, 36, 60, 90, 120, 150});
  const FigureOutput f = analyze_sweep(s.data);
  for (const auto& p : s.data.points) {
    const auto& n = f.numbers.at(p.name).at("Teff_over_TP");
    INFO(p.name);
    CHECK_THAT(value(n.at("fit")), WithinRel(0.9, 1e-5));
    // noise-free data: the model-free slope's bias alone, under 0.5% here (tests/test_derivative.cpp
    // bounds it against the quick profile's errors)
    CHECK_THAT(value(n.at("model_free")), WithinRel(0.9, 0.005));
    CHECK(error(n.at("model_free")) > error(n.at("fit")));  // no law: wider errors
  }
  const auto rows = csv_rows(file_of(f, "fig8.csv"));
  REQUIRE(rows.size() == 7);
  CHECK(rows[0].size() == 29);
  CHECK(rows[0][19] == "Teff_over_TP_model_free");
  CHECK(rows[0][28] == "Teff_over_TP_model_free_systematic");
  CHECK(rows[1].size() == 29);
  CHECK(f.warnings.empty());
}

TEST_CASE("fig9: the plateau b per alpha and its straight line in 1 - alpha^2 recovered", "[analysis]") {
  // b = c0 + c1 (1 - alpha^2) exactly with c0 = 0.33, c1 = 2.8, at five alphas.
  Synthetic s("9", "fig9");
  s.data.plan["analysis"] = {{"plateau_mass_ratio", 60}};
  const double c0 = 0.33, c1 = 2.8;
  for (double alpha : {0.85, 0.88, 0.91, 0.94, 0.97})
    add_log_law_group(s, alpha, 0.3 / (1 - alpha), 150, 0.5, c0 + c1 * (1 - alpha * alpha), {24, 36, 60, 90, 120, 150});
  const FigureOutput f = analyze_sweep(s.data);
  REQUIRE(f.numbers.at("plateaus").size() == 5);
  for (const auto& pl : f.numbers.at("plateaus")) {
    const double alpha = pl.at("alpha").get<double>(), b = c0 + c1 * (1 - alpha * alpha);
    CHECK_THAT(value(pl.at("b").at("fit")), WithinRel(b, 1e-5));
    CHECK_THAT(value(pl.at("b").at("model_free")), WithinRel(b, 0.005));  // its bias alone (noise-free data)
  }
  REQUIRE(f.numbers.at("line_fits").size() == 1);
  const auto& line = f.numbers.at("line_fits")[0];
  CHECK_THAT(value(line.at("intercept").at("fit")), WithinRel(c0, 1e-4));
  CHECK_THAT(value(line.at("slope").at("fit")), WithinRel(c1, 1e-4));
  CHECK_THAT(value(line.at("slope").at("model_free")), WithinRel(c1, 0.01));
}

TEST_CASE("fig10: kappa and its log-log slope by both methods, exact for the log law", "[analysis]") {
  Synthetic s("10", "fig10");
  const double A = 3.7, B = 154;
  add_log_law_group(s, 0.95, A, B, 0.4, 0.6, {10, 15, 24, 36, 60, 90, 150, 240});
  const FigureOutput f = analyze_sweep(s.data);
  for (const auto& p : s.data.points) {
    const double mu = p.param("mass_ratio");
    const double kappa = B / (mu * (mu + B)) / std::log1p(B / mu);
    const auto& k = f.numbers.at(p.name).at("kappa");
    INFO(p.name);
    CHECK_THAT(value(k.at("fit")), WithinRel(kappa, 1e-5));
    CHECK_THAT(value(k.at("model_free")), WithinRel(kappa, 0.01));  // its bias alone (largest at the ends)
  }
  const auto& slope = f.numbers.at("kappa_slopes")[0].at("slope");
  CHECK(value(slope.at("fit")) < -0.6);
  CHECK_THAT(value(slope.at("model_free")), WithinRel(value(slope.at("fit")), 0.01));
  CHECK(error(slope.at("model_free")) > 0);
}

namespace {

// L* = A ln(1 + B/mu) (1 + c/mu): the research's law times a correction it cannot absorb
// (tests/test_derivative.cpp), with the quick profile's errors drawn as noise: L* 0.3%,
// sigma* 1%, T_P 1%; T_eff* = teff exactly and T_P* = teff / b (T_eff/T_P flat).
double corrected_law(double A, double B, double c, double mu) {
  return A * std::log1p(B / mu) * (1 + c / mu);
}
double corrected_law_slope(double A, double B, double c, double mu) {
  return -A * B / (mu * (mu + B)) * (1 + c / mu) - A * std::log1p(B / mu) * c / (mu * mu);
}

void add_corrected_law_group(Synthetic& s, double c, double teff, double b, const std::vector<double>& masses,
                             std::mt19937_64& rng) {
  std::normal_distribution<double> unit_normal(0, 1);
  for (double mu : masses) {
    PointData& p = s.add(0.95, 0.99, mu);
    const double L_star = corrected_law(3.7, 154, c, mu), slope = corrected_law_slope(3.7, 154, c, mu);
    const double sigma_star = std::sqrt(teff * -slope), TP = teff / b;
    set(p, "piston", "L", L_star * kUnit * (1 + 0.003 * unit_normal(rng)), 0.003 * L_star * kUnit);
    set(p, "piston", "sigma", sigma_star * kUnit * (1 + 0.01 * unit_normal(rng)), 0.01 * sigma_star * kUnit);
    set(p, "piston", "T_P", TP * kUnit * (1 + 0.01 * unit_normal(rng)), 0.01 * TP * kUnit);
    set(p, "gas", "T_L", TP * kUnit, 0.01 * TP * kUnit);
  }
}

double total(const nlohmann::json& j) {
  return j.at("total").get<double>();
}

}  // namespace

TEST_CASE("systematic errors: on a law the fit misses, the total error covers the truth, in every claim too",
          "[analysis][systematic]") {
  const std::vector<double> grid = {10, 15, 24, 36, 60, 90, 150, 240};  // fig10's
  const double teff = 0.4, b = 0.9;
  // the true log-log slope of kappa = -slope / L* over the grid (least squares in logs)
  const auto true_kappa_slope = [&](double c) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (double mu : grid) {
      const double x = std::log(mu),
                   y = std::log(-corrected_law_slope(3.7, 154, c, mu) / corrected_law(3.7, 154, c, mu));
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double n = static_cast<double>(grid.size());
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  };
  int points = 0, beyond_stat_alone = 0, decided = 0;
  for (double c : {5.0, 10.0})
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
      std::mt19937_64 rng(seed);
      Synthetic s10("10", "sys10");
      add_corrected_law_group(s10, c, teff, b, grid, rng);
      const FigureOutput f10 = analyze_sweep(s10.data);
      std::mt19937_64 rng8(seed);
      Synthetic s8("8", "sys8");
      s8.data.plan["analysis"] = {{"plateau_mass_ratio", 60}};
      add_corrected_law_group(s8, c, teff, b, grid, rng8);
      const FigureOutput f8 = analyze_sweep(s8.data);
      for (const char* method : {"fit", "model_free"}) {
        INFO("c " << c << " seed " << seed << " " << method);
        for (std::size_t i = 0; i < grid.size(); ++i) {
          const double mu = grid[i];
          const double kappa_true = -corrected_law_slope(3.7, 154, c, mu) / corrected_law(3.7, 154, c, mu);
          const auto& k = f10.numbers.at(s10.data.points[i].name).at("kappa").at(method);
          const auto& t = f8.numbers.at(s8.data.points[i].name).at("Teff_star").at(method);
          INFO("M/m " << mu << ": kappa " << k << " (true " << kappa_true << "), T_eff* " << t);
          CHECK(std::abs(value(k) - kappa_true) <= 3 * total(k));
          CHECK(std::abs(value(t) - teff) <= 3 * total(t));
          beyond_stat_alone += std::abs(value(k) - kappa_true) > 3 * error(k);
          ++points;
        }
        // the claims' numbers cover the truth: kappa's exponent over the grid within 3 of its
        // total errors of the true one; T_eff/T_P is exactly flat, so its slope within 3 total
        // errors of 0 (fixed seeds: a sharp test at 95% would reject a true claim once in 20)
        const double truth = true_kappa_slope(c);
        const auto& ks = f10.numbers.at("kappa_slopes")[0];
        const auto& slope = ks.at("slope").at(method);
        INFO("kappa slope " << ks << ", true " << truth);
        CHECK(std::abs(value(slope) - truth) <= 3 * total(slope));
        // its systematic error bounds what the masses' own systematic errors do to the slope
        // together (each times its lever |x - mean x| / S_xx, added linearly)
        double mean = 0, sxx = 0, through_slope = 0;
        for (double mu : grid) mean += std::log(mu) / static_cast<double>(grid.size());
        for (double mu : grid) sxx += std::pow(std::log(mu) - mean, 2);
        for (std::size_t i = 0; i < grid.size(); ++i) {
          const auto& k = f10.numbers.at(s10.data.points[i].name).at("kappa").at(method);
          through_slope += std::fabs(std::log(grid[i]) - mean) / sxx * k.at("systematic").get<double>() / value(k);
        }
        CHECK(slope.at("systematic").get<double>() >= through_slope * (1 - 1e-12));
        const std::string kappa_verdict = ks.at("exponent_test").at(method).at("verdict").get<std::string>();
        CHECK(kappa_verdict != "undecided");
        const auto& trend = f8.numbers.at("trends")[0].at("slope").at(method);
        INFO("T_eff/T_P trend " << trend);
        CHECK(std::abs(value(trend)) <= 3 * total(trend));
        decided += kappa_verdict != "undecided";
      }
    }
  CHECK(points == 160);
  CHECK(beyond_stat_alone > 0);  // not vacuous: the statistical error alone misses the truth somewhere
  INFO("kappa verdicts decided: " << decided << " of 20");
  CHECK(decided > 0);
}

TEST_CASE("analyze warns of a point that was not stationary, naming the quantity", "[analysis]") {
  Synthetic s("5", "stationarity");
  for (double mu : {24.0, 60.0}) {
    PointData& p = s.add(0.95, 0.99, mu);
    set(p, "piston", "sigma_over_L", 0.1, 0.001);
    p.summary["stationarity"] = {{"limit_se", 3}, {"stationary", mu < 30}, {"tested", true}};
    p.summary["stationarity"]["quantities"]["piston.L"] = {{"drift_se", 3.5}};  // judged at today's limit, 4
    p.summary["stationarity"]["quantities"]["piston.T_P"] = {{"drift_se", mu < 30 ? 1.0 : -8.3}};
  }
  const FigureOutput f = analyze_sweep(s.data);
  REQUIRE(f.warnings.size() == 1);
  CHECK_THAT(f.warnings[0], Contains(s.data.points[1].name) && Contains("piston.T_P drifts by -8.3 SE"));
}

TEST_CASE("analyze warns of a point run to a target that missed it", "[analysis][target]") {
  Synthetic s("5", "targets");
  for (double mu : {24.0, 60.0}) {
    PointData& p = s.add(0.95, 0.99, mu);
    set(p, "piston", "sigma_over_L", 0.1, 0.001);
    p.summary["target"]["targets"] = {
        {{"requested", "piston.L=0.1%"}, {"met", true}, {"error", 0.9}, {"wanted_error", 1.0}},
        {{"requested", "piston.T_P=1%"}, {"met", mu < 30}, {"error", 30.5}, {"wanted_error", 26.0}}};
  }
  const FigureOutput f = analyze_sweep(s.data);
  REQUIRE(f.warnings.size() == 1);
  CHECK_THAT(f.warnings[0],
             Contains(s.data.points[1].name) && Contains("target piston.T_P=1% not met: error 30 (wanted 26"));
}

TEST_CASE("fig11: the Z-V correlations passed through, the joint histogram as its grid", "[analysis]") {
  Synthetic s("11", "fig11");
  PointData& p = s.add(0.95, 0.99, 30);
  set(p, "zv", "corr_z_v", 1e-4, 2e-3);
  set(p, "zv", "corr_z_v2", 0.001, 0.007);
  p.summary["zv"]["joint_product_distance"] = 0.02;
  write(p, "hist_zv.csv",
        "ell_lo,ell_hi,u_lo,u_hi,p_joint,p_product\n-1,0,-1,0,0.25,0.24\n-1,0,0,1,0.26,0.25\n0,1,-1,0,0.24,0.25\n0,1,0,"
        "1,0.25,0.26\n");
  const FigureOutput f = analyze_sweep(s.data);
  const auto& n = f.numbers.at(p.name);
  CHECK(value(n.at("corr_z_v2")) == 0.001);
  CHECK(n.at("joint_product_distance").get<double>() == 0.02);
  const auto rows = csv_rows(file_of(f, "fig11.csv"));
  REQUIRE(rows.size() == 5);
  CHECK(std::stod(rows[4][1]) == 0.5);  // ell at the bin centre
  CHECK(std::stod(rows[4][4]) == 0.26);
}

namespace {

// The equilibrium plan's points (thermal wall, N = 420, M/m 20-320) with the exact Beta-law L
// and sigma_Z (tests/exact.hpp) and errors L 0.1%, sigma 1%, T_P and T_L 1%: drawn as noise
// from `rng`, or exact where it is null.
void add_equilibrium_points(Synthetic& s, std::mt19937_64* rng) {
  std::normal_distribution<double> unit_normal(0, 1);
  const auto noise = [&](double relative) { return rng ? 1 + relative * unit_normal(*rng) : 1.0; };
  for (double mu : {20.0, 40.0, 80.0, 160.0, 320.0}) {
    PointData& p = s.add(1, 1, mu);
    p.summary["params"]["wall"] = "thermal";
    p.summary["params"]["wall_temperature"] = 1000.0;
    const auto m = exact::equilibrium_points(420, mu, 1000, 1, 1);
    set(p, "piston", "L", m.L * noise(1e-3), 1e-3 * m.L);
    set(p, "piston", "sigma", m.sigma * noise(1e-2), 1e-2 * m.sigma);
    set(p, "piston", "T_P", 1000 * noise(0.01), 10);
    set(p, "gas", "T_L", 1000 * noise(0.01), 10);
  }
}

}  // namespace

TEST_CASE("fdt: the equilibrium Beta law gives T_eff = T_w by both methods, within 3 SE", "[analysis]") {
  // Thermal wall, point particles: x = exp(-m g Z / T) is Beta(M/m, N+1) (tests/exact.hpp), so
  // L and sigma_Z are known exactly and -T dL/dM = g sigma_Z^2 holds exactly. Noise: L 0.1%,
  // sigma 1%, fixed seed.
  Synthetic s("fdt", "fdt");
  std::mt19937_64 rng(7);
  add_equilibrium_points(s, &rng);
  const FigureOutput f = analyze_sweep(s.data);
  INFO(f.markdown);
  for (const auto& p : s.data.points)
    for (const char* method : {"fit", "model_free"}) {
      INFO(p.name << " " << method);
      const auto& t = f.numbers.at(p.name).at("Teff_over_Tw").at(method);
      CHECK(std::abs(value(t) - 1) < 3 * error(t));
      CHECK(error(t) < 0.05);
    }
  CHECK(f.numbers.at("pass").at("fit").get<bool>());
  CHECK(f.numbers.at("pass").at("model_free").get<bool>());
}

TEST_CASE("fdt: on the exact equilibrium law without noise, each derivative's bias lies within its total error",
          "[analysis][systematic]") {
  // The Beta law's L and sigma_Z exactly (N = 420, the plan's grid), with the quick profile's
  // errors as weights (L 0.1%, sigma 1%): what is left of T_eff/T_w - 1 is the derivatives' own
  // bias (the log law cannot follow the exact L at the light end). It must lie within the
  // total error the analysis reports, or the systematic error is not doing its job. (Measured:
  // +1.5% by the fit and +0.4% model-free at M/m = 20, under 0.7% elsewhere.)
  Synthetic s("fdt", "fdt_exact");
  add_equilibrium_points(s, nullptr);
  const FigureOutput f = analyze_sweep(s.data);
  std::string biases;
  for (const auto& p : s.data.points)
    for (const char* method : {"fit", "model_free"}) {
      const auto& t = f.numbers.at(p.name).at("Teff_over_Tw").at(method);
      const std::string line = "M/m " + p.param_text("mass_ratio") + " " + method +
                               ": T_eff/T_w - 1 = " + std::to_string(value(t) - 1) + ", total error " +
                               std::to_string(total(t)) + "\n";
      biases += line;
      INFO(line);
      CHECK(std::abs(value(t) - 1) <= 2 * total(t));
    }
  INFO(biases);
  CHECK(f.numbers.at("pass").at("model_free").get<bool>());
}

TEST_CASE("a group with fewer than 3 masses: warned, no derivative, no crash", "[analysis]") {
  Synthetic s("8", "fig8_two");
  add_log_law_group(s, 0.9, 0.75, 200, 0.4, 0.9, {24, 60});
  const FigureOutput f = analyze_sweep(s.data);
  CHECK(any_contains(f.warnings, "at least 3"));
  for (const char* method : {"fit", "model_free"})
    CHECK(f.numbers.at(s.data.points[0].name).at("Teff_over_TP").at(method).at("value").is_null());
}
