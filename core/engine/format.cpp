#include "core/engine/format.hpp"

#include <cstdio>
#include <iomanip>
#include <sstream>

namespace vp {

std::string format_number(double v, int significant_digits) {
  std::ostringstream os;
  os << std::setprecision(significant_digits) << v;
  return os.str();
}

std::string state_hash_text(unsigned long long hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", hash);
  return buf;
}

}  // namespace vp
