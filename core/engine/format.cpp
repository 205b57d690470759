#include "core/engine/format.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <vector>

namespace vp {

std::string format_number(double v, int significant_digits) {
  std::ostringstream os;
  os << std::setprecision(significant_digits) << v;
  return os.str();
}

std::string shortest_number(double v) {
  for (int digits = 6; digits < 17; ++digits) {  // (%g's 6 digits write 70 as 70, not 7e+01)
    const std::string text = format_number(v, digits);
    if (std::strtod(text.c_str(), nullptr) == v) return text;
  }
  return format_number(v);
}

namespace {

// `v` rounded to a multiple of 10^place and written with max(0, -place) decimals; a value
// that rounds to zero loses its sign ("0.000", not "-0.000").
std::string fixed_at(double v, int place) {
  const double unit = std::pow(10.0, place);
  double rounded = std::round(v / unit) * unit;
  if (rounded == 0) rounded = 0;  // -0 -> 0
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", place < 0 ? -place : 0, rounded);
  return buf;
}

// Fixed notation reads well from 1e-6 to 1e6; outside, a shared exponent.
constexpr int kFixedSmallest = -6, kFixedLargest = 6;

// `value` and `errors` rounded where `scale_error`'s second significant digit falls (finite,
// positive), with a shared exponent outside fixed notation's range.
std::vector<std::string> rounded_texts(double value, const std::vector<double>& errors, double scale_error) {
  // the decimal place of the error's second significant digit, after rounding (0.0996 -> 0.10)
  int place = static_cast<int>(std::floor(std::log10(scale_error))) - 1;
  if (std::round(scale_error / std::pow(10.0, place)) >= 100) ++place;
  double largest = std::fabs(value);
  for (double e : errors) largest = std::max(largest, e);
  const int magnitude = static_cast<int>(std::floor(std::log10(largest)));
  // (A value near 1 with a tiny error stays fixed: an exponent of 0 or -1 would only add noise.)
  const bool fixed = magnitude < kFixedLargest && (place >= kFixedSmallest || magnitude >= -1);
  const double scale = fixed ? 1 : std::pow(10.0, magnitude);
  const int at = fixed ? place : place - magnitude;
  const std::string exponent = fixed ? "" : "e" + std::to_string(magnitude);
  std::vector<std::string> out{fixed_at(value / scale, at) + exponent};
  for (double e : errors) out.push_back(fixed_at(e / scale, at) + exponent);
  return out;
}

// The value and errors joined by `separator`, error k followed by suffixes[k]:
// "a ± b" or, with a shared exponent, "(a ± b)e8" from "ae8" and "be8".
std::string joined(const std::vector<std::string>& texts, const char* separator,
                   const std::vector<std::string>& suffixes) {
  const std::size_t e = texts[0].find('e');
  const std::string exponent = e == std::string::npos ? "" : texts[0].substr(e);
  const auto mantissa = [&](const std::string& t) { return exponent.empty() ? t : t.substr(0, t.find('e')); };
  std::string s = mantissa(texts[0]);
  for (std::size_t k = 1; k < texts.size(); ++k) s += separator + mantissa(texts[k]) + suffixes[k - 1];
  return exponent.empty() ? s : "(" + s + ")" + exponent;
}

bool usable_error(double e) {
  return std::isfinite(e) && e > 0;
}

}  // namespace

ValueErrorText value_error_text(double value, double error) {
  if (!std::isfinite(value)) return {std::isnan(value) ? "n/a" : format_number(value), "n/a"};
  if (!(std::isfinite(error) && error >= 0)) return {format_number(value, 4), "n/a"};
  if (error == 0) return {format_number(value, 4), "0"};
  const std::vector<std::string> t = rounded_texts(value, {error}, error);
  return {t[0], t[1]};
}

std::string format_value_error(double value, double error, const char* separator) {
  const ValueErrorText t = value_error_text(value, error);
  if (t.error.find('e') == std::string::npos) return t.value + separator + t.error;  // (and "n/a")
  return joined({t.value, t.error}, separator, {""});
}

std::string format_value_errors(double value, double statistical, double systematic) {
  if (!std::isfinite(value)) return "n/a";
  const char* pm = " \u00b1 ";
  if (!usable_error(statistical) || !std::isfinite(systematic) || systematic < 0)
    return format_value_error(value, statistical) + " (stat)" + pm + "n/a (sys)";
  const std::vector<std::string> t =
      rounded_texts(value, {statistical, systematic}, std::hypot(statistical, systematic));
  return joined(t, pm, {" (stat)", " (sys)"});
}

std::string state_hash_text(unsigned long long hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", hash);
  return buf;
}

}  // namespace vp
