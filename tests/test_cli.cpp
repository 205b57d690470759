// The vibropiston program from the outside: exit codes, one-line errors, no half-written output.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "process.hpp"

using Catch::Matchers::Contains;
using namespace vp::test;
namespace fs = std::filesystem;

namespace {

const char* kFast = "--quiet --set n=20 --set width=10 --set transient=5 --set duration=20 --set trajectories=2";

}  // namespace

TEST_CASE("bad input: exit 2, one line naming the key, nothing written", "[cli]") {
  const fs::path dir = fs::temp_directory_path() / "vibropiston_cli_bad";
  fs::remove_all(dir);
  const std::string out = " --out " + dir.string();
  std::ofstream(dir.string() + ".toml") << "alpha = = 1\n";
  const std::pair<std::string, std::string> cases[] = {
      {"run --set nope=1", "nope"},
      {"run --set alpha=1.5", "alpha"},
      {"run --set alpha=0", "alpha"},
      {"run --set alpha=nan", "alpha"},
      {"run --set mass=-1", "mass"},
      {"run --set mass_ratio=-3", "mass_ratio"},
      {"run --set gravity=0", "gravity"},
      {"run --set gravity=-1", "gravity"},
      {"run --set n=0", "'n'"},
      {"run --set n=1", "'n'"},
      {"run --set n=12x", "'n'"},
      {"run --set width=1", "width"},
      {"run --set wall=periodic --set height=10 --set width=10 --set n=1000", "cannot fit"},
      {"run --set wall=bouncy", "wall"},
      {"run --set trajectories=0", "trajectories"},
      {"run --set duration=-5", "duration"},
      {"run --set alpha", "KEY=VALUE"},
      {"run --scene " + dir.string() + ".toml", "line 1"},
      {"run --scene /no/such/scene.toml", "/no/such/scene.toml"},
      {"run --threads -1", "threads"},
      {"run --dump-every 5", "dump_every"},
      {"run --dump x.xyz --dump-every -5", "dump_every"},
      {"run --bogus-flag", "bogus"},
      {"sweep /no/such/plan.toml", "/no/such/plan.toml"},
      {"sweep " + dir.string() + ".toml", "line 1"},
      {"sweep " VIBROPISTON_SOURCE_DIR "/assets/plans/fig1_traces.toml --profile huge", "--profile 'huge'"},
      {"sweep " VIBROPISTON_SOURCE_DIR "/assets/plans/fig1_traces.toml --shard 0/3", "--shard"},
      {"sweep " VIBROPISTON_SOURCE_DIR "/assets/plans/fig1_traces.toml --shard 4/3", "--shard"},
      {"sweep " VIBROPISTON_SOURCE_DIR "/assets/plans/fig1_traces.toml --shard x", "--shard"},
      {"analyze /no/such/sweep", "/no/such/sweep"},
  };
  for (const auto& [args, named] : cases) {
    const Result r = vibropiston(args + out);
    INFO(args << " -> exit " << r.code << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains(named));
    CHECK(lines(r.err) == 1);
    CHECK(!fs::exists(dir));
  }
  fs::remove(dir.string() + ".toml");
}

TEST_CASE("sweep and analyze from the command line: smoke plan, report with its figure", "[cli]") {
  const fs::path dir = fs::temp_directory_path() / "vibropiston_cli_sweep";
  fs::remove_all(dir);
  const std::string plan = VIBROPISTON_SOURCE_DIR "/assets/plans/fig5_sigma_over_L.toml";
  Result r = vibropiston("sweep " + plan + " --profile smoke --quiet --out " + dir.string());
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(fs::exists(dir / "plan.json"));
  // rerun: nothing left to do
  r = vibropiston("sweep " + plan + " --profile smoke --quiet --out " + dir.string());
  CHECK(r.code == 0);
  // another profile into the same directory is refused
  r = vibropiston("sweep " + plan + " --profile quick --quiet --out " + dir.string());
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("another --out"));
  r = vibropiston("analyze --no-plots --quiet " + dir.string());
  CHECK(r.code == 0);
  CHECK(fs::exists(dir / "report.md"));
  CHECK(fs::exists(dir / "analysis.json"));
  std::ifstream csv(dir / "fig5.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header == "alpha,alpha_p,mass_ratio,v_wall,sigma_over_L,sigma_over_L_error,max_packing_fraction");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  CHECK(rows == 24);
  // A point whose summary lacks the figure's field: left out with a warning naming the file and field.
  fs::path some_point;
  for (const auto& e : fs::directory_iterator(dir / "points")) some_point = e.path();
  nlohmann::json summary;
  std::ifstream(some_point / "summary.json") >> summary;
  summary["piston"].erase("sigma_over_L");
  std::ofstream(some_point / "summary.json") << summary.dump();
  r = vibropiston("analyze --no-plots --quiet " + dir.string());
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Contains("left out: '" + (some_point / "summary.json").string() + "' has no piston.sigma_over_L"));
  fs::remove_all(dir);
}

// A plan whose profile asks for targets: --dry-run runs each point's pilots and prints its
// forecast, or says before any run which point would need more than max_duration.
TEST_CASE("sweep --dry-run with targets: each point's predicted CPU time, or its problem", "[cli][target]") {
  const fs::path dir = fs::temp_directory_path() / "vibropiston_cli_dry_run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto plan = [&](const std::string& target) {
    const fs::path path = dir / "targets.toml";
    std::ofstream(path) << "figure = \"5\"\n[base]\nn = 60\nwidth = 20\nv_wall = 10\n[grid]\nalpha = [0.9, 0.95]\n"
                        << "[profiles.smoke]\ntransient = 100\ntrajectories = 2\npilot = 300\nmax_duration = 30000\n"
                        << "target = \"" << target << "\"\n[profiles.quick]\n[profiles.paper]\n";
    return path.string();
  };
  // (stdout and stderr together)
  Result r = vibropiston("sweep " + plan("piston.L=1%") + " --profile smoke --dry-run --threads 2", true);
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Contains("alpha=0.9  v_wall=10  about") && Contains("alpha=0.95  v_wall=10  about") &&
                        Contains("collisions per particle for piston.L, from pilots of"));
  r = vibropiston("sweep " + plan("piston.L=0.001%") + " --profile smoke --dry-run --threads 2", true);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("WILL FAIL: key 'target': 'piston.L=0.001%' needs about"));
  CHECK_THAT(r.err, Contains("2 points would need more than max_duration"));
  r = vibropiston("sweep " + plan("piston.nothing=1") + " --profile smoke --dry-run");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("'piston.nothing' is not an estimate"));
  CHECK_FALSE(fs::exists(dir / "sweeps"));
  fs::remove_all(dir);
}

TEST_CASE("unwritable output directory: exit 2 before running", "[cli]") {
  const Result r = vibropiston(std::string("run ") + kFast + " --out /proc/vibropiston_cannot_write");
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--out"));
}

TEST_CASE("run writes every documented file, and the same seed gives the same summary", "[cli]") {
  const fs::path a = fs::temp_directory_path() / "vibropiston_cli_a",
                 b = fs::temp_directory_path() / "vibropiston_cli_b";
  fs::remove_all(a);
  fs::remove_all(b);
  REQUIRE(vibropiston(std::string("run ") + kFast + " --threads 1 --out " + a.string()).code == 0);
  REQUIRE(vibropiston(std::string("run ") + kFast + " --threads 2 --out " + b.string()).code == 0);
  for (const char* f : {"summary.json", "timeseries.csv", "hist_ell.csv", "profiles.csv"}) {
    CHECK(fs::exists(a / f));
  }
  for (const auto& entry : fs::directory_iterator(a))
    CHECK(entry.path().filename().string()[0] != '.');  // no temp files
  auto load = [](const fs::path& p) {
    std::ifstream in(p / "summary.json");
    auto j = nlohmann::json::parse(in);
    j.erase("perf");
    return j;
  };
  const auto ja = load(a), jb = load(b);
  CHECK(ja == jb);
  for (const char* key : {"L", "sigma", "ell3", "ell4", "T_P"}) CHECK(ja["piston"][key].contains("error"));
  for (const char* key : {"T_L", "T_L_x", "T_L_z", "max_packing_fraction", "max_packing_height"})
    CHECK(ja["gas"].contains(key));
  for (const char* key : {"L_star", "sigma_star", "sigma_over_L"}) CHECK(ja["scaled"].contains(key));
  for (const char* key : {"wall_force_over_weight", "power_in_over_dissipated"}) CHECK(ja["balance"].contains(key));
  for (const char* key :
       {"pair_collisions", "wall_collisions", "piston_collisions", "tc_elastic", "events", "collisions_per_particle"})
    CHECK(ja["counts"].contains(key));
  CHECK(ja["params"]["n"] == 20);
  CHECK(ja["params"]["wall"] == "sawtooth");
  fs::remove_all(a);
  fs::remove_all(b);
}

namespace {

nlohmann::json summary_without_perf(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  nlohmann::json j;
  in >> j;
  j.erase("perf");
  j["params"].erase("dump");  // each run's own trajectory file
  return j;
}

const std::vector<std::string> kLongRun = {"--quiet",
                                           "--set",
                                           "n=60",
                                           "--set",
                                           "width=20",
                                           "--set",
                                           "v_wall=10",
                                           "--set",
                                           "transient=300",
                                           "--set",
                                           "duration=40000",
                                           "--set",
                                           "trajectories=2",
                                           "--threads",
                                           "2",
                                           "--checkpoint-every",
                                           "0.05"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

}  // namespace

TEST_CASE("run killed with SIGKILL three times and resumed: the summary of an uninterrupted run", "[cli][checkpoint]") {
  const fs::path ref = fs::temp_directory_path() / "vibropiston_kill_ref";
  const fs::path dir = fs::temp_directory_path() / "vibropiston_kill";
  fs::remove_all(ref);
  fs::remove_all(dir);
  REQUIRE(wait_exit(spawn(with({"run", "--out", ref.string(), "--dump", (ref / "t.xyz").string()}, kLongRun))) == 0);
  // Each kill comes a random 0-200 ms after the process has written a new checkpoint: a
  // random moment that is never before the first checkpoint, and each life makes little
  // progress, so the run cannot finish before the third kill however fast the machine.
  std::mt19937 random(20261212);
  std::uniform_int_distribution<int> moment_ms(0, 200);
  auto after_next_checkpoint = [&](fs::file_time_type since) {
    for (int waited = 0; waited < 60000; waited += 2) {
      std::error_code ec;
      const auto t = fs::last_write_time(dir / "checkpoint.bin", ec);
      if (!ec && t > since) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  };
  auto since = fs::file_time_type::clock::now();
  pid_t pid = spawn(with({"run", "--out", dir.string(), "--dump", (dir / "t.xyz").string()}, kLongRun));
  int kills = 0;
  for (int k = 0; k < 3; ++k) {
    after_next_checkpoint(since);
    const int ms = moment_ms(random);
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    ::kill(pid, SIGKILL);
    const int code = wait_exit(pid);
    INFO("kill " << k << " after " << ms << " ms: exit " << code);
    if (code == 128 + SIGKILL) ++kills;
    REQUIRE(fs::exists(dir / "checkpoint.bin"));
    since = fs::last_write_time(dir / "checkpoint.bin");
    pid = spawn(with({"run", "--resume", dir.string()}, kLongRun));
  }
  CHECK(kills == 3);  // every kill landed mid-run
  REQUIRE(wait_exit(pid) == 0);
  CHECK(summary_without_perf(dir) == summary_without_perf(ref));
  CHECK(!fs::exists(dir / "checkpoint.bin"));  // removed once complete
  for (const char* f : {"timeseries.csv", "hist_ell.csv", "hist_zv.csv", "profiles.csv", "t.xyz"}) {
    std::ifstream a(dir / f), b(ref / f);
    CHECK(std::string(std::istreambuf_iterator<char>(a), {}) == std::string(std::istreambuf_iterator<char>(b), {}));
  }
  CHECK(fs::file_size(dir / "t.xyz") > 0);
  CHECK(!fs::exists(dir / "t.xyz.part"));
}

TEST_CASE("SIGINT: a resumable checkpoint and an incomplete summary, and resuming finishes identically",
          "[cli][checkpoint]") {
  const fs::path ref = fs::temp_directory_path() / "vibropiston_int_ref";
  const fs::path dir = fs::temp_directory_path() / "vibropiston_int";
  fs::remove_all(ref);
  fs::remove_all(dir);
  REQUIRE(wait_exit(spawn(with({"run", "--out", ref.string(), "--dump", (ref / "t.xyz").string()}, kLongRun))) == 0);
  const pid_t pid = spawn(with({"run", "--out", dir.string()}, kLongRun));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, SIGINT);
  CHECK(wait_exit(pid) == 130);
  std::ifstream in(dir / "summary.json");
  nlohmann::json j;
  in >> j;
  CHECK(j["complete"] == false);
  CHECK(j["interrupted_by"] == "SIGINT");
  CHECK(j["progress"].get<double>() > 0);
  CHECK(fs::exists(dir / "checkpoint.bin"));
  // a finished run's directory is not reused by accident
  Result r = vibropiston("run --quiet --out " + dir.string());
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("unfinished run") && Contains("--resume"));
  REQUIRE(wait_exit(spawn({"run", "--quiet", "--resume", dir.string()})) == 0);
  CHECK(summary_without_perf(dir) == summary_without_perf(ref));
  r = vibropiston("run --quiet --out " + dir.string());
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("already holds results") && Contains("--force"));
  r = vibropiston("run --quiet --resume " + dir.string());
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("already complete"));
  // a checkpoint of another scene, or a damaged one
  r = vibropiston("run --quiet --resume " + ref.string());
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
}

TEST_CASE("hostile inputs: huge numbers, overflowing counts, damaged checkpoints, a full disk", "[cli][checkpoint]") {
  const fs::path dir = fs::temp_directory_path() / "vibropiston_hostile";
  fs::remove_all(dir);
  const std::pair<std::string, std::string> cases[] = {
      {"run --set alpha=1e400", "alpha"},
      {"run --set duration=1e308", "duration"},
      {"run --set n=99999999999999999999", "'n'"},
      {"run --set trajectories=4294967297", "trajectories"},
      {"run --set seed=-1", "seed"},
      {"run --set mass_ratio=inf", "mass_ratio"},
      {"run --set v_wall=-nan", "v_wall"},
  };
  for (const auto& [args, named] : cases) {
    const Result r = vibropiston(args + " --quiet --out " + dir.string());
    INFO(args << " -> " << r.code << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains(named));
    CHECK(lines(r.err) == 1);
    CHECK(!fs::exists(dir));
  }
  // a damaged checkpoint: bit-flipped, then truncated
  const fs::path run = fs::temp_directory_path() / "vibropiston_hostile_run";
  fs::remove_all(run);
  const pid_t pid = spawn(with({"run", "--out", run.string()}, kLongRun));
  for (int waited = 0; waited < 60000 && !fs::exists(run / "checkpoint.bin"); waited += 2)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // killed once it has a checkpoint
  ::kill(pid, SIGKILL);
  wait_exit(pid);
  REQUIRE(fs::exists(run / "checkpoint.bin"));
  std::string bytes;
  {
    std::ifstream in(run / "checkpoint.bin", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string flipped = bytes;
  flipped[flipped.size() / 3] ^= 0x01;
  for (const auto& [contents, named] :
       {std::pair<std::string, std::string>{flipped, "checksum"}, {bytes.substr(0, bytes.size() / 2), "truncated"}}) {
    std::ofstream(run / "checkpoint.bin", std::ios::binary) << contents;
    const Result r = vibropiston("run --quiet --resume " + run.string());
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Contains(named));
    CHECK(lines(r.err) == 1);
  }
  // a full disk (file size limit): the write fails with a message, no file under a final name
  const fs::path full = fs::temp_directory_path() / "vibropiston_full";
  fs::remove_all(full);
  fs::create_directories(full);
  const std::string cmd = std::string("sh -c \"trap '' XFSZ; ulimit -f 2; exec ") + VIBROPISTON_BINARY + " run " +
                          kFast + " --out " + full.string() + "\" 2>&1 >/dev/null";
  std::string err;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (p && fgets(buf.data(), buf.size(), p)) err += buf.data();
  const int status = p ? pclose(p) : -1;
  INFO(err);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK_THAT(err, Contains("cannot write"));
  CHECK(!fs::exists(full / "summary.json"));
  CHECK(fs::is_empty(full));  // no final name, and no temporary file left behind either
}

TEST_CASE("a second signal exits at once, leaving no damaged file", "[cli][checkpoint]") {
  const fs::path dir = fs::temp_directory_path() / "vibropiston_twice";
  fs::remove_all(dir);
  const pid_t pid = spawn(with({"run", "--out", dir.string()}, kLongRun));
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  ::kill(pid, SIGTERM);
  ::kill(pid, SIGTERM);
  const int code = wait_exit(pid);
  CHECK((code == 143));
  // whatever is there under a final name is whole: the checkpoint loads, a summary parses
  if (fs::exists(dir / "checkpoint.bin")) {
    const Result r = vibropiston("run --quiet --resume " + dir.string());
    CHECK(r.code == 0);
  }
  if (fs::exists(dir / "summary.json")) {
    std::ifstream in(dir / "summary.json");
    nlohmann::json j;
    CHECK_NOTHROW(in >> j);
  }
}

TEST_CASE("bundled scenes and plans by name from any folder, and --version", "[cli]") {
  // from a scratch folder, where no assets/ lies: only the bundled copies are found
  const fs::path scratch = fs::temp_directory_path() / "vibropiston_cli_elsewhere";
  fs::create_directories(scratch);
  const fs::path before = fs::current_path();
  fs::current_path(scratch);
  REQUIRE_FALSE(fs::exists("assets/scenes/default.toml"));
  Result r =
      vibropiston("run --scene equilibrium --set duration=50 --set transient=5 --set trajectories=1 --quiet", true);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Contains("thermal wall, N = 100"));
  r = vibropiston("run --scene assets/scenes/default.toml --set n=20 --set width=10 --set duration=20 --quiet", true);
  CHECK(r.code == 0);
  r = vibropiston("run --scene nope --quiet");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("scene file 'nope': no such file, nor a bundled scene of that name (bundled: ") &&
                        Contains("default, equilibrium"));
  CHECK(lines(r.err) == 1);
  r = vibropiston("sweep fig5_sigma_over_L --profile smoke --dry-run", true);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Contains("plan fig5_sigma_over_L (figure 5), profile smoke"));
  r = vibropiston("sweep fig10_kappa --help", true);  // the plan's own profiles (issue 41)
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Contains("Plan fig10_kappa has the profiles: paper, quick, settle, smoke"));
  r = vibropiston("--version", true);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Contains("vibropiston 0.1.0 (commit ") && Contains(" build)"));
  fs::current_path(before);
}

namespace {

// `sweep PLAN_AND_PROFILE --out DIR/sweep`, then `analyze` it into DIR/report: its report.md.
std::string sweep_and_analyze(const std::string& plan_and_profile, const fs::path& dir) {
  Result r = vibropiston("sweep " + plan_and_profile + " --quiet --out " + (dir / "sweep").string());
  REQUIRE(r.code == 0);
  r = vibropiston("analyze " + (dir / "sweep").string() + " --out " + (dir / "report").string() +
                  " --no-plots --quiet");
  REQUIRE(r.code == 0);
  std::ifstream in(dir / "report" / "report.md");
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

// Issue 41: a smoke report read as science ("does not hold" from 4 blocks a point).
TEST_CASE("a profile too short to decide says so and gives no verdict", "[cli]") {
  const fs::path dir = fs::temp_directory_path() / "vibropiston_cli_smoke_report";
  fs::remove_all(dir);
  const std::string report = sweep_and_analyze("fig9_plateau --profile smoke", dir);
  CHECK_THAT(report, Contains("This profile checks the pipeline; it decides nothing"));
  CHECK_THAT(report, !Contains("The research's conclusion"));
  CHECK_THAT(report, !Contains("does not hold"));
  CHECK_THAT(report, !Contains(": holds"));
  CHECK_THAT(report, Contains("**What it looks at, and what the research found.**"));
  nlohmann::json analysis;
  std::ifstream(dir / "report" / "analysis.json") >> analysis;
  CHECK(analysis["fig9"]["decides"] == false);
  fs::remove_all(dir);
}

// Issue 41: a plan of one's own (docs/PLANS.md's example) runs and is analyzed: every estimate
// against each grid axis.
TEST_CASE("the example plan of one's own: sweep and analyze", "[cli]") {
  const fs::path dir = fs::temp_directory_path() / "vibropiston_cli_own_plan";
  fs::remove_all(dir);
  const std::string plan = std::string(VIBROPISTON_SOURCE_DIR) + "/examples/own_plan.toml";
  Result r = vibropiston("sweep " + plan + " --dry-run", true);
  CHECK(r.code == 2);  // no profile quick, two to choose from: named
  CHECK_THAT(r.err, Contains("--profile 'quick': plan 'own_plan' has profiles precise, short"));
  const std::string report = sweep_and_analyze(plan + " --profile short", dir);
  CHECK_THAT(report, Contains("## own_plan: L*, sigma*_Z and the temperatures against alpha and M/m"));
  CHECK_THAT(report, Contains("| piston.L |") && Contains("| scaled.L_star |"));
  nlohmann::json analysis;
  std::ifstream(dir / "report" / "analysis.json") >> analysis;
  CHECK(analysis["own_plan"]["alpha=0.9_mass_ratio=40"]["scaled.L_star"]["value"].get<double>() > 0);
  std::ifstream gp(dir / "report" / "own_plan.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), {});
  CHECK_THAT(script,
             Contains("own_plan_scaled_L_star_vs_alpha.png") && Contains("own_plan_scaled_L_star_vs_mass_ratio.png"));
  fs::remove_all(dir);
}

// Issue 39: a lesson file checked from the command line, with the viewer's one-line errors.
TEST_CASE("lesson check: a valid lesson file, and a bad one named by lesson, step and field", "[cli]") {
  Result r =
      vibropiston("lesson check " + std::string(VIBROPISTON_SOURCE_DIR) + "/assets/lessons/3_equipartition.json", true);
  CHECK(r.code == 0);
  CHECK_THAT(r.err,
             Contains("lesson '3_equipartition': \"Equipartition fails when driven\", 3 steps") && Contains("valid"));
  const fs::path bad = fs::temp_directory_path() / "vibropiston_bad_lesson.json";
  std::ofstream(bad) << R"({"title": "t", "summary": "s", "steps": [{"text": "x", "preset": "heavy", "run": 10,
    "watch": "L_star", "question": "q?", "answer": "a", "expect": {"above_step": 1}}]})";
  r = vibropiston("lesson check " + bad.string());
  CHECK(r.code == 2);
  CHECK_THAT(r.err,
             Contains("lesson 'vibropiston_bad_lesson': step 1: 'expect.above_step' = 1 must name an earlier step"));
  CHECK(lines(r.err) == 1);
  fs::remove(bad);
}
