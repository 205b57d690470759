// Scene parameters: the immutable description of one simulated system, and their parsing
// from flat keys (the same keys in a TOML scene file, core/measure/scene_file.hpp, and in
// `--set KEY=VALUE`).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace vp {

enum class WallKind { sawtooth, thermal, periodic };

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
  double v_wall = 40.0;           // v_W, sawtooth wall velocity (default: dilute, see README)
  double wall_temperature = 1.0;  // T_w, thermal wall temperature (energy units)
  double height = 0.0;            // periodic box: period in z
  double tc = 0.0;                // TC model: collisions within tc of a disk's previous one are elastic (0 = off)
  std::uint64_t seed = 1;         // base seed; trajectory k uses a stream derived from (seed, k)
  double transient = 2000.0;      // collisions per particle discarded before measuring
  double duration = 50000.0;      // collisions per particle measured
  int trajectories = 4;           // independent trajectories
  double layer = 5.0;             // T_L: disks whose centres lie within this length below the piston face
  // Trajectory file (extended XYZ, core/measure/xyz_dump.hpp) of trajectory 0's measurement:
  // its path ("" for none) and the collisions per particle between frames (0: 100 intervals).
  std::string dump;
  double dump_every = 0.0;

  bool has_piston() const { return wall != WallKind::periodic; }
  double piston_mass() const { return mass_ratio * mass; }
  double effective_gravity() const { return has_piston() ? gravity : 0.0; }
};

// Bad user input (config, flags): the message is one line naming the key and the allowed range.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* wall_name(WallKind w);
const std::vector<std::string>& scene_keys();

// Applies KEY=VALUE (VALUE as text) to the scene; throws InputError naming the key.
void set_scene_key(SceneParams& scene, const std::string& key, const std::string& value);

// Checks ranges and mutual consistency; throws InputError naming the key and the range.
void validate_scene(const SceneParams& scene);

// Every key with its resolved value, as text (for summaries and logs).
std::map<std::string, std::string> scene_as_text(const SceneParams& scene);

}  // namespace vp
