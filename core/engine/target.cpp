#include "core/engine/target.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/engine/format.hpp"
#include "core/engine/scene.hpp"

namespace vp {

namespace {

std::string trimmed(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

[[noreturn]] void bad_item(const std::string& item, const std::string& why) {
  throw InputError("key 'target': '" + item + "' " + why +
                   "; allowed: KEY=ERROR items separated by commas, ERROR > 0 or a percentage below 100% (e.g. "
                   "piston.ell3=0.02, scaled.L_star=0.1%)");
}

Target parse_item(const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos) bad_item(item, "has no '='");
  Target t;
  t.key = trimmed(item.substr(0, eq));
  std::string number = trimmed(item.substr(eq + 1));
  if (t.key.empty()) bad_item(item, "names no estimate");
  if (!number.empty() && number.back() == '%') {
    t.relative = true;
    number = trimmed(number.substr(0, number.size() - 1));
  }
  const char* begin = number.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v) || !(v > 0))
    bad_item(item, "has no positive finite error");
  if (t.relative && !(v < 100)) bad_item(item, "asks for a relative error of 100% or more");
  t.as_given = v;
  t.error = t.relative ? v / 100 : v;
  return t;
}

}  // namespace

std::string Target::text() const {
  return key + "=" + shortest_number(as_given) + (relative ? "%" : "");
}

std::vector<Target> parse_targets(const std::string& text) {
  std::vector<Target> targets;
  if (trimmed(text).empty()) return targets;
  std::size_t begin = 0;
  for (;;) {
    const auto comma = text.find(',', begin);
    const std::string item =
        trimmed(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (item.empty()) bad_item(text, "has an empty item");
    Target t = parse_item(item);
    for (const auto& other : targets)
      if (other.key == t.key) bad_item(item, "names '" + t.key + "' twice");
    targets.push_back(t);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return targets;
}

std::string targets_text(const std::vector<Target>& targets) {
  std::string text;
  for (const auto& t : targets) text += (text.empty() ? "" : ", ") + t.text();
  return text;
}

}  // namespace vp
