// Finished sweeps as the analysis reads them: each directory's plan.json and its points'
// summary.json files, merged per plan (shards included), and the helpers that group points
// and read their CSV files.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/measure/observables.hpp"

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
  nlohmann::json plan;               // plan.json
  std::vector<std::string> dirs;     // the sweep directories merged
  std::vector<PointData> points;     // finished points, in the plan's order
  std::vector<std::string> missing;  // points of the plan with no finished result
};

// Groups the directories by plan and profile and merges each group's points; a point found
// in two directories must have the same summary (perf fields aside). Throws InputError.
std::vector<SweepData> load_sweeps(const std::vector<std::string>& dirs);

// Summaries compared with the perf fields (timing) removed.
nlohmann::json without_perf(nlohmann::json summary);

// A CSV file as rows of cells (no quoting: the program's own files have none).
std::vector<std::vector<std::string>> read_csv(const std::string& path);

// A CSV file of the program's whose columns are found by their header's names, so that a
// column added or moved does not change what is read. Errors are InputError naming the file
// (and the column, the line).
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // after the header
  int column(const std::string& name) const;   // throws if there is no such column
  double number(std::size_t row, int column) const;
  const std::string& text(std::size_t row, int column) const;
};
CsvTable read_csv_table(const std::string& path);

// The units of a point's scaled quantities (from its summary's params).
ScaledUnits units_of(const PointData& p);

// Points grouped by the values of `keys` (in the plan's order of first appearance), each
// group sorted by M/m.
std::vector<std::vector<const PointData*>> group_by(const SweepData& d, const std::vector<std::string>& keys);

// "α = 0.9, α_P = 0.99": the values of `keys` at point p, for a legend.
std::string series_label(const PointData& p, const std::vector<std::string>& keys);

}  // namespace vp
