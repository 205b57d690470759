// Checkpoints: a run stopped between slices and resumed from its checkpoint ends with the
// same results, bit for bit, as an uninterrupted one; damaged, foreign or other-version
// checkpoints are refused with a message naming the file and the fault.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/measure/checkpoint.hpp"
#include "core/measure/run.hpp"
#include "tests/bulk_box.hpp"

using namespace vp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

SceneParams scene() {
  SceneParams s;
  s.n = 60;
  s.width = 20;
  s.v_wall = 10;
  s.transient = 300;
  s.duration = 3000;
  s.trajectories = 3;
  return s;
}

nlohmann::json strip(nlohmann::json j) {
  j.erase("perf");
  return j;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs until the stop flag is raised after `slices` slices of 2^14 events, returning the
// checkpoint's path.
std::string interrupted_run(const SceneParams& s, const fs::path& dir, const std::string& resume, int slices,
                            int threads = 2) {
  fs::create_directories(dir);
  std::atomic<int> stop{0};
  RunOptions o;
  o.threads = threads;
  o.checkpoint_path = (dir / "checkpoint.bin").string();
  o.checkpoint_every = 1e9;
  o.resume_path = resume;
  o.stop = &stop;
  o.slice_events = 1u << 14;
  o.on_slice = [&](std::uint64_t k) {
    if (static_cast<int>(k) + 1 == slices) stop = 2;
  };
  try {
    run_scene(s, o);
  } catch (const Interrupted& e) {
    CHECK(e.signal == 2);
    CHECK(e.fraction > 0);
    CHECK(e.fraction < 1);
    return o.checkpoint_path;
  }
  FAIL("the run finished before it was stopped");
  return {};
}

}  // namespace

TEST_CASE("stopped twice and resumed: the same results as an uninterrupted run", "[checkpoint]") {
  const SceneParams s = scene();
  RunOptions plain;
  plain.threads = 2;
  const RunOutput reference = run_scene(s, plain);
  const fs::path dir = fs::temp_directory_path() / "vibropiston_ckpt_resume";
  fs::remove_all(dir);
  const std::string first = interrupted_run(s, dir, "", 2);       // in the transients
  const std::string second = interrupted_run(s, dir, first, 12);  // in the measurements
  RunOptions o = plain;
  o.slice_events = 1u << 14;  // slicing changes nothing either
  o.resume_path = second;
  const RunOutput resumed = run_scene(s, o);
  CHECK(strip(resumed.summary) == strip(reference.summary));
  CHECK(resumed.timeseries_csv == reference.timeseries_csv);
  CHECK(resumed.hist_ell_csv == reference.hist_ell_csv);
  CHECK(resumed.profiles_csv == reference.profiles_csv);
  CHECK(resumed.hist_zv_csv == reference.hist_zv_csv);
  CHECK(resumed.summary["perf"]["resumed"] == true);
}

// A run to a target checkpoints its stage (pilot, measurement) and judges the same way after
// a resume: the same pilots, plan and results as without stopping.
TEST_CASE("a run to a target, stopped in its pilots and its measurement: the same results", "[checkpoint][target]") {
  SceneParams s = scene();
  s.pilot = 300;
  s.target = "piston.L=0.15%";  // (beyond the pilots' reach: a measurement follows them)
  RunOptions plain;
  plain.threads = 2;
  const RunOutput reference = run_scene(s, plain);
  REQUIRE(reference.summary["target"]["pilots"].size() >= 2);
  const fs::path dir = fs::temp_directory_path() / "vibropiston_ckpt_target";
  fs::remove_all(dir);
  const std::string first = interrupted_run(s, dir, "", 30);       // in the pilots
  const std::string second = interrupted_run(s, dir, first, 120);  // in the measurement
  CHECK(read_checkpoint(second).targets.stage == TargetStage::measurement);
  RunOptions o = plain;
  o.slice_events = 1u << 14;
  o.resume_path = second;
  const RunOutput resumed = run_scene(s, o);
  CHECK(strip(resumed.summary) == strip(reference.summary));
  CHECK(resumed.timeseries_csv == reference.timeseries_csv);
}

TEST_CASE("hostile checkpoints: truncated, bit-flipped, other version, other scene, not one", "[checkpoint]") {
  const SceneParams s = scene();
  const fs::path dir = fs::temp_directory_path() / "vibropiston_ckpt_hostile";
  fs::remove_all(dir);
  const std::string good = interrupted_run(s, dir, "", 2);
  const std::string bytes = slurp(good);
  REQUIRE(bytes.size() > 1000);
  CHECK_NOTHROW(read_checkpoint(good));
  auto write = [&](const std::string& name, const std::string& contents) {
    const std::string p = (dir / name).string();
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  std::string version = bytes, older = bytes;
  version[8] = 8;
  older[8] = 5;  // the last version before the disks' memory order: its engine state lacks the ids
  const std::vector<std::pair<std::string, std::string>> cases = {
      {write("truncated.bin", bytes.substr(0, bytes.size() - 100)), "truncated"},
      {write("header_only.bin", bytes.substr(0, 12)), "truncated"},
      {write("flipped.bin", flipped), "checksum"},
      {write("version.bin", version), "version 8"},
      {write("older.bin", older), "format version 5, this program reads version 7"},
      {write("empty.bin", ""), "truncated"},
      {write("text.bin", "n = 420\nalpha = 0.9\nmass_ratio = 60\nv_wall = 40\n"), "not a vibropiston checkpoint"},
      {(dir / "missing.bin").string(), "cannot read"},
  };
  for (const auto& [path, needle] : cases) {
    INFO(path);
    try {
      read_checkpoint(path);
      FAIL("accepted");
    } catch (const CheckpointError& e) {
      CHECK_THAT(std::string(e.what()), Contains(needle));
      CHECK_THAT(std::string(e.what()), Contains(path));
    }
  }
  SceneParams other = s;
  other.alpha = 0.9;
  RunOptions o;
  o.resume_path = good;
  CHECK_THROWS_WITH(run_scene(other, o), Contains("another scene") && Contains("'alpha'"));
}

// One trajectory of a large bulk box runs region by region (core/measure/trajectory.hpp):
// stopped in its transient on 2 threads and in its measurement on 3, resumed on 1, it ends
// with the uninterrupted run's results.
TEST_CASE("region by region: stopped twice and resumed on other thread counts, the same results",
          "[checkpoint][large]") {
  SceneParams s = bulk_box(100000, 0.2);
  s.trajectories = 1;
  s.transient = 1;
  s.duration = 2;
  REQUIRE(runs_by_regions(s));
  RunOptions plain;
  plain.threads = 2;
  const RunOutput reference = run_scene(s, plain);
  const fs::path dir = fs::temp_directory_path() / "vibropiston_ckpt_regions";
  fs::remove_all(dir);
  const std::string first = interrupted_run(s, dir, "", 3, 2);       // in the transient
  const std::string second = interrupted_run(s, dir, first, 10, 3);  // in the measurement
  RunOptions o;
  o.threads = 1;
  o.resume_path = second;
  const RunOutput resumed = run_scene(s, o);
  CHECK(strip(resumed.summary) == strip(reference.summary));
  CHECK(resumed.timeseries_csv == reference.timeseries_csv);
  CHECK(resumed.profiles_csv == reference.profiles_csv);
}
