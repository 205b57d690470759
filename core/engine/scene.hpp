// Scene parameters: the immutable description of one simulated system, and their parsing
// from flat keys (the same keys in a TOML scene file, core/measure/scene_file.hpp, and in
// `--set KEY=VALUE`).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/engine/named_values.hpp"

namespace vp {

enum class WallKind { sawtooth, thermal, periodic };
constexpr std::array<NamedValue<WallKind>, 3> kWallNames{
    {{WallKind::sawtooth, "sawtooth"}, {WallKind::thermal, "thermal"}, {WallKind::periodic, "periodic"}}};

struct SceneParams {
  int n = 420;               // number of disks N
  double width = 70.0;       // W, period in x, in the scene's length unit
  double diameter = 1.0;     // d
  double mass = 1.0;         // m, disk mass
  double gravity = 1.0;      // g0 (ignored, taken as 0, for the periodic box)
  double alpha = 0.95;       // disk-disk restitution, in (0, 1]
  double alpha_p = 0.99;     // disk-piston restitution, in (0, 1]
  double mass_ratio = 60.0;  // M/m
  WallKind wall = WallKind::sawtooth;
  double v_wall = 40.0;           // v_W, sawtooth wall velocity (default: dilute, docs/USAGE.md)
  double wall_temperature = 1.0;  // T_w, thermal wall temperature (energy units)
  double height = 0.0;            // periodic box: period in z
  double tc = 0.0;                // TC model: collisions within tc of a disk's previous one are elastic (0 = off)
  std::uint64_t seed = 1;         // base seed; trajectory k uses a stream derived from (seed, k)
  double transient = 2000.0;      // collisions per particle discarded before measuring
  double duration = 50000.0;      // collisions per particle measured (without a target)
  // A run to a precision (core/engine/target.hpp: "KEY=ERROR, ..."; "" measures `duration`):
  // pilots of `pilot` collisions per particle, then a measurement of at most `max_duration`.
  std::string target;
  double pilot = 2000.0;
  double max_duration = 1e6;
  int trajectories = 4;  // independent trajectories
  double layer = 5.0;    // T_L: disks whose centres lie within this length below the piston face
  // Trajectory file (extended XYZ, core/measure/xyz_dump.hpp) of trajectory 0's measurement:
  // its path ("" for none) and the collisions per particle between frames (0: 100 intervals).
  std::string dump;
  double dump_every = 0.0;

  bool has_piston() const { return wall != WallKind::periodic; }
  bool has_target() const { return target.find_first_not_of(" \t") != std::string::npos; }
  double piston_mass() const { return mass_ratio * mass; }
  double effective_gravity() const { return has_piston() ? gravity : 0.0; }
};

// Bad user input (config, flags): the message is one line naming the key and the allowed range.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* wall_name(WallKind w);

// ---- the scene keys: one table ------------------------------------------------------------
// Every front end (scene files, --set, summaries, checkpoints, the Python module's keyword
// types, the page's URL and sliders, the key table of docs/USAGE.md) reads this table; adding a key
// is one entry here plus its use in the engine.

// The walls that use a key (a key moved off its default under another wall is ignored, and
// scene_warnings says so).
enum WallSet : unsigned {
  kSawtoothWall = 1u,
  kThermalWall = 2u,
  kPeriodicBox = 4u,
  kPistonWalls = kSawtoothWall | kThermalWall,
  kEveryWall = kPistonWalls | kPeriodicBox,
};

// How a key's text is read: integer (checked against the range as it is parsed), real
// (finite; the range checked by validate_scene, where the scene's wall uses the key), one of
// the wall names, or text on one line (a path, the targets).
enum class KeyType { integer, real, wall, text };

struct KeyRange {
  double lo = -std::numeric_limits<double>::infinity();  // bounds (infinite: none)
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;  // whether a bound itself is excluded
  const char* note = "";                  // why, or a rule between keys (shown in parentheses)
};

using SceneField = std::variant<int SceneParams::*, std::uint64_t SceneParams::*, double SceneParams::*,
                                WallKind SceneParams::*, std::string SceneParams::*>;

struct SceneKey {
  const char* name;     // as in scene files and --set
  SceneField field;     // the SceneParams member it sets
  KeyRange range;       // allowed values
  const char* unit;     // "" for a pure number
  const char* meaning;  // one line, for the key table of docs/USAGE.md
  unsigned walls;       // WallSet: the walls that use it
};

// The table, in the command line's order.
const std::vector<SceneKey>& scene_key_table();
// The key named `name`, or nullptr.
const SceneKey* find_scene_key(const std::string& name);
KeyType key_type(const SceneKey& key);
// Whether a scene with this wall uses the key.
bool scene_key_used(const SceneKey& key, WallKind wall);
// The allowed values as the errors and the docs write them, e.g. "(0, 1]".
std::string range_text(const SceneKey& key);
// The walls that use a key, as text ("all", "sawtooth", "piston walls", ...).
std::string walls_text(unsigned walls);
// Every key name, in the table's order.
const std::vector<std::string>& scene_keys();

// A typed file (a TOML scene file, a plan) gives a key a string where the key takes a number,
// or a number where it takes a name: InputError "key 'n' takes a number, not the string "420"".
// (The command line's --set has no types: its text is parsed as the key's type.)
void check_key_value_type(const std::string& key, bool given_as_string, const std::string& text);

// Applies KEY=VALUE (VALUE as text) to the scene; throws InputError naming the key.
void set_scene_key(SceneParams& scene, const std::string& key, const std::string& value);
// The same from one "KEY=VALUE" text (`--set`, the tools); without an '=' after a key, InputError
// "SOURCE'TEXT': expected KEY=VALUE" (source: e.g. "--set ").
void set_scene_assignment(SceneParams& scene, const std::string& assignment, const std::string& source = "");

// Checks ranges and mutual consistency; throws InputError naming the key and the range.
void validate_scene(const SceneParams& scene);

// One line per key moved off its default that the scene's wall does not use (it is ignored).
std::vector<std::string> scene_warnings(const SceneParams& scene);

// Every key with its resolved value, as text (for summaries and logs).
std::map<std::string, std::string> scene_as_text(const SceneParams& scene);
// A numeric key's value (NaN for the wall and paths).
double scene_number(const SceneParams& scene, const SceneKey& key);
// One key's value as text.
std::string scene_value_text(const SceneParams& scene, const SceneKey& key);

// The key table of docs/USAGE.md (markdown), made from the table; a test compares the two.
std::string scene_keys_markdown();

}  // namespace vp
