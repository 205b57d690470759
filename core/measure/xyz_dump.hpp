// Trajectory files in extended XYZ (read by ASE, OVITO, VMD): configurations of trajectory 0
// at uniform times of its measurement (the format in docs/OUTPUT.md). The file grows as
// FILE.part while the run goes and is renamed to FILE when the run completes, so FILE is
// either whole or absent; a checkpointed run keeps FILE.part and a resumed run cuts it back
// to the frames its checkpoint had reached before appending, so the result equals an
// uninterrupted run's file byte for byte.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "core/engine/scene.hpp"
#include "core/measure/frame.hpp"

namespace vp {

class Engine;

// Frames a scene's dump holds: k * dump_every collisions per particle after the start of the
// measurement, k = 0 .. floor(duration / dump_every) (dump_every 0: duration / 100).
std::uint64_t dump_frame_count(const SceneParams& scene);
double dump_interval_tau(const SceneParams& scene);
// Rows of each frame: the disks and, with a piston, one row for it.
std::uint64_t dump_rows_per_frame(const SceneParams& scene);
// Bytes the file will hold, to within a few per cent.
double dump_size_estimate(const SceneParams& scene);
// "the trajectory file ... will hold about X GB ..." for a file above 1 GB, else "".
std::string dump_size_warning(const SceneParams& scene);
// Before a run: the scene's trajectory file (taken in dir when relative) may be written
// (an existing file only with `overwrite`); throws OutputError naming it.
void check_dump_target(const SceneParams& scene, const std::string& dir, bool overwrite);

// One frame: every body at `time` (in the engine's current epoch).
std::string xyz_frame(const Engine& engine, double time);

class XyzDump {
 public:
  // Starts FILE.part afresh (frames_done = 0) or keeps its first `frames_done` frames
  // (resume); throws OutputError naming the file.
  XyzDump(const SceneParams& scene, std::string path, std::uint64_t frames_done);
  ~XyzDump();  // closes; leaves FILE.part for a resume
  XyzDump(const XyzDump&) = delete;
  XyzDump& operator=(const XyzDump&) = delete;

  void write(const FrameView& view);
  void flush();    // before a checkpoint: every frame so far is in FILE.part
  void finish();   // closes and renames FILE.part to FILE
  void discard();  // closes and removes FILE.part (a run that cannot be resumed)
  const std::string& part_path() const { return part_; }

 private:
  std::string path_, part_;
  std::FILE* file_ = nullptr;
};

}  // namespace vp
