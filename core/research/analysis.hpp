// Analysis of finished sweeps: merges the points of one plan (shards included) and turns
// them into the research's figures: a CSV per figure, a gnuplot script drawing its PNG(s),
// and a report section with the key numbers (fits with covariance and reduced chi-square,
// effective temperatures with errors from the data and the fit).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/research/sweep_data.hpp"

namespace vp {

struct FigureOutput {
  std::string id;  // file stem: "fig5", "table3", "fdt"
  std::string title;
  std::vector<std::pair<std::string, std::string>> files;  // name, contents (CSV, gnuplot script)
  std::string gnuplot_script;                              // name of the script among files
  std::vector<std::string> pngs;                           // what the script draws
  std::string markdown;                                    // report section: numbers, tables
  // The research's claims measured: the section's last part, left out (with every verdict)
  // where the points cannot decide (analysis.cpp, mark_if_undecisive).
  std::string claims;
  nlohmann::json numbers;
  std::vector<std::string> warnings;
};

FigureOutput analyze_sweep(const SweepData& data);

}  // namespace vp
