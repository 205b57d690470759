// The live simulation's readouts as JSON, one definition for every front end: the page reads
// them to fill its table and charts, and `view --layout-file` writes them for its tests. The
// numbers are those of the movie's overlay (null where there is none yet, e.g. while settling).
//
//   {"tau", "z_star", "settling", "settling_left", "L_star", "sigma_star", "ell3", "ell4",
//    "tp_over_tl", "tp_over_tl_error", "L_star_error", "sigma_star_error", "force_balance",
//    "force_balance_error", "teff_over_tp", "teff_over_tp_error", "restart_tau", "profile_tau"
//    (collisions per particle the density profile is averaged over, null while none), "hist_range", "hist_ell": [...],
//    "speed_unit_name", "scene": {every scene key: numbers as numbers, the others as text},
//    "text": {"tau", "z_star", "L_star", "sigma_star", "ell3", "ell4", "tp_over_tl", "force_balance", "teff_over_tp":
//    as screens write them (readout_texts: to the error's precision, "n/a" where none)}}
#pragma once

#include <nlohmann/json.hpp>

#include "core/measure/live.hpp"

namespace vp {

nlohmann::json live_readouts(const LiveSimulation& live);
// Every scene key with its value, typed as the scene table has it.
nlohmann::json scene_values_json(const SceneParams& scene);

}  // namespace vp
