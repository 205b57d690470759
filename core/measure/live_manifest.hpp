// Everything the page builds its controls from, as one JSON manifest made in one place: the
// controls' tables (live_controls.hpp), the readouts' table (readouts.hpp) and the lessons
// (lessons.hpp), with the views the renderer offers (which core/ does not know). JSON is the
// page's edge; the C++ front ends read the tables themselves.
//
//   {"presets": [{name, description}], "sliders": [{key, label, min, max, log, walls}],
//    "scene_keys": [{name, allowed, meaning}] (the scene table's keys but paths), "pace": {min,
//    max, initial, step}, "actions": [{key, label, command, help, typed, button, button_on,
//    place, id}] (the page's actions: not the desktop's own), "readouts": [{key, label, unit,
//    error_key, shown ("always" or "measuring"), live_only, watchable}], "lessons":
//    lessons_json(), "views": [names]}
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vp {

nlohmann::json live_manifest(const std::vector<std::string>& views);

}  // namespace vp
