// The live simulation's readouts as JSON, for the page and `view --readouts-log` (the edges;
// inside C++ they are readouts.hpp's typed values). Every row of the readouts table with its
// value and its error under the row's keys (null where none can be shown yet, e.g. while
// settling), and:
//
//   {"settling", "settling_left", "restart_tau", "profile_tau" (collisions per particle the
//    density profile is averaged over, null while none), "hist_range", "hist_ell": [...],
//    "speed_unit_name", "scene": {every scene key: numbers as numbers, the others as text},
//    "text": {every readout's key: as screens write it (readout_text: to the error's
//    precision, "n/a" where none)}}
#pragma once

#include <nlohmann/json.hpp>

#include "core/measure/live.hpp"

namespace vp {

nlohmann::json live_readouts(const LiveSimulation& live);
// Every scene key with its value, typed as the scene table has it.
nlohmann::json scene_values_json(const SceneParams& scene);

}  // namespace vp
