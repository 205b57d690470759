// Trajectory files: frames at exactly the requested times (every body at the same instant, as
// an engine stepped to that time has them), the extended-XYZ layout ASE and OVITO read, the
// file whole or absent, and a stopped and resumed run writing the same bytes as an
// uninterrupted one.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/engine/engine.hpp"
#include "core/measure/atomic_file.hpp"
#include "core/measure/run.hpp"
#include "core/measure/xyz_dump.hpp"

using namespace vp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

SceneParams dump_scene(const fs::path& file) {
  SceneParams s;
  s.n = 60;
  s.width = 20;
  s.v_wall = 10;
  s.transient = 200;
  s.duration = 1000;
  s.trajectories = 2;
  s.dump = file.string();
  s.dump_every = 100;
  return s;
}

constexpr std::uint64_t kSliceEvents = 1u << 11;

// Slices of kSliceEvents events an uninterrupted run of `s` takes.
int slices_of(const SceneParams& s) {
  RunOptions o;
  o.threads = 2;
  o.slice_events = kSliceEvents;
  int slices = 0;
  o.on_slice = [&](std::uint64_t) { ++slices; };
  run_scene(s, o);
  return slices;
}

// Runs `s` until a stop flag raised after `stop_at` slices of kSliceEvents stops it.
void run_until_stopped(const SceneParams& s, RunOptions o, int stop_at) {
  std::atomic<int> stop{0};
  o.stop = &stop;
  o.slice_events = kSliceEvents;
  o.on_slice = [&](std::uint64_t k) {
    if (static_cast<int>(k) + 1 == stop_at) stop = 2;
  };
  CHECK_THROWS_AS(run_scene(s, o), Interrupted);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Frame {
  double time = 0, piston_z = 0, piston_v = 0, lattice_height = 0;
  std::vector<std::string> species;
  std::vector<std::array<double, 8>> rows;  // pos (3), vel (3), speed, radius
};

double key_value(const std::string& comment, const std::string& key) {
  const auto at = comment.find(" " + key + "=");
  REQUIRE(at != std::string::npos);
  return std::stod(comment.substr(at + key.size() + 2));
}

std::vector<Frame> parse_xyz(const std::string& text) {
  std::istringstream in(text);
  std::vector<Frame> frames;
  std::string line;
  while (std::getline(in, line)) {
    const int rows = std::stoi(line);
    Frame f;
    std::string comment;
    std::getline(in, comment);
    f.time = key_value(comment, "Time");
    f.piston_z = key_value(comment, "piston_Z");
    f.piston_v = key_value(comment, "piston_V");
    REQUIRE(comment.rfind("Lattice=\"", 0) == 0);
    std::istringstream lattice(comment.substr(9));
    double w, zero;
    lattice >> w >> zero >> zero >> zero >> f.lattice_height;
    CHECK(comment.find("Properties=species:S:1:id:I:1:pos:R:3:vel:R:3:speed:R:1:radius:R:1") != std::string::npos);
    for (int k = 0; k < rows; ++k) {
      std::getline(in, line);
      std::istringstream row(line);
      std::string species;
      int id;
      std::array<double, 8> v{};
      row >> species >> id;
      for (double& x : v) row >> x;
      REQUIRE(row);
      CHECK(id == k);
      f.species.push_back(species);
      f.rows.push_back(v);
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace

TEST_CASE("frame counts and sizes follow dump_every", "[xyz]") {
  SceneParams s = dump_scene("t.xyz");
  CHECK(dump_frame_count(s) == 11);  // 0, 100, ..., 1000
  s.dump_every = 0;
  CHECK(dump_frame_count(s) == 101);  // the default: 100 intervals
  s.dump_every = 300;
  CHECK(dump_frame_count(s) == 4);
  s.dump.clear();
  s.dump_every = 0;
  CHECK(dump_frame_count(s) == 0);
  CHECK_THROWS_WITH(validate_scene([] {
                      SceneParams t;
                      t.dump_every = 5;
                      return t;
                    }()),
                    Contains("key 'dump_every'") && Contains("dump"));
  s.dump = "t.xyz";
  set_scene_key(s, "dump_every", "-1");
  CHECK_THROWS_WITH(validate_scene(s), Contains("key 'dump_every' = -1 is out of range"));
  // The warning before a run that would write more than 1 GB.
  SceneParams big = dump_scene("big.xyz");
  CHECK(dump_size_warning(big).empty());
  big.n = 100000;
  big.dump_every = 1;
  CHECK(dump_size_estimate(big) > 1e9);
  CHECK_THAT(dump_size_warning(big), Contains("'big.xyz' will hold about 11.2 GB (1001 frames of 100001 rows)"));
}

TEST_CASE("every frame holds every body at its requested time", "[xyz]") {
  const fs::path dir = fresh_dir("vibropiston_xyz_times");
  const SceneParams s = dump_scene(dir / "run.xyz");
  RunOptions o;
  o.threads = 2;
  run_scene(s, o);
  REQUIRE(fs::exists(dir / "run.xyz"));
  CHECK_FALSE(fs::exists(dir / "run.xyz.part"));
  const std::string text = slurp(dir / "run.xyz");
  CHECK(static_cast<double>(text.size()) == Approx(dump_size_estimate(s)).epsilon(0.1));
  const std::vector<Frame> frames = parse_xyz(text);
  REQUIRE(frames.size() == dump_frame_count(s));
  // Uniform in time, and each frame equal to trajectory 0's engine stepped to that instant.
  Engine e(s, 0);
  const double spacing = frames[1].time - frames[0].time;
  CHECK(spacing > 0);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    CHECK(f.time - frames[0].time == Approx(k * spacing).epsilon(1e-9));
    while (e.time_offset() + e.next_event_time() <= f.time) REQUIRE(e.step());
    const double t = f.time - e.time_offset();
    REQUIRE(f.rows.size() == static_cast<std::size_t>(s.n + 1));
    for (int i = 0; i < s.n; ++i) {
      double x, z, vx, vz;
      e.disk_at(i, t, x, z, vx, vz);
      x -= s.width * std::floor(x / s.width);
      CHECK(f.species[i] == "Ar");
      CHECK(std::abs(f.rows[i][0] - x) < 1e-9 * s.diameter);
      CHECK(std::abs(f.rows[i][1] - z) < 1e-9 * s.diameter);
      CHECK(f.rows[i][2] == 0);
      CHECK(std::abs(f.rows[i][3] - vx) < 1e-9);
      CHECK(std::abs(f.rows[i][4] - vz) < 1e-9);
      CHECK(f.rows[i][6] == Approx(std::hypot(vx, vz)));
      CHECK(f.rows[i][7] == 0.5 * s.diameter);
      CHECK(f.rows[i][0] >= 0);
      CHECK(f.rows[i][0] < s.width);
    }
    CHECK(f.species[s.n] == "X");
    CHECK(std::abs(f.piston_z - e.piston_height_at(t)) < 1e-9 * s.diameter);
    CHECK(f.rows[s.n][1] == f.piston_z);
    CHECK(f.lattice_height == f.piston_z);
    CHECK(f.rows[s.n][4] == f.piston_v);
  }
}

TEST_CASE("the trajectory file of a stopped and resumed run equals an uninterrupted run's", "[xyz][checkpoint]") {
  const fs::path dir = fresh_dir("vibropiston_xyz_resume");
  RunOptions plain;
  plain.threads = 2;
  const int slices = slices_of(dump_scene(dir / "whole.xyz"));
  const std::string whole = slurp(dir / "whole.xyz");
  REQUIRE(slices > 20);

  const SceneParams s = dump_scene(dir / "cut.xyz");
  auto stopped_run = [&](const std::string& resume, int stop_at) {
    RunOptions o = plain;
    o.checkpoint_path = (dir / "checkpoint.bin").string();
    o.checkpoint_every = 1e9;
    o.resume_path = resume;
    run_until_stopped(s, o, stop_at);
    CHECK_FALSE(fs::exists(dir / "cut.xyz"));  // whole or absent
    CHECK(fs::exists(dir / "cut.xyz.part"));
    return o.checkpoint_path;
  };
  const std::string first = stopped_run("", 3);                   // in the transients
  const std::string second = stopped_run(first, slices * 2 / 3);  // in the measurement, some frames written
  REQUIRE(slurp(dir / "cut.xyz.part").size() > 0);
  REQUIRE(slurp(dir / "cut.xyz.part").size() < whole.size());
  // Frames written after the checkpoint (a run killed between checkpoints) are cut back.
  std::ofstream(dir / "cut.xyz.part", std::ios::app) << "61\nLattice=\"a frame the checkpoint never saw\n";
  RunOptions o = plain;
  o.resume_path = second;
  o.checkpoint_path = second;
  run_scene(s, o);
  CHECK_FALSE(fs::exists(dir / "cut.xyz.part"));
  CHECK(slurp(dir / "cut.xyz") == whole);
}

TEST_CASE("a resume whose partial trajectory file is gone says so", "[xyz][checkpoint]") {
  const fs::path dir = fresh_dir("vibropiston_xyz_gone");
  const SceneParams s = dump_scene(dir / "t.xyz");
  RunOptions o;
  o.threads = 2;
  o.checkpoint_path = (dir / "checkpoint.bin").string();
  o.checkpoint_every = 1e9;
  run_until_stopped(s, o, slices_of(dump_scene(dir / "whole.xyz")) / 2);
  fs::remove(dir / "t.xyz.part");
  RunOptions r;
  r.resume_path = o.checkpoint_path;
  CHECK_THROWS_WITH(run_scene(s, r), Contains("t.xyz.part") && Contains("cannot resume"));
}

TEST_CASE("a run stopped without a checkpoint leaves no partial trajectory file", "[xyz]") {
  const fs::path dir = fresh_dir("vibropiston_xyz_nockpt");
  const SceneParams s = dump_scene(dir / "t.xyz");
  run_until_stopped(s, RunOptions{}, slices_of(dump_scene(dir / "whole.xyz")) / 2);
  CHECK_FALSE(fs::exists(dir / "t.xyz"));
  CHECK_FALSE(fs::exists(dir / "t.xyz.part"));
}

TEST_CASE("the periodic box: no piston row, both directions periodic", "[xyz]") {
  const fs::path dir = fresh_dir("vibropiston_xyz_box");
  SceneParams s;
  s.wall = WallKind::periodic;
  s.n = 40;
  s.width = 20;
  s.height = 20;
  s.alpha = 1;
  s.transient = 10;
  s.duration = 40;
  s.trajectories = 1;
  s.dump = (dir / "box.xyz").string();
  s.dump_every = 10;
  run_scene(s, RunOptions{});
  const std::string text = slurp(dir / "box.xyz");
  CHECK(text.rfind("40\nLattice=\"20 0 0 0 20 0 0 0 1\"", 0) == 0);
  CHECK(text.find("pbc=\"T T F\"") != std::string::npos);
  CHECK(text.find("piston_Z") == std::string::npos);
  CHECK(text.find("\nX ") == std::string::npos);
}
