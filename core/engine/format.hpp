// The one number formatter: every number the program writes as text (scene values, error
// messages, tables, reports, readouts) goes through it, so a value reads the same everywhere;
// a value with an error is written to the error's precision. (JSON and CSV keep full
// precision: format_number's default.)
#pragma once

#include <string>

namespace vp {

// `v` with at most `significant_digits` significant digits, as printf's %g writes it; the
// default of 17 round-trips every double exactly.
std::string format_number(double v, int significant_digits = 17);
// The shortest text (at least 6 significant digits' worth) that reads back as `v`: 0.95, where
// format_number keeps all 17 digits.
std::string shortest_number(double v);

// A value and its standard error as text, the value rounded where its error's second
// significant digit falls: "7690.1" and "6.8", "0.040" and "0.028", "0.00002" and "0.00096".
// Very large or very small numbers share one exponent: "1.2346e8" and "0.0034e8". Without an
// error (NaN, infinite or negative) the value has four significant digits and the error is
// "n/a"; an exact value (error 0) keeps four digits and the error reads "0"; a NaN value
// reads "n/a".
struct ValueErrorText {
  std::string value, error;
};
ValueErrorText value_error_text(double value, double error);
// The same as one string: "7690.1 ± 6.8", "(1.2346 ± 0.0034)e8", "7690 ± n/a" (with
// `separator` in place of " ± ").
std::string format_value_error(double value, double error, const char* separator = " \u00b1 ");

// A value with a statistical and a systematic error, all three rounded where the total
// error's second significant digit falls: "0.040 ± 0.028 (stat) ± 0.010 (sys)",
// "(1.2346 ± 0.0034 (stat) ± 0.0010 (sys))e8"; "± n/a (sys)" where the systematic error
// cannot be estimated.
std::string format_value_errors(double value, double statistical, double systematic);

// A state hash (Engine::state_hash) as 16 hexadecimal digits, as every output writes it.
std::string state_hash_text(unsigned long long hash);

}  // namespace vp
