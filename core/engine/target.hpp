// The syntax of the scene key `target`: the precision a run is asked for, as comma-separated
// KEY=ERROR items ("piston.ell3=0.02, scaled.L_star=0.1%"). How a run meets it is
// core/measure/target_rule.hpp.
#pragma once

#include <string>
#include <vector>

namespace vp {

struct Target {
  std::string key;   // an estimate's path in summary.json, e.g. "piston.ell3"
  double error = 0;  // the requested standard error (a fraction of |value| when relative)
  bool relative = false;
  double as_given = 0;       // the number as written (a percentage when relative)
  std::string text() const;  // "piston.ell3=0.02" or "scaled.L_star=0.1%"
};

// Comma-separated KEY=ERROR items, ERROR a positive finite number or a percentage ("0.1%",
// below 100%). Throws InputError naming key 'target', the item and the rule; "" is none.
std::vector<Target> parse_targets(const std::string& text);
// The items joined back by ", " (canonical text).
std::string targets_text(const std::vector<Target>& targets);

}  // namespace vp
