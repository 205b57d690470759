#include "core/research/sweep_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/engine/format.hpp"
#include "core/engine/scene.hpp"

namespace vp {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "'");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

CsvTable read_csv_table(const std::string& path) {
  CsvTable t;
  t.path = path;
  auto rows = read_csv(path);
  if (rows.empty()) throw InputError("'" + path + "' is empty (no header)");
  t.header = rows.front();
  t.rows.assign(rows.begin() + 1, rows.end());
  return t;
}

int CsvTable::column(const std::string& name) const {
  const auto at = std::find(header.begin(), header.end(), name);
  if (at != header.end()) return static_cast<int>(at - header.begin());
  std::string names;
  for (const auto& h : header) names += (names.empty() ? "" : ", ") + h;
  throw InputError("'" + path + "' has no column '" + name + "' (columns: " + names + ")");
}

const std::string& CsvTable::text(std::size_t row, int column) const {
  if (static_cast<std::size_t>(column) >= rows[row].size())
    throw InputError("'" + path + "' line " + std::to_string(row + 2) + ": no value in column '" + header[column] +
                     "' (a truncated file?)");
  return rows[row][column];
}

double CsvTable::number(std::size_t row, int column) const {
  const std::string& cell = text(row, column);
  try {
    std::size_t used = 0;
    const double v = std::stod(cell, &used);
    if (used == cell.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError("'" + path + "' line " + std::to_string(row + 2) + ": column '" + header[column] + "' = '" + cell +
                   "' is not a number");
}

ScaledUnits units_of(const PointData& p) {
  const WallKind wall = p.param_text("wall") == "thermal" ? WallKind::thermal : WallKind::sawtooth;
  const bool thermal = wall == WallKind::thermal;
  return scaled_units(wall, p.param("mass"), p.param("gravity"), thermal ? 0.0 : p.param("v_wall"),
                      thermal ? p.param("wall_temperature") : 0.0);
}

std::string series_label(const PointData& p, const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys)
    s += (s.empty() ? "" : ", ") +
         (k == "alpha_p" ? std::string("α_P")
          : k == "alpha" ? std::string("α")
                         : k) +
         " = " + p.param_text(k);
  return s;
}

// Points grouped by the values of `keys` (in the plan's order of first appearance).
std::vector<std::vector<const PointData*>> group_by(const SweepData& d, const std::vector<std::string>& keys) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const PointData*>> groups;
  for (const auto& p : d.points) {
    std::string key;
    for (const auto& k : keys) key += p.param_text(k) + "|";
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&p);
  }
  std::vector<std::vector<const PointData*>> out;
  for (const auto& k : order) {
    auto g = groups[k];
    std::stable_sort(g.begin(), g.end(), [](const PointData* a, const PointData* b) {
      return a->param("mass_ratio") < b->param("mass_ratio");
    });
    out.push_back(g);
  }
  return out;
}

double PointData::param(const std::string& key) const {
  const auto& v = summary.at("params").at(key);
  return v.is_number() ? v.get<double>() : std::nan("");
}

std::string PointData::param_text(const std::string& key) const {
  const auto& v = summary.at("params").at(key);
  if (v.is_string()) return v.get<std::string>();
  return format_number(v.get<double>(), 10);
}

bool PointData::has(const std::string& group, const std::string& key) const {
  return summary.contains(group) && summary[group].contains(key);
}

double PointData::value(const std::string& group, const std::string& key) const {
  if (!has(group, key)) throw InputError("'" + dir + "/summary.json' has no field " + group + "." + key);
  const auto& v = summary[group][key];
  return v.is_object() ? v.at("value").get<double>() : v.get<double>();
}

double PointData::error(const std::string& group, const std::string& key) const {
  if (!has(group, key)) throw InputError("'" + dir + "/summary.json' has no field " + group + "." + key);
  // null: too few blocks for an error (a NaN, never a zero)
  const auto& e = summary[group][key].at("error");
  return e.is_null() ? std::numeric_limits<double>::quiet_NaN() : e.get<double>();
}

nlohmann::json without_perf(nlohmann::json summary) {
  summary.erase("perf");  // timing, and whether the run was resumed from a checkpoint
  return summary;
}

std::vector<SweepData> load_sweeps(const std::vector<std::string>& dirs) {
  std::vector<SweepData> sweeps;
  for (const auto& dir : dirs) {
    const fs::path plan_path = fs::path(dir) / "plan.json";
    std::ifstream in(plan_path);
    if (!in) throw InputError("'" + dir + "' is not a sweep directory (no plan.json)");
    nlohmann::json plan;
    try {
      in >> plan;
    } catch (const nlohmann::json::exception&) {
      throw InputError("'" + plan_path.string() + "' is not valid JSON");
    }
    SweepData* target = nullptr;
    for (auto& s : sweeps)
      if (s.plan.value("plan", "") == plan.value("plan", "") &&
          s.plan.value("profile", "") == plan.value("profile", "")) {
        if (s.plan["points"] != plan["points"])
          throw InputError("'" + dir + "' holds plan '" + plan.value("plan", "") + "' with other points than '" +
                           s.dirs.front() + "': cannot merge");
        target = &s;
      }
    if (!target) {
      sweeps.push_back(SweepData{plan, {}, {}, {}});
      target = &sweeps.back();
    }
    target->dirs.push_back(dir);
  }
  for (auto& s : sweeps) {
    for (const auto& pj : s.plan.at("points")) {
      const std::string name = pj.at("name").get<std::string>();
      const PointData* found = nullptr;
      PointData point;
      for (const auto& dir : s.dirs) {
        const fs::path summary = fs::path(dir) / "points" / name / "summary.json";
        std::ifstream in(summary);
        if (!in) continue;
        nlohmann::json j;
        try {
          in >> j;
        } catch (const nlohmann::json::exception&) {
          throw InputError("'" + summary.string() + "' is not valid JSON");
        }
        if (!j.value("complete", true)) continue;  // interrupted: not a result
        if (found) {
          if (without_perf(j) != without_perf(point.summary))
            throw InputError("point " + name + " differs between '" + point.dir + "' and '" +
                             summary.parent_path().string() + "'");
          continue;
        }
        point = PointData{name, summary.parent_path().string(), j};
        found = &point;
      }
      if (found)
        s.points.push_back(point);
      else
        s.missing.push_back(name);
    }
  }
  return sweeps;
}

}  // namespace vp
