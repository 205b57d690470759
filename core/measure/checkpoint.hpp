// Checkpoints of a run: the full state of every trajectory (engine, random generator,
// accumulators, results so far) with a format version, the scene it belongs to and a
// checksum, written atomically (temporary file, fsync, rename).
//
// File layout: "VIBROCKP" | u32 version | u64 payload bytes | u64 FNV-1a of the payload | payload
// payload: scene keys as text | u32 stage | measurement settings | target progress | u64 collisions done |
//          f64 wall and CPU seconds so far | u32 trajectories | each trajectory's state
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/engine/archive.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/target_rule.hpp"
#include "core/measure/trajectory.hpp"

namespace vp {

// 2: balance-ratio sums in the tally; 3: event queue as times; 4: the final state hash;
// 5: runs to a target (their stages); 6: the disks' memory order (their ids, the renumbering's
// schedule); 7: the time schedule (a flag, and its times: region by region)
constexpr std::uint32_t kCheckpointVersion = 7;

struct RunState {
  SceneParams scene;
  std::uint32_t stage = 0;  // 0: transients, 1: measurements
  MeasureConfig config;     // valid in stage 1
  TargetProgress targets;   // a run to a target: the stage in flight and the pilots so far
  std::uint64_t pairs_done = 0;
  double wall_seconds = 0, cpu_seconds = 0;  // spent before this process (perf only)
  std::vector<std::unique_ptr<Trajectory>> trajectories;
};

void write_checkpoint(const std::string& path, const RunState& state);

// Reads and checks a checkpoint, its trajectories to run on `threads` (0: all cores; region by
// region, core/measure/trajectory.hpp); throws CheckpointError naming the file and what is wrong.
RunState read_checkpoint(const std::string& path, int threads = 1);
RunState parse_checkpoint(const std::string& bytes, const std::string& path, int threads = 1);
// The file with its size and checksum fields made to match its contents (fuzzing the state
// behind the checksum).
std::string checkpoint_checksum_fixed(std::string bytes);

// One engine with its scene (vibropiston.Simulation.checkpoint), framed as above with the
// magic "VIBROSIM": the engine continues bit-identically after reading.
void write_engine_checkpoint(const std::string& path, Engine& engine);
std::unique_ptr<Engine> read_engine_checkpoint(const std::string& path);

// The scene a checkpoint belongs to (reads and checks the whole file).
SceneParams checkpoint_scene(const std::string& path);

// Throws CheckpointError naming the first key where the two scenes differ.
void require_same_scene(const SceneParams& checkpoint, const SceneParams& requested, const std::string& path);

}  // namespace vp
