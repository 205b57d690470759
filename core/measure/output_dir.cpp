#include "core/measure/output_dir.hpp"

#include <filesystem>

#include "core/measure/atomic_file.hpp"
#include "core/measure/checkpoint.hpp"
#include "core/measure/run_output.hpp"
#include "core/measure/xyz_dump.hpp"

namespace vp {

namespace fs = std::filesystem;

OutputWords cli_output_words() {
  return {"--out", "--resume", "--force", "vibropiston run --resume ", ""};
}

OutputWords python_output_words() {
  return {"out", "resume=True", "force=True", "vibropiston.run(scene, out='", "', resume=True)"};
}

std::string resumable_checkpoint(const std::string& dir, const OutputWords& words) {
  const std::string checkpoint = (fs::path(dir) / "checkpoint.bin").string();
  if (holds_complete_summary(dir))
    throw InputError(words.resume + " '" + dir + "': the run there is already complete (" + words.force + " with " +
                     words.out + " runs it again from the start)");
  if (!fs::exists(checkpoint)) throw InputError(words.resume + " '" + dir + "': no checkpoint.bin there");
  return checkpoint;
}

RunDir claim_run_dir(const std::string& dir, const SceneParams& scene, bool resume, bool force,
                     const OutputWords& words) {
  check_output_dir(dir);
  RunDir run;
  if (resume) {
    run.checkpoint = resumable_checkpoint(dir, words);
    require_same_scene(checkpoint_scene(run.checkpoint), scene, run.checkpoint);
    run.resuming = true;
    return run;
  }
  run.checkpoint = (fs::path(dir) / "checkpoint.bin").string();
  const bool results = holds_complete_summary(dir);
  const bool unfinished = fs::exists(run.checkpoint);
  // (a finished run has nothing to continue: only an unfinished one is offered resume)
  if (results && !force)
    throw OutputError(words.out + " '" + dir + "' already holds results: use " + words.force +
                      " to replace them, or another " + words.out);
  if (unfinished && !force)
    throw OutputError(words.out + " '" + dir + "' already holds an unfinished run: use " + words.resume +
                      " to continue it, " + words.force + " to overwrite, or another " + words.out);
  check_dump_target(scene, "", force);
  if (unfinished) fs::remove(run.checkpoint);
  return run;
}

}  // namespace vp
