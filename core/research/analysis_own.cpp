// The figure of a plan of one's own (no research figure, issue 41): every estimate of the
// points' summary.json with its error, in one table and one CSV, and a plot of each estimate
// against each numeric grid axis (one series per value of the other axes).
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/engine/format.hpp"
#include "core/measure/run_output.hpp"
#include "core/research/figures.hpp"

namespace vp {

namespace {

struct SummaryEstimate {
  std::string group, key;
  std::string path() const { return group + "." + key; }
};

// Every estimate the points share: a value with an error, in summary.json's groups.
std::vector<SummaryEstimate> shared_estimates(const SweepData& d) {
  std::vector<SummaryEstimate> out;
  const nlohmann::json& first = d.points.front().summary;
  for (const char* group : {"piston", "gas", "balance", "scaled", "zv"}) {
    if (!first.contains(group) || !first[group].is_object()) continue;
    for (const auto& item : first[group].items()) {
      const std::string key = item.key();  // (a lambda may not capture a structured binding in C++17)
      const nlohmann::json& v = item.value();
      if (!v.is_object() || !v.contains("value") || !v.contains("error")) continue;
      const bool everywhere = std::all_of(d.points.begin(), d.points.end(), [&](const PointData& p) {
        return p.has(group, key) && p.summary[group][key].contains("value");
      });
      if (everywhere) out.push_back({group, key});
    }
  }
  return out;
}

std::vector<std::string> grid_axes(const SweepData& d) {
  std::vector<std::string> axes;
  const nlohmann::json grid =
      d.plan.value("grid", nlohmann::json::object());  // (a copy: items() must outlive the loop)
  for (const auto& [key, values] : grid.items()) axes.push_back(key);
  return axes;
}

// The points along `axis`, one series per value of the other axes, each sorted along it.
std::vector<Plot::Series> along(const SweepData& d, const std::string& axis, const std::vector<std::string>& axes,
                                const SummaryEstimate& e) {
  std::map<std::string, Plot::Series> by_rest;
  std::vector<std::string> order;
  for (const PointData& p : d.points) {
    std::string label;
    for (const std::string& other : axes)
      if (other != axis) label += (label.empty() ? "" : ", ") + other + " " + p.param_text(other);
    if (!by_rest.count(label)) order.push_back(label);
    Plot::Series& s = by_rest[label];
    s.label = label.empty() ? e.path() : label;
    s.points.push_back({p.param(axis), p.value(e.group, e.key), p.error(e.group, e.key)});
  }
  std::vector<Plot::Series> out;
  for (const std::string& label : order) {
    Plot::Series s = by_rest[label];
    std::sort(s.points.begin(), s.points.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
    out.push_back(s);
  }
  return out;
}

}  // namespace

void figure_own(const SweepData& d, FigureOutput& out) {
  const std::vector<SummaryEstimate> estimates = shared_estimates(d);
  const std::vector<std::string> axes = grid_axes(d);
  // the CSV: a row per point and estimate
  std::ostringstream csv;
  csv << "point";
  for (const std::string& a : axes) csv << "," << a;
  csv << ",estimate,value,error\n";
  for (const PointData& p : d.points)
    for (const SummaryEstimate& e : estimates) {
      csv << p.name;
      for (const std::string& a : axes) csv << "," << p.param_text(a);
      csv << "," << e.path() << "," << format_number(p.value(e.group, e.key), 17) << ","
          << format_number(p.error(e.group, e.key), 17) << "\n";
      out.numbers[p.name][e.path()] = {{"value", finite_or_null(p.value(e.group, e.key))},
                                       {"error", finite_or_null(p.error(e.group, e.key))}};
    }
  // the report's table: a row per estimate, a column per point, each to its error's precision
  std::string md = "| estimate |";
  for (const PointData& p : d.points) md += " " + p.name + " |";
  md += "\n|---|";
  for (std::size_t k = 0; k < d.points.size(); ++k) md += "---|";
  md += "\n";
  for (const SummaryEstimate& e : estimates) {
    md += "| " + e.path() + " |";
    for (const PointData& p : d.points)
      md += " " + format_value_error(p.value(e.group, e.key), p.error(e.group, e.key)) + " |";
    md += "\n";
  }
  out.markdown += md;
  // a plot of each estimate against each numeric axis
  std::vector<Plot> plots;
  for (const std::string& axis : axes) {
    if (!std::isfinite(d.points.front().param(axis))) continue;  // (a text axis, e.g. wall: the table has it)
    for (const SummaryEstimate& e : estimates) {
      Plot plot(out.id + "_" + e.group + "_" + e.key + "_vs_" + axis + ".png", e.path() + " against " + axis, axis,
                e.path());
      plot.extra = "set termoption noenhanced\n";  // (the keys' underscores are not subscripts)
      plot.series = along(d, axis, axes, e);
      plots.push_back(plot);
    }
  }
  add_plot_files(out, csv.str(), plots);
}

}  // namespace vp
