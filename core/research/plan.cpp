#include "core/research/plan.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/engine/format.hpp"
#include "core/measure/target_rule.hpp"
#include "core/research/fit.hpp"

namespace vp {

namespace {

// A TOML value as the text set_scene_key takes; empty if it is not a scalar.
std::string scalar_text(const toml::node& node) {
  if (auto v = node.as_integer()) return std::to_string(v->get());
  if (auto f = node.as_floating_point()) return format_number(f->get(), 12);
  if (auto s = node.as_string()) return s->get();
  if (auto b = node.as_boolean()) return b->get() ? "true" : "false";
  return {};
}

[[noreturn]] void fail(const std::string& path, const toml::node* node, const std::string& what) {
  std::string where = "plan '" + path + "'";
  if (node) where += " line " + std::to_string(node->source().begin.line);
  throw InputError(where + ": " + what);
}

std::vector<std::pair<std::string, std::string>> scene_table(const std::string& path, const toml::node* node,
                                                             const std::string& table_name) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!node) return out;
  const auto* table = node->as_table();
  if (!table) fail(path, node, "'" + table_name + "' must be a table of scene keys");
  for (const auto& [k, v] : *table) {
    const std::string key(k.str());
    if (key == "grid" && table_name.rfind("profiles.", 0) == 0) continue;  // a profile's own grid
    const std::string text = scalar_text(v);
    if (text.empty()) fail(path, &v, "'" + table_name + "." + key + "' must be a number or a string");
    SceneParams probe;
    try {
      check_key_value_type(key, v.is_string(), text);
      set_scene_key(probe, key, text);
    } catch (const InputError& e) {
      fail(path, &v, "[" + table_name + "] " + e.what());
    }
    out.emplace_back(key, text);
  }
  return out;
}

// A grid table, KEY = [values], sorted by key.
PlanGrid grid_table(const std::string& path, const toml::node* g, const std::string& table_name) {
  PlanGrid grid;
  const auto* table = g->as_table();
  if (!table) fail(path, g, "'" + table_name + "' must be a table of KEY = [values]");
  for (const auto& [k, v] : *table) {
    const std::string key(k.str());
    const auto* arr = v.as_array();
    if (!arr || arr->empty()) fail(path, &v, "'" + table_name + "." + key + "' must be a non-empty array of values");
    std::vector<std::string> values;
    for (const auto& item : *arr) {
      const std::string text = scalar_text(item);
      SceneParams probe;
      try {
        if (text.empty()) throw InputError("key '" + key + "': values must be numbers or strings");
        check_key_value_type(key, item.is_string(), text);
        set_scene_key(probe, key, text);
      } catch (const InputError& e) {
        fail(path, &v, "[" + table_name + "] " + e.what());
      }
      if (std::find(values.begin(), values.end(), text) != values.end())
        fail(path, &v, "'" + table_name + "." + key + "' repeats the value " + text);
      values.push_back(text);
    }
    grid.emplace_back(key, values);
  }
  std::sort(grid.begin(), grid.end());
  return grid;
}

double number_of(const std::string& path, const toml::table& t, const std::string& table_name, const std::string& key,
                 double fallback, double lo, double hi) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  double v;
  if (auto i = n->as_integer())
    v = static_cast<double>(i->get());
  else if (auto f = n->as_floating_point())
    v = f->get();
  else
    fail(path, n, "'" + table_name + "." + key + "' must be a number");
  if (!(v >= lo && v <= hi))
    fail(path, n,
         "'" + table_name + "." + key + "' = " + format_number(v, 12) + " is out of range: allowed [" +
             format_number(lo, 12) + ", " + format_number(hi, 12) + "]");
  return v;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

double PlanPoint::cost() const {
  return (scene.transient + scene.duration) * scene.n / 2.0 * scene.trajectories;
}

Plan load_plan(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("plan '" + path + "': cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_plan(text.str(), path);
}

Plan parse_plan(const std::string& text, const std::string& path) {
  Plan plan;
  plan.path = path;
  plan.name = std::filesystem::path(path).stem().string();
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw InputError("plan '" + path + "' line " + std::to_string(e.source().begin.line) + ": " + what);
  }
  static const std::set<std::string> known = {"figure", "title",  "description", "base",
                                              "grid",   "dilute", "analysis",    "profiles"};
  for (const auto& [k, v] : root)
    if (!known.count(std::string(k.str())))
      fail(path, &v,
           "unknown key '" + std::string(k.str()) +
               "' (allowed: figure, title, description, base, grid, dilute, analysis, profiles)");
  // A plan of the research names its figure; a plan of one's own has none (issue 41).
  if (const toml::node* figure = root.get("figure")) {
    plan.figure = scalar_text(*figure);
    static const std::set<std::string> figures = {"1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "fdt"};
    if (!figures.count(plan.figure))
      fail(path, figure, "'figure' = '" + plan.figure + "' is not one of 1 ... 11, fdt (or leave it out)");
  }
  if (const toml::node* t = root.get("title")) plan.title = scalar_text(*t);
  if (const toml::node* t = root.get("description")) {
    if (!t->as_string()) fail(path, t, "'description' must be a string");
    plan.description = t->as_string()->get();
  }
  plan.base = scene_table(path, root.get("base"), "base");

  if (const toml::node* g = root.get("grid")) plan.grid = grid_table(path, g, "grid");

  auto sets_key = [&](const std::string& key) {
    for (const auto& kv : plan.base)
      if (kv.first == key) return true;
    for (const auto& kv : plan.grid)
      if (kv.first == key) return true;
    return false;
  };
  if (const toml::node* d = root.get("dilute")) {
    const auto* t = d->as_table();
    if (!t) fail(path, d, "'dilute' must be a table");
    static const std::set<std::string> dk = {"max_packing_fraction", "v_wall",         "alpha",
                                             "mass_ratio",           "alpha_exponent", "mass_ratio_exponent"};
    for (const auto& [k, v] : *t)
      if (!dk.count(std::string(k.str())))
        fail(path, &v,
             "unknown key 'dilute." + std::string(k.str()) +
                 "' (allowed: max_packing_fraction, v_wall, alpha, mass_ratio, alpha_exponent, "
                 "mass_ratio_exponent)");
    DiluteRule& r = plan.dilute;
    r.max_packing_fraction = number_of(path, *t, "dilute", "max_packing_fraction", r.max_packing_fraction, 0, 0.9);
    r.scale_v_wall = t->get("v_wall") != nullptr;
    r.v_wall = number_of(path, *t, "dilute", "v_wall", r.v_wall, 1e-9, 1e9);
    r.alpha = number_of(path, *t, "dilute", "alpha", r.alpha, 1e-9, 1 - 1e-12);
    r.mass_ratio = number_of(path, *t, "dilute", "mass_ratio", r.mass_ratio, 1e-9, 1e12);
    r.alpha_exponent = number_of(path, *t, "dilute", "alpha_exponent", r.alpha_exponent, -10, 10);
    r.mass_ratio_exponent = number_of(path, *t, "dilute", "mass_ratio_exponent", r.mass_ratio_exponent, -10, 10);
    if (r.scale_v_wall && sets_key("v_wall"))
      fail(path, d, "'dilute.v_wall' scales v_wall per point, but [base] or [grid] also sets v_wall");
  }
  if (const toml::node* a = root.get("analysis")) {
    const auto* t = a->as_table();
    if (!t) fail(path, a, "'analysis' must be a table");
    // key -> allowed range
    static const std::map<std::string, std::pair<double, double>> numbers = {
        {"plateau_mass_ratio", {0, 1e12}}, {"derivative_window", {3, 99}}, {"derivative_degree", {1, 6}}};
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      if (key == "law") {
        const auto* text = v.as_string();
        MassLaw law;
        if (!text || !mass_law_from_key(text->get(), law))
          fail(path, &v, "'analysis.law' must be \"log\" or \"log_corrected\"");
        plan.law = text->get();
      } else if (const auto range = numbers.find(key); range != numbers.end()) {
        plan.analysis[key] = number_of(path, *t, "analysis", key, 0, range->second.first, range->second.second);
      } else {
        fail(path, &v,
             "unknown key 'analysis." + key +
                 "' (allowed: law, plateau_mass_ratio, derivative_window, derivative_degree)");
      }
    }
    if (plan.analysis.count("derivative_degree") && plan.analysis.count("derivative_window") &&
        plan.analysis["derivative_window"] < plan.analysis["derivative_degree"] + 1)
      fail(path, a, "'analysis.derivative_window' must be at least derivative_degree + 1");
  }
  const toml::node* p = root.get("profiles");
  // A plan of one's own may set its run lengths in [base] alone: one profile, "default".
  if (!p && plan.figure.empty())
    plan.profiles["default"] = {};
  else if (!p || !p->as_table() || p->as_table()->empty())
    fail(path, p, "'profiles' (a table of at least one profile, [profiles.NAME]) is required");
  if (p && p->as_table())
    for (const auto& [k, v] : *p->as_table()) {
      const std::string name(k.str());
      plan.profiles[name] = scene_table(path, &v, "profiles." + name);
      if (const toml::node* g = v.as_table() ? v.as_table()->get("grid") : nullptr) {
        // A profile's grid changes some of the plan's axes (a denser or wider mass grid) or adds
        // axes of its own (issue 37: kappa at several alpha in the settle profile only).
        plan.profile_grids[name] = grid_table(path, g, "profiles." + name + ".grid");
      }
    }
  if (!plan.figure.empty())  // the research's plans all run in CI's smoke report and the quick one
    for (const char* needed : {"smoke", "quick", "paper"})
      if (!plan.profiles.count(needed)) fail(path, p, std::string("profile '") + needed + "' is missing");
  // Every point must be a valid scene: expand each profile once.
  for (const auto& [name, kv] : plan.profiles) expand_plan(plan, name);
  return plan;
}

PlanGrid plan_grid(const Plan& plan, const std::string& profile) {
  PlanGrid grid = plan.grid;
  const auto own = plan.profile_grids.find(profile);
  if (own == plan.profile_grids.end()) return grid;
  for (const auto& [own_key, own_values] : own->second) {
    const std::string& key = own_key;  // (a lambda may not capture a structured binding in C++17)
    const auto axis = std::find_if(grid.begin(), grid.end(), [&](const auto& kv) { return kv.first == key; });
    if (axis != grid.end())
      axis->second = own_values;
    else
      grid.emplace_back(own_key, own_values);
  }
  std::sort(grid.begin(), grid.end());  // the names' order: by key, as the plan's [grid]
  return grid;
}

std::vector<PlanPoint> expand_plan(const Plan& plan, const std::string& profile) {
  const auto it = plan.profiles.find(profile);
  if (it == plan.profiles.end()) {
    std::string names;
    for (const auto& [n, kv] : plan.profiles) names += (names.empty() ? "" : ", ") + n;
    throw InputError("--profile '" + profile + "': plan '" + plan.name + "' has profiles " + names);
  }
  const PlanGrid grid = plan_grid(plan, profile);
  std::size_t total = 1;
  for (const auto& [key, values] : grid) total *= values.size();
  std::vector<PlanPoint> points;
  for (std::size_t index = 0; index < total; ++index) {
    PlanPoint pt;
    SceneParams& s = pt.scene;
    for (const auto& [key, value] : plan.base) set_scene_key(s, key, value);
    std::size_t rest = index;
    // last key varies fastest
    std::vector<std::pair<std::string, std::string>> values(grid.size());
    for (std::size_t g = grid.size(); g-- > 0;) {
      const auto& [key, list] = grid[g];
      values[g] = {key, list[rest % list.size()]};
      rest /= list.size();
    }
    for (const auto& [key, value] : values) {
      set_scene_key(s, key, value);
      pt.name += (pt.name.empty() ? "" : "_") + key + "=" + value;
    }
    if (pt.name.empty()) pt.name = "point";
    pt.grid_values = values;
    for (const auto& [key, value] : it->second) set_scene_key(s, key, value);
    const DiluteRule& r = plan.dilute;
    if (r.scale_v_wall) {
      const double inelastic = (1 - s.alpha * s.alpha) / (1 - r.alpha * r.alpha);
      const double v = r.v_wall * std::pow(std::max(inelastic, 1e-12), r.alpha_exponent) *
                       std::pow(s.mass_ratio / r.mass_ratio, r.mass_ratio_exponent);
      s.v_wall = std::stod(format_number(v, 12));  // 12 digits: the same value in every summary and log
    }
    s.seed = s.seed ^ (fnv1a(pt.name) & ((1ull << 53) - 1));
    try {
      validate_scene(s);
      scene_targets(s);  // each names an estimate of the point's summary
    } catch (const InputError& e) {
      throw InputError("plan '" + plan.path + "' profile '" + profile + "' point " + pt.name + ": " + e.what());
    }
    points.push_back(std::move(pt));
  }
  return points;
}

nlohmann::json plan_record(const Plan& plan, const std::string& profile, const std::vector<PlanPoint>& points) {
  nlohmann::json j;
  j["plan"] = plan.name;
  j["figure"] = plan.figure;
  j["title"] = plan.title;
  j["description"] = plan.description;
  j["profile"] = profile;
  j["max_packing_fraction"] = plan.dilute.max_packing_fraction;
  j["analysis"] = plan.analysis;
  j["analysis"]["law"] = plan.law;
  for (const auto& [key, values] : plan_grid(plan, profile)) j["grid"][key] = values;
  j["points"] = nlohmann::json::array();
  for (const auto& p : points) {
    nlohmann::json pj;
    pj["name"] = p.name;
    for (const auto& [k, v] : scene_as_text(p.scene)) pj["params"][k] = v;
    j["points"].push_back(pj);
  }
  return j;
}

}  // namespace vp
