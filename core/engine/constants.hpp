// Mathematical constants, defined once for the whole project.
#pragma once

namespace vp {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace vp
