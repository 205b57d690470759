#include "core/engine/format.hpp"

#include <iomanip>
#include <sstream>

namespace vp {

std::string format_number(double v, int significant_digits) {
  std::ostringstream os;
  os << std::setprecision(significant_digits) << v;
  return os.str();
}

}  // namespace vp
