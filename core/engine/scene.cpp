#include "core/engine/scene.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <type_traits>

#include "core/engine/constants.hpp"
#include "core/engine/format.hpp"
#include "core/engine/target.hpp"

namespace vp {

namespace {

// Random sequential placement stalls well before its jamming limit (0.547 in 2D).
constexpr double kMaxInitialPacking = 0.45;
// The cell grids (and the start's scratch grid, two cells per d^2) are indexed by int and
// allocated whole: a period past this many diameters, or a box of more than this area in d^2,
// would overflow them or exhaust memory before the first event.
constexpr double kMaxSpanDiameters = 1e7;
constexpr double kMaxBoxAreaDiameters = 1e8;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

const std::vector<SceneKey>& table() {
  static const std::vector<SceneKey> keys = {
      {"n", &SceneParams::n, {2, 1e7}, "", "number of disks `N`", kEveryWall},
      {"width",
       &SceneParams::width,
       {-kInfinity, kInfinity, false, false, ">= 3 d, <= 1e7 d"},
       "length",
       "period `W` in `x`",
       kEveryWall},
      {"diameter", &SceneParams::diameter, {0, kInfinity, true}, "length", "disk diameter `d`", kEveryWall},
      {"mass", &SceneParams::mass, {0, kInfinity, true}, "mass", "disk mass `m`", kEveryWall},
      {"gravity",
       &SceneParams::gravity,
       {0, kInfinity, true, false, "the piston needs gravity"},
       "length/time^2",
       "`g0`; the periodic box has none",
       kPistonWalls},
      {"alpha", &SceneParams::alpha, {0, 1, true}, "", "disk-disk restitution", kEveryWall},
      {"alpha_p", &SceneParams::alpha_p, {0, 1, true}, "", "disk-piston restitution", kPistonWalls},
      {"mass_ratio", &SceneParams::mass_ratio, {0, 1e12, true}, "", "`M/m`", kPistonWalls},
      {"wall",
       &SceneParams::wall,
       {-kInfinity, kInfinity, false, false, "sawtooth, thermal or periodic"},
       "",
       "`sawtooth` (the research), `thermal` (validation), `periodic` (bulk box, no piston)",
       kEveryWall},
      {"v_wall",
       &SceneParams::v_wall,
       {0, 1e9, false, false, "0 only with alpha = alpha_p = 1"},
       "length/time",
       "sawtooth wall velocity `v_W`",
       kSawtoothWall},
      {"wall_temperature",
       &SceneParams::wall_temperature,
       {0, 1e18, true},
       "energy",
       "thermal wall temperature `T_w`",
       kThermalWall},
      {"height",
       &SceneParams::height,
       {-kInfinity, kInfinity, false, false, ">= 3 d, <= 1e7 d"},
       "length",
       "period in `z` of the periodic box (required there)",
       kPeriodicBox},
      {"tc",
       &SceneParams::tc,
       {0, kInfinity, false, false, "0 turns the TC model off"},
       "time",
       "TC model: a disk-disk collision within `tc` of either disk's previous one is elastic (counted in "
       "`counts.tc_elastic`)",
       kEveryWall},
      {"seed",
       &SceneParams::seed,
       {0, 9007199254740992.0},
       "",
       "base seed; trajectory `k` uses its own stream of (`seed`, `k`)",
       kEveryWall},
      {"transient",
       &SceneParams::transient,
       {0, kInfinity},
       "collisions per particle",
       "discarded before measuring",
       kEveryWall},
      {"duration",
       &SceneParams::duration,
       {0, kInfinity, true, false, "transient + duration <= 1e12"},
       "collisions per particle",
       "measured",
       kEveryWall},
      {"target",
       &SceneParams::target,
       {-kInfinity, kInfinity, false, false, "KEY=ERROR items separated by commas; ERROR > 0, or a percentage"},
       "",
       "run to a precision instead of a duration: the standard error each estimate of `summary.json` (by its path, "
       "e.g. `piston.ell3=0.02`, `scaled.L_star=0.1%`) must reach (docs/USAGE.md, \"Runs to a precision\")",
       kEveryWall},
      {"pilot",
       &SceneParams::pilot,
       {0, 1e11, true},
       "collisions per particle",
       "with a `target`: the first pilot measurement, which sizes the run (lengthened while too short)",
       kEveryWall},
      {"max_duration",
       &SceneParams::max_duration,
       {0, 1e12, true},
       "collisions per particle",
       "with a `target`: the longest measurement allowed; a target needing more is an error after the pilot",
       kEveryWall},
      {"trajectories", &SceneParams::trajectories, {1, 100000}, "", "independent trajectories", kEveryWall},
      {"layer",
       &SceneParams::layer,
       {0, kInfinity, true},
       "length",
       "`T_L` layer: disks whose centres lie within this length below the piston face",
       kPistonWalls},
      {"dump",
       &SceneParams::dump,
       {-kInfinity, kInfinity, false, false, "a path on one line"},
       "",
       "trajectory file (extended XYZ) of trajectory 0's measurement; \"\" for none; in a plan, taken in each "
       "point's directory",
       kEveryWall},
      {"dump_every",
       &SceneParams::dump_every,
       {0, kInfinity, false, false, "0: 100 frames over the measurement"},
       "collisions per particle",
       "between the trajectory file's frames",
       kEveryWall},
  };
  return keys;
}

unsigned wall_bit(WallKind w) {
  switch (w) {
    case WallKind::sawtooth:
      return kSawtoothWall;
    case WallKind::thermal:
      return kThermalWall;
    case WallKind::periodic:
      return kPeriodicBox;
  }
  return 0;
}

// A range's bound as the table would write it: 1e9 rather than 1000000000.
std::string bound_text(double v) {
  const double exponent = std::round(std::log10(std::fabs(v)));
  if (std::fabs(v) >= 1e6 && v == std::copysign(std::pow(10.0, exponent), v))
    return std::string(v < 0 ? "-" : "") + "1e" + std::to_string(static_cast<int>(exponent));
  return format_number(v);
}

bool has_bounds(const KeyRange& r) {
  return std::isfinite(r.lo) || std::isfinite(r.hi);
}

bool in_range(const KeyRange& r, double v) {
  return (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi);
}

double parse_double(const std::string& key, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError("key '" + key + "': '" + text + "' is not a finite number");
  return v;
}

long long parse_integer(const SceneKey& key, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(begin, &end, 10);
  if (end == begin || *end != '\0' || errno == ERANGE || !in_range(key.range, static_cast<double>(v)))
    throw InputError("key '" + std::string(key.name) + "': '" + text + "' is not an integer in " + range_text(key));
  return v;
}

WallKind parse_wall(const std::string& text) {
  if (const NamedValue<WallKind>* row = find_named(kWallNames, text)) return row->value;
  throw InputError("key 'wall': '" + text + "' is not one of " + names_list(kWallNames));
}

}  // namespace

double scene_number(const SceneParams& s, const SceneKey& key) {
  return std::visit(
      [&](auto member) -> double {
        using T = std::decay_t<decltype(s.*member)>;
        if constexpr (std::is_arithmetic_v<T>)
          return static_cast<double>(s.*member);
        else
          return std::nan("");
      },
      key.field);
}

namespace {

void require(bool ok, const std::string& key, const std::string& range, double value) {
  if (!ok) throw InputError("key '" + key + "' = " + format_number(value) + " is out of range: allowed " + range);
}

// The checks that relate keys to one another, after each key's own range.
void validate_relations(const SceneParams& s) {
  require(s.width >= 3 * s.diameter, "width", ">= 3 diameters (the cell grid needs three columns)", s.width);
  require(s.width <= kMaxSpanDiameters * s.diameter, "width", "<= 1e7 diameters (the cell grid's size)", s.width);
  require(s.transient + s.duration <= 1e12, "duration", "transient + duration <= 1e12 collisions per particle",
          s.duration);
  parse_targets(s.target);  // throws on bad syntax
  if (s.has_target() && !s.dump.empty())
    throw InputError("keys 'target', 'dump': a run to a target cannot write a trajectory file (give a duration)");
  if (s.has_target())
    require(s.pilot <= s.max_duration, "pilot", "<= max_duration (the first pilot must fit in it)", s.pilot);
  if (s.dump.empty() && s.dump_every > 0)
    throw InputError("key 'dump_every': set 'dump' (the trajectory file) too, or leave dump_every at 0");
  if (s.dump_every > 0 && s.duration / s.dump_every > 1e9)
    throw InputError("key 'dump_every' = " + format_number(s.dump_every) +
                     ": more than 1e9 frames; allowed: >= duration / 1e9 = " + format_number(s.duration / 1e9));
  if (s.wall == WallKind::sawtooth && s.v_wall == 0 && (s.alpha < 1 || s.alpha_p < 1))
    throw InputError(
        "key 'v_wall' = 0: a floor at rest gives an inelastic gas no energy, so it collapses; allowed: "
        "v_wall > 0, or 0 with alpha = alpha_p = 1 (a closed elastic box)");
  if (s.wall == WallKind::periodic) {
    require(s.height >= 3 * s.diameter, "height", ">= 3 diameters for the periodic box", s.height);
    require(s.height <= kMaxSpanDiameters * s.diameter, "height", "<= 1e7 diameters (the cell grid's size)", s.height);
    const double area = s.width * s.height / (s.diameter * s.diameter);
    if (area > kMaxBoxAreaDiameters)
      throw InputError("keys 'width', 'height': the box's area " + format_number(area, 3) +
                       " d^2 is above the allowed 1e8 d^2 (the cell grid's size)");
    const double phi = s.n * kPi * s.diameter * s.diameter / 4 / (s.width * s.height);
    if (phi > kMaxInitialPacking)
      throw InputError("keys 'n', 'width', 'height': the disks cannot fit: packing fraction " + format_number(phi) +
                       " is above the allowed " + format_number(kMaxInitialPacking));
  }
}

}  // namespace

const char* wall_name(WallKind w) {
  return name_of(kWallNames, w);
}

const std::vector<SceneKey>& scene_key_table() {
  return table();
}

const SceneKey* find_scene_key(const std::string& name) {
  const auto& keys = table();
  const auto it = std::find_if(keys.begin(), keys.end(), [&](const SceneKey& k) { return name == k.name; });
  return it == keys.end() ? nullptr : &*it;
}

void check_key_value_type(const std::string& key, bool given_as_string, const std::string& text) {
  const SceneKey* k = find_scene_key(key);
  if (!k) return;  // (set_scene_key names an unknown key)
  const KeyType type = key_type(*k);
  const bool numeric = type == KeyType::integer || type == KeyType::real;
  if (numeric && given_as_string)
    throw InputError("key '" + key + "' takes a number, not the string \"" + text + "\" (write it without quotes)");
  if (!numeric && !given_as_string)
    throw InputError("key '" + key + "' takes " + (type == KeyType::wall ? "a wall's name" : "a string") +
                     " in quotes, not " + text);
}

KeyType key_type(const SceneKey& key) {
  return std::visit(
      [](auto member) {
        using T = std::decay_t<decltype(SceneParams{}.*member)>;
        if constexpr (std::is_same_v<T, double>)
          return KeyType::real;
        else if constexpr (std::is_same_v<T, WallKind>)
          return KeyType::wall;
        else if constexpr (std::is_same_v<T, std::string>)
          return KeyType::text;
        else
          return KeyType::integer;
      },
      key.field);
}

bool scene_key_used(const SceneKey& key, WallKind wall) {
  return (key.walls & wall_bit(wall)) != 0;
}

std::string range_text(const SceneKey& key) {
  const KeyRange& r = key.range;
  std::string bounds;
  if (std::isfinite(r.lo) && std::isfinite(r.hi))
    bounds = std::string(r.lo_open ? "(" : "[") + bound_text(r.lo) + ", " + bound_text(r.hi) + (r.hi_open ? ")" : "]");
  else if (std::isfinite(r.lo))
    bounds = std::string(r.lo_open ? "> " : ">= ") + bound_text(r.lo);
  else if (std::isfinite(r.hi))
    bounds = std::string(r.hi_open ? "< " : "<= ") + bound_text(r.hi);
  if (!*r.note) return bounds;
  return bounds.empty() ? r.note : bounds + " (" + r.note + ")";
}

std::string walls_text(unsigned walls) {
  if (walls == kEveryWall) return "all";
  if (walls == kPistonWalls) return "sawtooth, thermal";
  std::string text;
  for (WallKind w : {WallKind::sawtooth, WallKind::thermal, WallKind::periodic})
    if (walls & wall_bit(w)) text += (text.empty() ? "" : ", ") + std::string(wall_name(w));
  return text;
}

const std::vector<std::string>& scene_keys() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& k : table()) n.push_back(k.name);
    return n;
  }();
  return names;
}

void set_scene_assignment(SceneParams& scene, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(source + "'" + assignment + "': expected KEY=VALUE");
  set_scene_key(scene, assignment.substr(0, eq), assignment.substr(eq + 1));
}

void set_scene_key(SceneParams& s, const std::string& name, const std::string& value) {
  const SceneKey* key = find_scene_key(name);
  if (!key) {
    std::string known;
    for (const auto& k : scene_keys()) known += (known.empty() ? "" : ", ") + k;
    throw InputError("unknown key '" + name + "' (known keys: " + known + ")");
  }
  std::visit(
      [&](auto member) {
        using T = std::decay_t<decltype(s.*member)>;
        if constexpr (std::is_same_v<T, double>) {
          s.*member = parse_double(name, value);
        } else if constexpr (std::is_same_v<T, WallKind>) {
          s.*member = parse_wall(value);
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (value.find_first_of("\n\r") != std::string::npos)
            throw InputError("key '" + name + "': text on one line");
          s.*member = value;
        } else {
          s.*member = static_cast<T>(parse_integer(*key, value));
        }
      },
      key->field);
}

void validate_scene(const SceneParams& s) {
  for (const SceneKey& key : table()) {
    if (!scene_key_used(key, s.wall) || !has_bounds(key.range)) continue;
    const double v = scene_number(s, key);
    require(in_range(key.range, v), key.name, range_text(key), v);
  }
  validate_relations(s);
}

std::vector<std::string> scene_warnings(const SceneParams& s) {
  std::vector<std::string> lines;
  const auto defaults = scene_as_text(SceneParams{});
  for (const SceneKey& key : table()) {
    if (scene_key_used(key, s.wall)) continue;
    const std::string text = scene_value_text(s, key);
    if (text == defaults.at(key.name)) continue;
    lines.push_back("key '" + std::string(key.name) + "' = " + text + " is ignored with wall = " + wall_name(s.wall) +
                    " (used only by " + walls_text(key.walls) + ")");
  }
  // A run measures either a duration or to a target: the other's keys are ignored.
  const std::vector<const char*> unused =
      s.has_target() ? std::vector<const char*>{"duration"} : std::vector<const char*>{"pilot", "max_duration"};
  for (const char* name : unused) {
    const std::string text = scene_value_text(s, *find_scene_key(name));
    if (text == defaults.at(name)) continue;
    lines.push_back("key '" + std::string(name) + "' = " + text + " is ignored " +
                    (s.has_target() ? "with a target (the pilot sizes the run)" : "without a target"));
  }
  return lines;
}

std::string scene_value_text(const SceneParams& s, const SceneKey& key) {
  return std::visit(
      [&](auto member) -> std::string {
        using T = std::decay_t<decltype(s.*member)>;
        if constexpr (std::is_same_v<T, double>)
          return format_number(s.*member);
        else if constexpr (std::is_same_v<T, WallKind>)
          return wall_name(s.*member);
        else if constexpr (std::is_same_v<T, std::string>)
          return s.*member;
        else
          return std::to_string(s.*member);
      },
      key.field);
}

std::map<std::string, std::string> scene_as_text(const SceneParams& s) {
  std::map<std::string, std::string> texts;
  for (const SceneKey& key : table()) texts[key.name] = scene_value_text(s, key);
  return texts;
}

std::string scene_keys_markdown() {
  const SceneParams defaults;
  std::string md = "| key | default | unit | allowed | walls | meaning |\n|---|---|---|---|---|---|\n";
  for (const SceneKey& key : table()) {
    const KeyType type = key_type(key);
    std::string value = "`" + scene_value_text(defaults, key) + "`";
    if (type == KeyType::real) value = shortest_number(scene_number(defaults, key));
    if (type == KeyType::integer) value = scene_value_text(defaults, key);
    if (type == KeyType::text) value = "`\"" + scene_value_text(defaults, key) + "\"`";
    md += "| `" + std::string(key.name) + "` | " + value + " | " + key.unit + " | " + range_text(key) + " | " +
          walls_text(key.walls) + " | " + key.meaning + " |\n";
  }
  return md;
}

}  // namespace vp
