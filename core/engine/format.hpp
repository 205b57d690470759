// The one number formatter: every number the program writes as text (scene values, error
// messages, tables, reports) goes through it, so a value reads the same everywhere.
#pragma once

#include <string>

namespace vp {

// `v` with at most `significant_digits` significant digits, as printf's %g writes it; the
// default of 17 round-trips every double exactly.
std::string format_number(double v, int significant_digits = 17);

// A state hash (Engine::state_hash) as 16 hexadecimal digits, as every output writes it.
std::string state_hash_text(unsigned long long hash);

}  // namespace vp
