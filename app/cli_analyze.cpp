#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <utility>

#include "app/cli.hpp"
#include "core/engine/format.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/atomic_file.hpp"
#include "core/research/analysis.hpp"

namespace vp::cli {

namespace {

// Runs `gnuplot script` inside dir; returns false (with the reason) if it could not.
// Disk-disk collisions and CPU-seconds the plan's finished points took (their summaries' counts
// and perf).
std::pair<double, double> simulated(const SweepData& s) {
  double collisions = 0, cpu = 0;
  for (const auto& p : s.points) {
    collisions += p.summary.value("counts", nlohmann::json::object()).value("pair_collisions", 0.0);
    cpu += p.summary.value("perf", nlohmann::json::object()).value("cpu_seconds", 0.0);
  }
  return {collisions, cpu};
}

bool run_gnuplot(const std::string& dir, const std::string& script, std::string& why) {
  const pid_t pid = fork();
  if (pid < 0) {
    why = "fork failed";
    return false;
  }
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  why = WIFEXITED(status) && WEXITSTATUS(status) == 127 ? "gnuplot not found (Debian: apt install gnuplot-nox)"
                                                        : "gnuplot failed on " + script;
  return false;
}

}  // namespace

void add_analyze(CLI::App& app, AnalyzeArgs& args) {
  auto* analyze =
      app.add_subcommand("analyze", "Merge sweep directories (shards too) into figures, CSVs and report.md");
  analyze->add_option("dirs", args.dirs, "Sweep directories")->required();
  analyze->add_option("--out", args.out_dir, "Where figures and report.md go (default: the first directory)");
  analyze->add_flag("--no-plots", args.no_plots, "Write the CSVs and gnuplot scripts but do not run gnuplot");
  analyze->add_flag("--quiet", args.quiet, "Print only warnings");
}

int do_analyze(const AnalyzeArgs& args) {
  const std::string out_dir = args.out_dir.empty() ? args.dirs.front() : args.out_dir;
  std::vector<SweepData> sweeps;
  std::vector<FigureOutput> figures;
  try {
    check_output_dir(out_dir);
    sweeps = load_sweeps(args.dirs);
    for (const auto& s : sweeps) figures.push_back(analyze_sweep(s));
  } catch (const std::runtime_error& e) {  // InputError, OutputError
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  }
  nlohmann::json numbers;
  std::ostringstream report;
  report << "# vibropiston analysis\n\nSweep directories: ";
  for (const auto& d : args.dirs) report << "`" << d << "` ";
  report << "\n\n";
  std::vector<std::string> warnings;
  try {
    make_output_dir(out_dir);
    for (std::size_t k = 0; k < figures.size(); ++k) {
      const FigureOutput& f = figures[k];
      const SweepData& s = sweeps[k];
      for (const auto& [name, contents] : f.files) write_file_atomic(out_dir + "/" + name, contents);
      warnings.insert(warnings.end(), f.warnings.begin(), f.warnings.end());
      bool drawn = false;
      if (!args.no_plots && !f.gnuplot_script.empty()) {
        std::string why;
        drawn = run_gnuplot(out_dir, f.gnuplot_script, why);
        if (!drawn) warnings.push_back(f.id + ": PNG not drawn: " + why);
      }
      report << "## " << f.id << ": " << f.title << "\n\nPlan `" << s.plan.value("plan", "") << "`, profile `"
             << s.plan.value("profile", "") << "`, " << s.points.size() << " of " << s.plan["points"].size()
             << " points finished";
      if (const auto totals = simulated(s); totals.first > 0)
        report << " (" << format_number(totals.first / 1e6, 4) << " M collisions, " << format_number(totals.second, 4)
               << " CPU-seconds)";
      report << ".\n\n";
      if (!s.plan.value("description", "").empty())
        report << (s.plan.value("figure", "").empty() ? "**What it looks at.** "
                                                      : "**What it looks at, and what the research found.** ")
               << s.plan.value("description", "") << "\n\n";
      if (drawn)
        for (const auto& png : f.pngs) report << "![" << f.id << "](" << png << ")\n\n";
      report << "Data: `" << f.id << ".csv`, plot script: `" << f.gnuplot_script << "`.\n\n" << f.markdown << "\n";
      for (const auto& w : f.warnings) report << "> warning: " << w << "\n";
      report << "\n";
      numbers[f.id] = f.numbers;
      numbers[f.id]["plan"] = s.plan.value("plan", "");
      numbers[f.id]["profile"] = s.plan.value("profile", "");
    }
    write_file_atomic(out_dir + "/analysis.json", numbers.dump(2) + "\n");
    write_file_atomic(out_dir + "/report.md", report.str());
  } catch (const OutputError& e) {
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  }
  for (const auto& w : warnings) std::fprintf(stderr, "vibropiston: warning: %s\n", w.c_str());
  if (!args.quiet) {
    for (const auto& f : figures) std::cout << "== " << f.id << ": " << f.title << "\n" << f.markdown << "\n";
    std::cout << "report: " << out_dir << "/report.md\n";
  }
  return 0;
}

}  // namespace vp::cli
