// Analysis of finished sweeps: merges the points of one plan (shards included) and turns
// them into the research's figures: a CSV per figure, a gnuplot script drawing its PNG(s),
// and a report section with the key numbers (fits with covariance and reduced chi-square,
// effective temperatures with errors from the data and the fit).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace vp {

struct PointData {
  std::string name;
  std::string dir;
  nlohmann::json summary;
  double param(const std::string& key) const;
  std::string param_text(const std::string& key) const;
  bool has(const std::string& group, const std::string& key) const;
  double value(const std::string& group, const std::string& key) const;
  double error(const std::string& group, const std::string& key) const;
};

struct SweepData {
  nlohmann::json plan;              // plan.json
  std::vector<std::string> dirs;    // the sweep directories merged
  std::vector<PointData> points;    // finished points, in the plan's order
  std::vector<std::string> missing; // points of the plan with no finished result
};

// Groups the directories by plan and profile and merges each group's points; a point found
// in two directories must have the same summary (perf fields aside). Throws InputError.
std::vector<SweepData> load_sweeps(const std::vector<std::string>& dirs);

struct FigureOutput {
  std::string id;     // file stem: "fig5", "table3", "fdt"
  std::string title;
  std::vector<std::pair<std::string, std::string>> files;  // name, contents (CSV, gnuplot script)
  std::string gnuplot_script;                               // name of the script among files
  std::vector<std::string> pngs;                            // what the script draws
  std::string markdown;                                     // report section: numbers, tables
  nlohmann::json numbers;
  std::vector<std::string> warnings;
};

FigureOutput analyze_sweep(const SweepData& data);

// Summaries compared with the perf fields (timing) removed.
nlohmann::json without_perf(nlohmann::json summary);

}  // namespace vp
