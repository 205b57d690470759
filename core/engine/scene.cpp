#include "core/engine/scene.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/engine/constants.hpp"
#include "core/engine/format.hpp"

namespace vp {

namespace {

// Random sequential placement stalls well before its jamming limit (0.547 in 2D).
constexpr double kMaxInitialPacking = 0.45;

double parse_double(const std::string& key, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError("key '" + key + "': '" + text + "' is not a finite number");
  return v;
}

long long parse_integer(const std::string& key, const std::string& text, long long lo, long long hi) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(begin, &end, 10);
  if (end == begin || *end != '\0' || errno == ERANGE || v < lo || v > hi)
    throw InputError("key '" + key + "': '" + text + "' is not an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return v;
}

void require(bool ok, const std::string& key, const std::string& range, double value) {
  if (!ok) throw InputError("key '" + key + "' = " + format_number(value) + " is out of range: allowed " + range);
}

}  // namespace

const char* wall_name(WallKind w) {
  switch (w) {
    case WallKind::sawtooth:
      return "sawtooth";
    case WallKind::thermal:
      return "thermal";
    case WallKind::periodic:
      return "periodic";
  }
  return "?";
}

const std::vector<std::string>& scene_keys() {
  static const std::vector<std::string> keys = {
      "n",       "width",      "diameter",  "mass",     "gravity",          "alpha",
      "alpha_p", "mass_ratio", "wall",      "v_wall",   "wall_temperature", "height",
      "tc",      "seed",       "transient", "duration", "trajectories",     "layer",
      "dump",    "dump_every"};
  return keys;
}

void set_scene_key(SceneParams& s, const std::string& key, const std::string& value) {
  if (key == "n")
    s.n = static_cast<int>(parse_integer(key, value, 2, 10000000));
  else if (key == "width")
    s.width = parse_double(key, value);
  else if (key == "diameter")
    s.diameter = parse_double(key, value);
  else if (key == "mass")
    s.mass = parse_double(key, value);
  else if (key == "gravity")
    s.gravity = parse_double(key, value);
  else if (key == "alpha")
    s.alpha = parse_double(key, value);
  else if (key == "alpha_p")
    s.alpha_p = parse_double(key, value);
  else if (key == "mass_ratio")
    s.mass_ratio = parse_double(key, value);
  else if (key == "wall") {
    if (value == "sawtooth")
      s.wall = WallKind::sawtooth;
    else if (value == "thermal")
      s.wall = WallKind::thermal;
    else if (value == "periodic")
      s.wall = WallKind::periodic;
    else
      throw InputError("key 'wall': '" + value + "' is not one of sawtooth, thermal, periodic");
  } else if (key == "v_wall")
    s.v_wall = parse_double(key, value);
  else if (key == "wall_temperature")
    s.wall_temperature = parse_double(key, value);
  else if (key == "height")
    s.height = parse_double(key, value);
  else if (key == "tc")
    s.tc = parse_double(key, value);
  else if (key == "seed")
    s.seed = static_cast<std::uint64_t>(parse_integer(key, value, 0, 9007199254740992LL));
  else if (key == "transient")
    s.transient = parse_double(key, value);
  else if (key == "duration")
    s.duration = parse_double(key, value);
  else if (key == "trajectories")
    s.trajectories = static_cast<int>(parse_integer(key, value, 1, 100000));
  else if (key == "layer")
    s.layer = parse_double(key, value);
  else if (key == "dump") {
    if (value.find_first_of("\n\r") != std::string::npos) throw InputError("key 'dump': a path on one line");
    s.dump = value;
  } else if (key == "dump_every")
    s.dump_every = parse_double(key, value);
  else {
    std::string known;
    for (const auto& k : scene_keys()) known += (known.empty() ? "" : ", ") + k;
    throw InputError("unknown key '" + key + "' (known keys: " + known + ")");
  }
}

void validate_scene(const SceneParams& s) {
  require(s.n >= 2, "n", "integer >= 2 (durations count disk-disk collisions)", s.n);
  require(s.diameter > 0, "diameter", "> 0", s.diameter);
  require(s.width >= 3 * s.diameter, "width", ">= 3 diameters (the cell grid needs three columns)", s.width);
  require(s.mass > 0, "mass", "> 0", s.mass);
  require(s.alpha > 0 && s.alpha <= 1, "alpha", "(0, 1]", s.alpha);
  require(s.alpha_p > 0 && s.alpha_p <= 1, "alpha_p", "(0, 1]", s.alpha_p);
  require(s.mass_ratio > 0 && s.mass_ratio <= 1e12, "mass_ratio", "(0, 1e12]", s.mass_ratio);
  require(s.tc >= 0, "tc", ">= 0 (0 turns the TC model off)", s.tc);
  require(s.transient >= 0, "transient", ">= 0 collisions per particle", s.transient);
  require(s.duration > 0, "duration", "> 0 collisions per particle", s.duration);
  require(s.transient + s.duration <= 1e12, "duration", "transient + duration <= 1e12 collisions per particle",
          s.duration);
  require(s.layer > 0, "layer", "> 0 (a length below the piston face)", s.layer);
  require(s.dump_every >= 0, "dump_every", ">= 0 collisions per particle (0: 100 frames over the measurement)",
          s.dump_every);
  if (s.dump.empty() && s.dump_every > 0)
    throw InputError("key 'dump_every': set 'dump' (the trajectory file) too, or leave dump_every at 0");
  if (s.dump_every > 0 && s.duration / s.dump_every > 1e9)
    throw InputError("key 'dump_every' = " + format_number(s.dump_every) +
                     ": more than 1e9 frames; allowed: >= duration / 1e9 = " + format_number(s.duration / 1e9));
  const double disk_area = s.n * kPi * s.diameter * s.diameter / 4;
  if (s.wall == WallKind::periodic) {
    require(s.height >= 3 * s.diameter, "height", ">= 3 diameters for the periodic box", s.height);
    const double phi = disk_area / (s.width * s.height);
    if (phi > kMaxInitialPacking)
      throw InputError("keys 'n', 'width', 'height': the disks cannot fit: packing fraction " + format_number(phi) +
                       " is above the allowed " + format_number(kMaxInitialPacking));
  } else {
    require(s.gravity > 0, "gravity", "> 0 (the piston needs gravity)", s.gravity);
    if (s.wall == WallKind::sawtooth) require(s.v_wall >= 0 && s.v_wall <= 1e9, "v_wall", "[0, 1e9]", s.v_wall);
    if (s.wall == WallKind::thermal)
      require(s.wall_temperature > 0 && s.wall_temperature <= 1e18, "wall_temperature", "(0, 1e18]",
              s.wall_temperature);
  }
}

std::map<std::string, std::string> scene_as_text(const SceneParams& s) {
  return {{"n", std::to_string(s.n)},
          {"width", format_number(s.width)},
          {"diameter", format_number(s.diameter)},
          {"mass", format_number(s.mass)},
          {"gravity", format_number(s.gravity)},
          {"alpha", format_number(s.alpha)},
          {"alpha_p", format_number(s.alpha_p)},
          {"mass_ratio", format_number(s.mass_ratio)},
          {"wall", wall_name(s.wall)},
          {"v_wall", format_number(s.v_wall)},
          {"wall_temperature", format_number(s.wall_temperature)},
          {"height", format_number(s.height)},
          {"tc", format_number(s.tc)},
          {"seed", std::to_string(s.seed)},
          {"transient", format_number(s.transient)},
          {"duration", format_number(s.duration)},
          {"trajectories", std::to_string(s.trajectories)},
          {"layer", format_number(s.layer)},
          {"dump", s.dump},
          {"dump_every", format_number(s.dump_every)}};
}

}  // namespace vp
