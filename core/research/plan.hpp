// A sweep plan: a base scene, a grid over scene keys, a rule that keeps every point dilute,
// and profiles (smoke / quick / paper) that set how long each point runs. Plans live in
// assets/plans/, one per figure or table of the research (docs/REPRODUCTION.md).
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/engine/scene.hpp"

namespace vp {

// v_W chosen per point so that the column keeps about the same height in d as at the
// reference point (where v_W = v_wall is known to be dilute). In the dilute limit
// L = L*(alpha, M/m) v_W^2/g0, and L* grows like (1 - alpha^2)^-2 and falls like (M/m)^-1,
// so v_W = v_wall ((1 - alpha^2)/(1 - alpha_ref^2))^alpha_exponent (M/m / M_ref)^mass_ratio_exponent.
// Applied only where neither the base nor the grid sets v_wall.
struct DiluteRule {
  double max_packing_fraction = 0.02;  // analyze flags points whose gas.max_packing_fraction is above
  bool scale_v_wall = false;
  double v_wall = 40, alpha = 0.95, mass_ratio = 60;
  double alpha_exponent = 1.0, mass_ratio_exponent = 0.5;
};

struct PlanPoint {
  std::string name;  // directory name, from the grid values: "alpha=0.94_mass_ratio=60"
  std::vector<std::pair<std::string, std::string>> grid_values;
  SceneParams scene;
  double cost() const;  // disk-disk collisions the point will simulate
};

using PlanGrid = std::vector<std::pair<std::string, std::vector<std::string>>>;  // KEY = [values], sorted by key

struct Plan {
  std::string name;    // the file's stem
  std::string figure;  // which analysis: "1" ... "11", "fdt"
  std::string title;
  std::string description;  // what the figure shows and what to look for (the report's text)
  std::string path;
  std::vector<std::pair<std::string, std::string>> base;
  PlanGrid grid;
  DiluteRule dilute;
  // [analysis]: the figures' numeric options (plateau_mass_ratio, derivative_window,
  // derivative_degree) and the law fitted to L*(M/m) ("log", "log_corrected").
  std::map<std::string, double> analysis;
  std::string law = "log";
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> profiles;
  // [profiles.NAME.grid]: a profile's own values for some of the grid's axes, or axes of its own.
  std::map<std::string, PlanGrid> profile_grids;
};

// The grid a profile runs: the plan's, with the profile's own axes in place of the plan's or
// beside them, sorted by key.
PlanGrid plan_grid(const Plan& plan, const std::string& profile);

// Throws InputError (file, line, key) on malformed or inconsistent plans.
Plan load_plan(const std::string& path);
// The same from the plan's text (`path` names it in errors and gives the plan's name).
Plan parse_plan(const std::string& text, const std::string& path);

// Every grid point with the profile applied, in a fixed order. Each point's seed is derived
// from the base seed and the point's name, so it does not depend on the grid's other points.
std::vector<PlanPoint> expand_plan(const Plan& plan, const std::string& profile);

// What a sweep directory records about its plan (plan.json): enough for analyze.
nlohmann::json plan_record(const Plan& plan, const std::string& profile, const std::vector<PlanPoint>& points);

}  // namespace vp
