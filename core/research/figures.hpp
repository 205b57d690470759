// The figures of `analyze` (analysis.cpp's table names them), for the files that draw them:
// analysis.cpp (traces, distributions, moments, v_W, the joint histogram, scalar curves),
// analysis_teff.cpp, analysis_plateau.cpp and analysis_kappa.cpp (fig8-10), analysis_fdt.cpp
// (the equilibrium check) and analysis_own.cpp (a plan of one's own).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/research/analysis.hpp"
#include "core/research/gnuplot.hpp"
#include "core/research/sweep_data.hpp"

namespace vp {

// A figure's files: its CSV and the gnuplot script drawing `plots`, named after the figure,
// and the PNGs that script writes.
void add_plot_files(FigureOutput& out, const std::string& csv, const std::vector<Plot>& plots);
// A CSV line of numbers, 10 significant digits.
std::string csv_line(const std::vector<double>& v);

// A CSV file's columns as one list, from which its header and its rows are both written (issue
// 38: rows of 29 positional values stood against a separate header string): each column's
// name, its unit ("" for a pure number; analysis.json's "csv_columns"), and how its value is
// read from a row.
template <class Row>
struct CsvColumn {
  std::string name;
  std::string unit;
  std::function<double(const Row&)> value;
};

template <class Row>
std::string csv_header(const std::vector<CsvColumn<Row>>& columns) {
  std::string header;
  for (const auto& c : columns) header += (header.empty() ? "" : ",") + c.name;
  return header + "\n";
}

template <class Row>
std::string csv_row(const std::vector<CsvColumn<Row>>& columns, const Row& row) {
  std::vector<double> values;
  for (const auto& c : columns) values.push_back(c.value(row));
  return csv_line(values);
}

template <class Row>
nlohmann::json csv_columns_json(const std::vector<CsvColumn<Row>>& columns) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : columns) j.push_back({{"name", c.name}, {"unit", c.unit}});
  return j;
}

void figure_teff(const SweepData& d, FigureOutput& out);     // fig8: T_eff/T_L, T_eff/T_P
void figure_plateau(const SweepData& d, FigureOutput& out);  // fig9: b against 1 - alpha^2
void figure_kappa(const SweepData& d, FigureOutput& out);    // fig10: kappa and its slope
void figure_fdt(const SweepData& d, FigureOutput& out);      // the equilibrium check T_eff = T_w
void figure_own(const SweepData& d, FigureOutput& out);      // a plan of one's own: every estimate

}  // namespace vp
