// What a run does with its output directory, one meaning for every front end (`vibropiston
// run --out` and Python's `vibropiston.run(out=...)`): results already there are kept unless
// forced; an unfinished run there (a checkpoint, left by Ctrl-C or a kill) is continued only
// when asked to resume, and overwritten only when forced. Each refusal names the front end's
// own switches.
#pragma once

#include <string>

#include "core/engine/scene.hpp"

namespace vp {

// How a front end names its output directory and its two switches.
struct OutputWords {
  std::string out, resume, force;
  std::string resume_before, resume_after;  // the call that continues a run in DIR: before + DIR + after
  std::string resume_call(const std::string& dir) const { return resume_before + dir + resume_after; }
};
OutputWords cli_output_words();     // --out, --resume, --force
OutputWords python_output_words();  // out=, resume=True, force=True

struct RunDir {
  std::string checkpoint;  // where the run keeps its checkpoint
  bool resuming = false;   // whether it continues from it
};

// Claims `dir` for a run of `scene`: resume continues the unfinished run there (its checkpoint
// must hold the same scene); otherwise a fresh start, refused over results or an unfinished
// run unless `force`. Checks the trajectory file's target too. Throws InputError,
// OutputError or CheckpointError naming the directory and the switch that would help;
// creates nothing (make_output_dir does, once every check has passed).
// The checkpoint of the unfinished run in `dir`, to resume; InputError if the run there is
// complete or there is none.
std::string resumable_checkpoint(const std::string& dir, const OutputWords& words);

RunDir claim_run_dir(const std::string& dir, const SceneParams& scene, bool resume, bool force,
                     const OutputWords& words);

}  // namespace vp
