// Subcommands of the vibropiston program.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vp::cli {

struct RunArgs {
  std::string scene_file;
  std::vector<std::string> sets;
  std::string out_dir;
  int threads = 0;
  bool quiet = false;
};

void add_run(CLI::App& app, RunArgs& args);
int do_run(const RunArgs& args);  // exit code

}  // namespace vp::cli
