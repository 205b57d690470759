// core/engine/format.hpp: numbers as text; a value with an error to the error's precision.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "core/engine/format.hpp"

using namespace vp;

namespace {

std::string pair_text(double v, double e) {
  const ValueErrorText t = value_error_text(v, e);
  return t.value + " | " + t.error;
}

}  // namespace

TEST_CASE("format_number: significant digits, and 17 round-trips", "[format]") {
  CHECK(format_number(7690.144, 4) == "7690");
  CHECK(format_number(0.1, 3) == "0.1");
  const double x = 0.1 + 0.2;
  CHECK(std::stod(format_number(x)) == x);
}

TEST_CASE("value and error: the value rounded at the error's second significant digit", "[format]") {
  // the examples
  CHECK(pair_text(7690.144, 6.8) == "7690.1 | 6.8");
  CHECK(pair_text(0.0398755, 0.028) == "0.040 | 0.028");
  CHECK(pair_text(2.440468e-05, 0.00096) == "0.00002 | 0.00096");
  // errors above 10: the value rounded to units, tens, ...
  CHECK(pair_text(7690.144, 28.3) == "7690 | 28");
  CHECK(pair_text(7690.144, 283) == "7690 | 280");
  // an error that rounds up to a third digit moves the place: 0.0996 -> 0.10
  CHECK(pair_text(1.23456, 0.0996) == "1.23 | 0.10");
  CHECK(pair_text(1.23456, 0.0994) == "1.235 | 0.099");
  // negative values; a value that rounds to zero has no sign
  CHECK(pair_text(-3.14159, 0.012) == "-3.142 | 0.012");
  CHECK(pair_text(-0.0001, 0.028) == "0.000 | 0.028");
  CHECK(pair_text(0, 0.5) == "0.00 | 0.50");
}

TEST_CASE("value and error: a shared exponent outside 1e-6 .. 1e6", "[format]") {
  CHECK(pair_text(1.23456e8, 3.4e5) == "1.2346e8 | 0.0034e8");
  CHECK(pair_text(2.3e-8, 1.1e-9) == "2.30e-8 | 0.11e-8");
  CHECK(pair_text(-5.0e7, 2.0e6) == "-5.00e7 | 0.20e7");
  // just inside: fixed
  CHECK(pair_text(123456.7, 12) == "123457 | 12");
  CHECK(pair_text(0.000123, 0.000045) == "0.000123 | 0.000045");
  CHECK(pair_text(0.0000123, 0.0000045) == "1.23e-5 | 0.45e-5");  // a seventh decimal: the exponent
  // a value near 1 with a tiny error stays fixed (an exponent of 0 or -1 adds nothing)
  CHECK(pair_text(1.0000034, 0.0000046) == "1.0000034 | 0.0000046");
  CHECK(pair_text(0.50000012, 0.0000000034) == "0.5000001200 | 0.0000000034");
  CHECK(pair_text(0.0500001, 0.0000000034) == "5.00001000e-2 | 0.00000034e-2");
  CHECK(format_value_error(1.23456e8, 3.4e5) == "(1.2346 \u00b1 0.0034)e8");
  CHECK(format_value_error(1.23456e8, 3.4e5, " +- ") == "(1.2346 +- 0.0034)e8");
}

TEST_CASE("value and error: no error, an exact value, no value", "[format]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK(pair_text(7690.144, nan) == "7690 | n/a");
  CHECK(pair_text(7690.144, inf) == "7690 | n/a");
  CHECK(pair_text(7690.144, -1) == "7690 | n/a");
  CHECK(pair_text(1.0, 0) == "1 | 0");
  CHECK(pair_text(nan, 0.1) == "n/a | n/a");
  CHECK(format_value_error(7690.144, 6.8) == "7690.1 \u00b1 6.8");
  CHECK(format_value_error(0.5, nan, " +- ") == "0.5 +- n/a");
}

TEST_CASE("value with statistical and systematic errors: rounded at the total error", "[format]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(format_value_errors(0.0398755, 0.028, 0.010) == "0.040 \u00b1 0.028 (stat) \u00b1 0.010 (sys)");
  CHECK(format_value_errors(-0.66022, 0.0056, 0.03) == "-0.660 \u00b1 0.006 (stat) \u00b1 0.030 (sys)");
  CHECK(format_value_errors(-0.66022, 0.0056, 0) == "-0.6602 \u00b1 0.0056 (stat) \u00b1 0.0000 (sys)");
  CHECK(format_value_errors(-0.66022, 0.0056, nan) == "-0.6602 \u00b1 0.0056 (stat) \u00b1 n/a (sys)");
  CHECK(format_value_errors(1.23456e8, 3.4e5, 1.0e5) == "(1.2346 \u00b1 0.0034 (stat) \u00b1 0.0010 (sys))e8");
  CHECK(format_value_errors(nan, 0.1, 0.1) == "n/a");
}
