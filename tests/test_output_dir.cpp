// One meaning of an output directory for the command line and Python.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "core/measure/output_dir.hpp"

using namespace vp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
// The message of any error the call throws (InputError, OutputError or CheckpointError alike).
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

fs::path scratch(const char* name) {
  const fs::path dir = fs::temp_directory_path() / ("vp_output_dir_" + std::string(name));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
}  // namespace

TEST_CASE("a fresh or empty directory is claimed, nothing made", "[output]") {
  const fs::path dir = scratch("fresh") / "new";
  const RunDir r = claim_run_dir(dir.string(), SceneParams{}, false, false, cli_output_words());
  CHECK_FALSE(r.resuming);
  CHECK(r.checkpoint == (dir / "checkpoint.bin").string());
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("results and unfinished runs are refused in each front end's words", "[output]") {
  const fs::path dir = scratch("held");
  std::ofstream(dir / "summary.json") << "{\"complete\": true}";
  const SceneParams s;
  CHECK_THAT(error_of([&] { claim_run_dir(dir.string(), s, false, false, cli_output_words()); }),
             Contains("--out '" + dir.string() +
                      "' already holds results: use --force to replace them, or another "
                      "--out"));
  // (no advice to resume a finished run: issue 41)
  CHECK_THAT(error_of([&] { claim_run_dir(dir.string(), s, false, false, cli_output_words()); }),
             !Contains("--resume"));
  CHECK_THAT(error_of([&] { claim_run_dir(dir.string(), s, true, false, cli_output_words()); }),
             Contains("--resume '" + dir.string() +
                      "': the run there is already complete (--force with --out runs it "
                      "again from the start)"));
  CHECK_NOTHROW(claim_run_dir(dir.string(), s, false, true, cli_output_words()));

  const fs::path run = scratch("unfinished");
  std::ofstream(run / "checkpoint.bin") << "x";
  CHECK_THAT(error_of([&] { claim_run_dir(run.string(), s, false, false, python_output_words()); }),
             Contains("out '" + run.string() +
                      "' already holds an unfinished run: use resume=True to continue it, "
                      "force=True to overwrite, or another out"));
  // resume reads the checkpoint (this one is damaged: named), force starts afresh and removes it
  CHECK_THAT(error_of([&] { claim_run_dir(run.string(), s, true, false, python_output_words()); }),
             Contains("checkpoint.bin"));
  CHECK(fs::exists(run / "checkpoint.bin"));
  CHECK_FALSE(claim_run_dir(run.string(), s, false, true, python_output_words()).resuming);
  CHECK_FALSE(fs::exists(run / "checkpoint.bin"));
  CHECK_THAT(error_of([&] { claim_run_dir(run.string(), s, true, false, cli_output_words()); }),
             Contains("no checkpoint.bin there"));
}

TEST_CASE("the call that resumes, in each front end's words", "[output]") {
  CHECK(cli_output_words().resume_call("runs/a") == "vibropiston run --resume runs/a");
  CHECK(python_output_words().resume_call("runs/a") == "vibropiston.run(scene, out='runs/a', resume=True)");
}
