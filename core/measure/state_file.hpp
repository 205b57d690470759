// A small state file: a scene and the bodies' positions and velocities at one instant, exact to
// the bit (doubles as C99 hexadecimal text), in JSON. The browser's engine starts from one
// written natively and must reach the same state hash (the random start itself cannot be
// shared: its Maxwellian draws use the C library's log and cos, which differ between libcs).
//
//   {"format": "vibropiston-state", "version": 1, "scene": {KEY: TEXT, ...}, "stream": "0x1p+0",
//    "piston": [Z, V], "disks": [[x, z, vx, vz], ...]}      (numbers as "%a" strings)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/engine/engine.hpp"

namespace vp {

struct EngineStart {
  SceneParams scene;
  std::vector<DiskState> disks;  // at local time 0
  PistonState piston;
  std::uint64_t stream = 0;
};

// The engine's bodies at now() (every disk moved to the same instant, clocks set to 0).
EngineStart engine_start(const Engine& engine, std::uint64_t stream);
std::string state_file_text(const EngineStart& start);
// Throws InputError naming `source` and what is wrong (format, a key, a number, the count).
EngineStart parse_state_file(const std::string& text, const std::string& source);

}  // namespace vp
