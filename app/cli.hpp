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

struct SweepArgs {
  std::string plan_file;
  std::string profile = "quick";
  std::string out_dir;
  int threads = 0;
  std::string shard;
  bool dry_run = false;
  bool quiet = false;
};

void add_sweep(CLI::App& app, SweepArgs& args);
int do_sweep(const SweepArgs& args);

struct AnalyzeArgs {
  std::vector<std::string> dirs;
  std::string out_dir;
  bool no_plots = false;
  bool quiet = false;
};

void add_analyze(CLI::App& app, AnalyzeArgs& args);
int do_analyze(const AnalyzeArgs& args);

}  // namespace vp::cli
