// Sweeps: shards run as separate processes merge into the unsharded result; a sweep killed
// mid-way and rerun ends identical to an uninterrupted one; the equilibrium plan passes the
// fluctuation-dissipation check.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <thread>

#include "core/measure/atomic_file.hpp"
#include "core/research/analysis.hpp"
#include "core/research/sweep.hpp"
#include "process.hpp"

using namespace vp;
using Catch::Matchers::Contains;
using vp::test::spawn;
using vp::test::wait_exit;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vibropiston_sweep_" + name);
  fs::remove_all(d);
  return d;
}

std::string small_plan() {
  const fs::path p = fs::temp_directory_path() / "vibropiston_sweep_plan.toml";
  std::ofstream(p) << R"(
figure = "5"
title = "small test plan"
[base]
n = 30
width = 10
v_wall = 20
[grid]
alpha = [0.9, 0.95]
mass_ratio = [10, 20, 40]
[profiles.smoke]
duration = 10
[profiles.quick]
transient = 200
duration = 3000
trajectories = 2
[profiles.paper]
duration = 100000
)";
  return p.string();
}

int finished_points(const fs::path& dir) {
  int n = 0;
  std::error_code ec;
  if (!fs::exists(dir / "points", ec)) return 0;
  for (const auto& e : fs::directory_iterator(dir / "points", ec)) n += fs::exists(e.path() / "summary.json");
  return n;
}

void require_same(const SweepData& a, const SweepData& b) {
  REQUIRE(a.missing.empty());
  REQUIRE(b.missing.empty());
  REQUIRE(a.points.size() == b.points.size());
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    INFO(a.points[k].name);
    CHECK(a.points[k].name == b.points[k].name);
    CHECK(without_perf(a.points[k].summary) == without_perf(b.points[k].summary));
  }
}

}  // namespace

TEST_CASE("three shards in separate processes merge into the unsharded sweep", "[sweep]") {
  const std::string plan_file = small_plan();
  const fs::path whole = fresh_dir("whole");
  SweepOptions o;
  o.out_dir = whole.string();
  o.threads = 2;
  const SweepResult r = run_sweep(load_plan(plan_file), o);
  CHECK(r.ran == 6);
  std::vector<std::string> shard_dirs;
  std::vector<pid_t> pids;
  for (int i = 1; i <= 3; ++i) {
    const fs::path d = fresh_dir("shard" + std::to_string(i));
    shard_dirs.push_back(d.string());
    pids.push_back(
        spawn({"sweep", plan_file, "--out", d.string(), "--shard", std::to_string(i) + "/3", "--threads", "1"}));
  }
  for (pid_t p : pids) CHECK(wait_exit(p) == 0);
  for (const auto& d : shard_dirs) CHECK(finished_points(d) == 2);
  const auto merged = load_sweeps(shard_dirs);
  REQUIRE(merged.size() == 1);
  const auto reference = load_sweeps({whole.string()});
  require_same(reference[0], merged[0]);
  CHECK(analyze_sweep(reference[0]).numbers == analyze_sweep(merged[0]).numbers);
  // a shard alone is incomplete, and says so
  const auto one = load_sweeps({shard_dirs[0]});
  CHECK(one[0].missing.size() == 4);
}

TEST_CASE("a sweep killed mid-way and rerun ends identical to an uninterrupted one", "[sweep]") {
  const std::string plan_file = small_plan();
  const fs::path whole = fresh_dir("whole_kill_ref");
  SweepOptions o;
  o.out_dir = whole.string();
  o.threads = 2;
  run_sweep(load_plan(plan_file), o);
  const fs::path killed = fresh_dir("killed");
  const pid_t pid = spawn({"sweep", plan_file, "--out", killed.string(), "--threads", "2"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (finished_points(killed) < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  wait_exit(pid);
  const int before = finished_points(killed);
  INFO("points finished when killed: " << before);
  CHECK(before >= 2);
  CHECK(before < 6);  // really mid-way
  const pid_t again = spawn({"sweep", plan_file, "--out", killed.string(), "--threads", "2"});
  CHECK(wait_exit(again) == 0);
  require_same(load_sweeps({whole.string()})[0], load_sweeps({killed.string()})[0]);
}

TEST_CASE("a sweep killed with SIGKILL three times, points resumed from checkpoints: identical results",
          "[sweep][checkpoint]") {
  const fs::path p = fs::temp_directory_path() / "vibropiston_sweep_kill3.toml";
  std::ofstream(p) << R"(
figure = "5"
[base]
n = 60
width = 20
v_wall = 10
trajectories = 2
transient = 200
[grid]
mass_ratio = [20, 40, 80]
[profiles.smoke]
duration = 10
[profiles.quick]
duration = 25000
[profiles.paper]
duration = 100000
)";
  const fs::path ref = fresh_dir("kill3_ref"), dir = fresh_dir("kill3");
  SweepOptions o;
  o.out_dir = ref.string();
  o.threads = 2;
  run_sweep(load_plan(p.string()), o);
  const std::vector<std::string> args = {"sweep", p.string(),           "--out", dir.string(), "--threads",
                                         "2",     "--checkpoint-every", "0.05",  "--quiet"};
  std::mt19937 random(1212);
  std::uniform_int_distribution<int> moment_ms(400, 1500);
  int resumed_from_checkpoint = 0;
  for (int k = 0; k < 3; ++k) {
    const pid_t pid = spawn(args);
    std::this_thread::sleep_for(std::chrono::milliseconds(moment_ms(random)));
    ::kill(pid, SIGKILL);
    wait_exit(pid);
    for (const auto& e : fs::directory_iterator(dir / "points"))
      resumed_from_checkpoint += fs::exists(e.path() / "checkpoint.bin");
  }
  CHECK(resumed_from_checkpoint > 0);  // some point was caught in flight with a checkpoint
  CHECK(wait_exit(spawn(args)) == 0);
  require_same(load_sweeps({ref.string()})[0], load_sweeps({dir.string()})[0]);
}

TEST_CASE("a sweep directory of another plan is refused", "[sweep]") {
  const std::string plan_file = small_plan();
  const fs::path d = fresh_dir("other");
  SweepOptions o;
  o.out_dir = d.string();
  o.profile = "smoke";
  run_sweep(load_plan(plan_file), o);
  o.profile = "quick";
  CHECK_THROWS_AS(run_sweep(load_plan(plan_file), o), OutputError);
  o.shard_index = 4;
  o.shard_count = 3;
  CHECK_THROWS_AS(run_sweep(load_plan(plan_file), o), InputError);
}

// A profile with its own grid and a target: the points it runs, and a rerun that finds them
// finished (a run to a target records the duration it measured, not the plan's).
TEST_CASE("a profile with its own mass grid, run to a target, and rerun", "[sweep][target]") {
  const fs::path p = fs::temp_directory_path() / "vibropiston_sweep_target_plan.toml";
  std::ifstream in(small_plan());
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text +=
      "[profiles.settle]\ntransient = 100\ntrajectories = 2\npilot = 200\ntarget = \"piston.L=1%\"\n"
      "[profiles.settle.grid]\nmass_ratio = [15, 30]\n";
  std::ofstream(p) << text;
  const Plan plan = load_plan(p.string());
  const auto points = expand_plan(plan, "settle");
  REQUIRE(points.size() == 4);
  CHECK(points[1].name == "alpha=0.9_mass_ratio=30");
  CHECK(expand_plan(plan, "quick").size() == 6);  // the other profiles keep the plan's grid
  const fs::path d = fresh_dir("target");
  SweepOptions o;
  o.out_dir = d.string();
  o.profile = "settle";
  o.threads = 2;
  const SweepResult first = run_sweep(plan, o);
  CHECK(first.ran == 4);
  const SweepResult again = run_sweep(plan, o);
  CHECK(again.ran == 0);
  CHECK(again.skipped == 4);
  nlohmann::json record;
  std::ifstream(d / "plan.json") >> record;
  CHECK(record["grid"]["mass_ratio"] == nlohmann::json({"15", "30"}));
  // a denser mass grid keeps the finished points and runs only the new ones (issue 37)
  std::string denser = text;
  denser.replace(denser.find("mass_ratio = [15, 30]"), 21, "mass_ratio = [15, 22, 30]");
  std::ofstream(p) << denser;
  const SweepResult more = run_sweep(load_plan(p.string()), o);
  CHECK(more.ran == 2);
  CHECK(more.skipped == 4);
  std::ifstream(d / "plan.json") >> record;
  CHECK(record["grid"]["mass_ratio"] == nlohmann::json({"15", "22", "30"}));
  // a grid that drops a finished point is another sweep
  std::ofstream(p) << text;
  CHECK_THROWS_WITH(run_sweep(load_plan(p.string()), o), Contains("use another --out"));
  // a profile may add an axis of its own: the other profiles' points keep their names
  std::ofstream(p) << text << "alpha_p = [0.8, 0.99]\n";
  const Plan added = load_plan(p.string());
  const auto with_axis = expand_plan(added, "settle");
  REQUIRE(with_axis.size() == 8);
  CHECK(with_axis[1].name == "alpha=0.9_alpha_p=0.8_mass_ratio=30");
  CHECK(with_axis[1].scene.alpha_p == 0.8);
  CHECK(expand_plan(added, "quick")[1].name == expand_plan(plan, "quick")[1].name);
}

// A sweep directory written before a scene key was added resumes: the key is missing from its
// plan.json and summaries, and at its default now.
TEST_CASE("a sweep from before a scene key was added resumes", "[sweep]") {
  const std::string plan_file = small_plan();
  const fs::path d = fresh_dir("older");
  SweepOptions o;
  o.out_dir = d.string();
  o.profile = "smoke";
  run_sweep(load_plan(plan_file), o);
  nlohmann::json record;
  std::ifstream(d / "plan.json") >> record;
  for (auto& p : record["points"]) p["params"].erase("max_duration");
  std::ofstream(d / "plan.json") << record.dump(2);
  for (const auto& e : fs::directory_iterator(d / "points")) {
    nlohmann::json summary;
    std::ifstream(e.path() / "summary.json") >> summary;
    summary["params"].erase("max_duration");
    std::ofstream(e.path() / "summary.json") << summary.dump(2);
  }
  const SweepResult again = run_sweep(load_plan(plan_file), o);
  CHECK(again.ran == 0);
  CHECK(again.skipped == 6);
  // a recorded point with another value of a key is still another sweep
  record["points"][0]["params"]["alpha"] = "0.5";
  std::ofstream(d / "plan.json") << record.dump(2);
  CHECK_THROWS_AS(run_sweep(load_plan(plan_file), o), OutputError);
}

TEST_CASE("equilibrium plan: T_eff = T_w within 3 total errors at every M/m and jointly", "[sweep][physics]") {
  // A small version of assets/plans/equilibrium_fdt.toml: thermal wall, elastic, five masses
  // (the fewest the method check needs to give the derivatives' systematic errors: with four,
  // the model-free derivative was judged on its statistical error alone, an unknown taken as 0).
  // T_w = 1000 keeps the disks' excluded-volume offset of L (d + N B2/W, which the log law
  // cannot absorb) near 0.6% of L; with exact equilibrium values the fit's own bias over
  // these masses is within 1.5% (the method's limit, tests/test_fit.cpp), under 1 SE here.
  const fs::path p = fs::temp_directory_path() / "vibropiston_sweep_fdt.toml";
  std::ofstream(p) << R"(
figure = "fdt"
[base]
n = 60
width = 20
wall = "thermal"
wall_temperature = 1000
alpha = 1
alpha_p = 1
layer = 10
seed = 3
[grid]
mass_ratio = [15, 25, 40, 60, 80]
[profiles.smoke]
duration = 10
[profiles.quick]
transient = 500
duration = 15000
trajectories = 4
[profiles.paper]
duration = 100000
)";
  const fs::path d = fresh_dir("fdt");
  SweepOptions o;
  o.out_dir = d.string();
  o.threads = 2;
  run_sweep(load_plan(p.string()), o);
  const auto data = load_sweeps({d.string()});
  const FigureOutput f = analyze_sweep(data[0]);
  INFO(f.markdown);
  int checked = 0;
  for (const auto& pt : data[0].points) {
    const auto& n = f.numbers.at(pt.name);
    for (const char* method : {"fit", "model_free"}) {
      INFO(pt.name << ", " << method);
      const double dev = n.at("deviation_total").at(method).get<double>();  // in total errors (stat and sys)
      const double err = n.at("Teff_over_Tw").at(method).at("error").get<double>();
      CHECK(std::abs(dev) < 3);
      CHECK(err < 0.05);
      CHECK(err > 0);
    }
    ++checked;
  }
  CHECK(checked == 5);
  for (const auto& j : f.numbers.at("joint")) {
    INFO(j.dump());
    CHECK(j.at("pass").get<bool>());  // the joint tests, with covariance
  }
  CHECK(f.numbers.at("decided").at("model_free").get<bool>());
  CHECK(f.numbers.at("pass").at("model_free").get<bool>());
}
