// Whole runs against the exact results of docs/MODEL.md section 5. Tolerances are in standard
// errors (3 SE) from the run's own error bars, with fixed seeds; the allowances for finite
// disk size are stated where they apply.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/engine/constants.hpp"
#include "core/engine/engine.hpp"
#include "core/measure/exact_equilibrium.hpp"
#include "core/measure/run.hpp"
#include "core/measure/target_rule.hpp"
#include "core/measure/trajectory.hpp"

using namespace vp;

namespace {

struct Value {
  double value, error;
};

Value get(const nlohmann::json& j, const char* group, const char* key) {
  const auto& v = j.at(group).at(key);
  return {v.at("value").get<double>(), v.at("error").get<double>()};
}

RunOutput run(const SceneParams& s) {
  RunOptions o;
  o.threads = 2;
  return run_scene(s, o);
}

void check_within(const char* what, Value got, double expected, double allowance, double max_relative_error) {
  INFO(what << ": " << got.value << " +- " << got.error << ", expected " << expected << " (allowance " << allowance
            << ")");
  CHECK(std::fabs(got.value - expected) <= 3 * got.error + allowance);
  CHECK(got.error > 0);
  CHECK(got.error <= max_relative_error * std::fabs(expected));
}

}  // namespace

TEST_CASE("elastic closed box: total energy drifts less than 1e-9 over 1e7 collisions", "[run][physics]") {
  SceneParams s;
  s.n = 40;
  s.width = 8;
  s.alpha = 1;
  s.alpha_p = 1;
  s.mass_ratio = 10;
  s.v_wall = 0;  // wall at rest: nothing injects or removes energy
  s.seed = 5;
  Engine e(s, 0);
  const double e0 = e.total_energy();
  double worst = 0;
  while (e.counters().pair < 10000000) {
    e.advance_events(100000);
    worst = std::max(worst, std::fabs(e.total_energy() / e0 - 1));
  }
  INFO("worst relative drift " << worst << " after " << e.counters().pair << " collisions, " << e.counters().rebases
                               << " clock rebases");
  CHECK(worst < 1e-9);
  CHECK(e.counters().piston > 10000);
}

TEST_CASE("equilibrium: thermal wall, elastic, dilute: T_P = T_L = T_w and the exact L, sigma_Z, ell moments",
          "[run][physics]") {
  SceneParams s;
  s.wall = WallKind::thermal;
  s.alpha = 1;
  s.alpha_p = 1;
  s.n = 100;
  s.width = 50;
  s.mass_ratio = 10;
  s.wall_temperature = 100;  // T/(m g) = 100 d: packing fraction at the floor ~ 0.016
  s.layer = 20;
  s.transient = 200;
  s.duration = 15000;
  s.seed = 3;
  const RunOutput out = run(s);
  const auto& j = out.summary;
  check_within("T_P", get(j, "piston", "T_P"), s.wall_temperature, 0, 0.02);
  check_within("T_L", get(j, "gas", "T_L"), s.wall_temperature, 0, 0.02);
  check_within("T_L_x", get(j, "gas", "T_L_x"), s.wall_temperature, 0, 0.02);
  check_within("T_L_z", get(j, "gas", "T_L_z"), s.wall_temperature, 0, 0.02);
  const auto points = exact::equilibrium_points(s.n, s.mass_ratio, s.wall_temperature, s.mass, s.gravity);
  // Finite d, first order in density (docs/MODEL.md section 5): L = L_ideal + d + N B2 / W, B2 = pi d^2/2;
  // the moments about L do not change at this order (the shift does not depend on M).
  // Allowance for higher orders: 0.2% of L (packing fraction at the floor is 0.016).
  const double L_first = points.L + s.diameter + s.n * kPi * s.diameter * s.diameter / 2 / s.width;
  check_within("L", get(j, "piston", "L"), L_first, 0.002 * L_first, 0.01);
  check_within("sigma_Z", get(j, "piston", "sigma"), points.sigma, 0.002 * points.sigma, 0.02);
  check_within("<ell^3>", get(j, "piston", "ell3"), points.ell3, 0, 0.2);
  check_within("<ell^4>", get(j, "piston", "ell4"), points.ell4, 0, 0.05);
  check_within("wall force / weight", get(j, "balance", "wall_force_over_weight"), 1, 0, 0.005);
}

TEST_CASE("sawtooth balance: wall momentum = weight, power in = power dissipated", "[run][physics]") {
  for (double alpha : {0.9, 0.99}) {
    SceneParams s;
    s.alpha = alpha;
    s.n = 100;
    s.width = 20;
    s.v_wall = alpha > 0.95 ? 2 : 20;  // near alpha = 1 the gas runs hot and tall: a smaller v_W keeps it short
    // Near alpha = 1 the energy relaxes slowly: from the random start it takes ~2000
    // collisions per particle to reach its plateau (at 1000 it is still 5% low, which biased
    // power in / dissipated by +0.15%, 3.8 of the boundary-term errors).
    s.transient = alpha > 0.95 ? 4000 : 1000;
    s.duration = 5000;
    s.seed = 4;
    const RunOutput out = run(s);
    INFO("alpha = " << alpha);
    check_within("wall force / weight", get(out.summary, "balance", "wall_force_over_weight"), 1, 0, 0.005);
    check_within("power in / dissipated", get(out.summary, "balance", "power_in_over_dissipated"), 1, 0, 0.005);
  }
}

// The balance ratios' deviations from 1 are boundary terms (stored momentum and energy at the
// ends of each trajectory), whose reported error comes from Var(P) and Var(E). Checked against
// an independent estimate: the spread of the 16 trajectories' own values / sqrt(16). With
// 16 values that spread is known to ~18%, so the ratio must lie in [0.5, 1.6] (3 sigma); block
// errors, blind to the telescoping, gave about 0.2.
TEST_CASE("balance ratios: reported errors match the spread over trajectories", "[run][physics]") {
  SceneParams s;
  s.alpha = 0.9;
  s.n = 100;
  s.width = 20;
  s.v_wall = 20;
  s.transient = 500;
  s.duration = 2000;
  s.trajectories = 16;
  s.seed = 11;
  const RunOutput out = run(s);
  for (const char* key : {"wall_force_over_weight", "power_in_over_dissipated"}) {
    const auto& v = out.summary.at("balance").at(key);
    const double error = v.at("error").get<double>(), spread = v.at("error_trajectories").get<double>();
    INFO(key << ": " << v.at("value").get<double>() << " +- " << error << ", trajectories' spread / 4 = " << spread);
    REQUIRE(error > 0);
    CHECK(spread / error >= 0.5);
    CHECK(spread / error <= 1.6);
  }
}

namespace {

// The periodic elastic box's compressibility factor P A/(N T) at packing fractions 0.1 and 0.3
// against Henderson's equation of state (accurate to well under 0.1% there), within 3 SE
// with errors of at most 0.1%.
SceneParams henderson_box(int n, double phi, int trajectories) {
  SceneParams s;
  s.wall = WallKind::periodic;
  s.alpha = 1;
  s.n = n;
  s.width = s.height = std::sqrt(s.n * kPi / 4 / phi);
  s.trajectories = trajectories;
  return s;
}

void check_henderson(int n, double transient, double duration, std::uint64_t seed, int trajectories) {
  for (double phi : {0.1, 0.3}) {
    SceneParams s = henderson_box(n, phi, trajectories);
    s.transient = transient;
    s.duration = duration;
    s.seed = seed;
    const RunOutput out = run(s);
    INFO("N = " << n << ", packing fraction " << phi);
    const double henderson = (1 + phi * phi / 8) / ((1 - phi) * (1 - phi));
    check_within("compressibility factor", get(out.summary, "bulk", "compressibility_factor"), henderson, 0, 0.001);
  }
}

}  // namespace

TEST_CASE("bulk hard disks: compressibility factor on the Henderson equation of state", "[run][physics]") {
  check_henderson(10000, 10, 120, 6, 2);
}

TEST_CASE("a large bulk box (10^5 disks): compressibility factor on the Henderson equation of state",
          "[run][physics][large]") {
  // The same check at ten times the size, past the cache: as many collisions, a tenth of the
  // collisions per particle.
  check_henderson(100000, 2, 12, 16, 2);
}

TEST_CASE("one trajectory of 10^5 disks, region by region on 2 threads: Henderson's equation of state",
          "[run][physics][large]") {
  REQUIRE(runs_by_regions(henderson_box(100000, 0.1, 1)));
  check_henderson(100000, 2, 24, 17, 1);
}

// One trajectory of a large bulk box runs in domains on the run's threads: the same
// trajectory and the same statistics, bit for bit, on every number of threads, and with frames
// drawn (their reads end windows of their own).
TEST_CASE("one trajectory of 10^5 disks: the same results on 1, 2 and 3 threads and with frames", "[run][large]") {
  SceneParams s = henderson_box(100000, 0.3, 1);
  s.transient = 0.5;
  s.duration = 1.5;
  s.seed = 40;
  REQUIRE(runs_by_regions(s));
  std::vector<nlohmann::json> summaries;
  int frames = 0;
  for (int threads : {1, 2, 3, 2}) {
    RunOptions o;
    o.threads = threads;
    if (summaries.size() == 3) {
      o.frames = 7;
      o.frame_tau = 0.23;
      o.on_frame = [&frames](const FrameView&) { ++frames; };
    }
    RunOutput out = run_scene(s, o);
    out.summary.erase("perf");
    summaries.push_back(out.summary);
  }
  // (0.25 collisions per disk of transient's first half, a pilot of at least 4, then 1.5 measured)
  CHECK(summaries[0]["counts"]["pair_collisions"] == 287500);
  CHECK(summaries[1] == summaries[0]);
  CHECK(summaries[2] == summaries[0]);
  CHECK(frames == 7);
  CHECK(summaries[3] == summaries[0]);
}

// The run to a target end to end; the rule itself is tests/test_target_rule.cpp.
TEST_CASE("run to a target: reaches it, records the stages, reports the measured duration", "[run][target]") {
  SceneParams s;
  s.n = 60;
  s.width = 20;
  s.v_wall = 10;
  s.transient = 300;
  s.trajectories = 3;
  s.pilot = 300;
  s.target = "piston.L=0.15%, piston.ell3=0.5";  // (tighter than the pilot reaches: a measurement follows)
  const RunOutput out = run(s);
  const auto& t = out.summary["target"];
  REQUIRE(t["targets"].size() == 2);
  const auto& L = t["targets"][0];
  CHECK(L["key"] == "piston.L");
  CHECK(L["requested"] == "piston.L=0.15%");
  CHECK(L["met"] == true);
  CHECK(L["wanted_error"].get<double>() == Approx(0.0015 * out.summary["piston"]["L"]["value"].get<double>()));
  CHECK(L["error"] == out.summary["piston"]["L"]["error"]);
  CHECK(L["error"].get<double>() > 0.75 * L["wanted_error"].get<double>());
  CHECK(t["targets"][1]["met"] == true);  // looser: met on the way
  CHECK(t["binding"] == "piston.L");
  const double actual = t["actual_duration"];
  CHECK(actual == t["planned_duration"].get<double>() + t["extension_duration"].get<double>());
  CHECK(out.summary["params"]["duration"] == actual);
  CHECK(out.summary["params"]["target"] == "piston.L=0.15%, piston.ell3=0.5");
  CHECK(t["pilot_kept"] == false);
  // the last pilot rests on enough blocks, the earlier ones (if any) did not
  const auto& pilots = t["pilots"];
  REQUIRE(pilots.size() >= 1);
  CHECK(pilots.back()["blocks"].get<std::size_t>() >= kMinPilotBlocks);
  CHECK(pilots[0]["duration"] == 300.0);
  CHECK_THAT(out.table, Catch::Matchers::Contains("target piston.L=0.15%: error") &&
                            Catch::Matchers::Contains("collisions per particle (planned"));
  // the counts include the pilots: more collisions than the measurement alone
  CHECK(out.summary["counts"]["collisions_per_particle"].get<double>() > actual + s.transient);
}

// Issue 41: a loose target cost more than the fixed run it replaced (the pilots were discarded,
// and the measurement was never shorter than the last pilot). A pilot that already meets every
// target is the measurement, and a pilot short of blocks runs on instead of starting afresh.
TEST_CASE("run to a loose target: the pilot is the measurement, and costs no more than a fixed run", "[run][target]") {
  SceneParams s;
  s.n = 60;
  s.width = 20;
  s.v_wall = 10;
  s.transient = 300;
  s.trajectories = 2;
  s.pilot = 300;
  s.target = "scaled.L_star=2%";
  const RunOutput out = run(s);
  const auto& t = out.summary["target"];
  CHECK(t["pilot_kept"] == true);
  CHECK(t["all_met"] == true);
  const double measured = t["actual_duration"];
  CHECK(measured == t["pilots"].back()["duration"].get<double>());
  CHECK(t["pilots_duration"].get<double>() == measured);  // (continued pilots: counted once)
  if (t["pilots"].size() > 1) CHECK(t["pilots"][1]["continues"] == true);
  // everything simulated: the transient and the one pilot, as a fixed run of that length
  CHECK(out.summary["counts"]["collisions_per_particle"].get<double>() == Approx(s.transient + measured));
  CHECK(out.summary["params"]["duration"] == measured);
  CHECK_THAT(out.table, Catch::Matchers::Contains("the pilot met every target and is the measurement"));
}

TEST_CASE("run: same seed gives the same summary on 1 and 2 threads (perf aside)", "[run][determinism]") {
  SceneParams s;
  s.n = 60;
  s.width = 15;
  s.transient = 50;
  s.duration = 300;
  s.trajectories = 3;
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  RunOutput a = run_scene(s, one), b = run_scene(s, two);
  a.summary.erase("perf");
  b.summary.erase("perf");
  CHECK(a.summary.dump() == b.summary.dump());
  CHECK(a.hist_ell_csv == b.hist_ell_csv);
  CHECK(a.timeseries_csv == b.timeseries_csv);
  CHECK(a.profiles_csv == b.profiles_csv);
  s.seed = 2;
  RunOutput c = run_scene(s, two);
  c.summary.erase("perf");
  CHECK(c.summary.dump() != a.summary.dump());
}

TEST_CASE("run: an error that cannot be estimated is null in the summary and n/a in the table, never 0", "[run]") {
  SceneParams s;
  s.n = 60;
  s.width = 15;
  s.transient = 20;
  s.duration = 100;
  s.trajectories = 1;  // no spread over trajectories to speak of
  const RunOutput out = run(s);
  const auto& L = out.summary.at("piston").at("L");
  CHECK(L.at("error_trajectories").is_null());
  CHECK(L.at("value").is_number());
  // so short a run against the piston's correlation time is a single block: no jackknife either
  REQUIRE(out.summary.at("errors").at("blocks").get<int>() == 1);
  CHECK(L.at("error").is_null());
  INFO(out.table);
  CHECK(out.table.find("+- 0 ") == std::string::npos);
  CHECK(out.table.find("n/a") != std::string::npos);
}
