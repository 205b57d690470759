// The readouts of the live front ends, one table for all of them (issue 38): the page's table,
// the viewer's and the movie's overlay, the lessons' watched values, `--readouts-log` and
// Python read each readout's key, labels, unit, error and computation from here. Adding a
// readout is one row and the function that computes it from a snapshot.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/measure/frame.hpp"

namespace vp {

// A readout's value and its standard error; NaN where none can be estimated yet (no time
// measured, no spread, no layer sample, or settling after a change): screens print "n/a",
// JSON null.
struct ReadoutValue {
  double value = std::numeric_limits<double>::quiet_NaN();
  double error = std::numeric_limits<double>::quiet_NaN();
};

enum class ReadoutShown {
  always,     // also while settling (the piston's state)
  measuring,  // statistics: none from the transient after a change
};

enum class ReadoutText {
  count,     // a count of collisions, to a tenth
  estimate,  // to its error's precision, or four significant digits without one
};

struct ReadoutRow {
  const char* key;          // in JSON (live readouts, --readouts-log) and a lesson's "watch"
  const char* label;        // as the page and the lessons show it (UTF-8)
  const char* ascii_label;  // as the overlay shows it (its font is ASCII)
  const char* unit;         // its unit, "" for a pure number
  const char* error_key;    // its error's key in JSON, "" where it has none
  const char* how;          // how it is computed, one line (docs/USAGE.md's table)
  ReadoutShown shown;
  ReadoutText text;
  int overlay_line;  // the overlay's line it goes on (1, 2, ...), 0 for none
  bool live_only;    // the live simulation's own estimate (a movie's snapshot has none)
  bool watchable;    // a lesson step may watch it
  ReadoutValue (*compute)(const Snapshot&);
};

const std::vector<ReadoutRow>& readout_table();
// The row of `key`, or nullptr.
const ReadoutRow* find_readout(const std::string& key);
// Every row's key, comma-separated (for errors), of the watchable rows only if asked.
std::string readout_keys(bool watchable_only);

// Every readout of a snapshot, in the table's order; NaN for a statistic while settling.
std::vector<ReadoutValue> readouts_of(const Snapshot& snapshot);
// One readout as a screen writes it (format.hpp's rule): a count to a tenth, an estimate to
// its error's precision ("0.84 +- 0.12" with `separator` " +- ") or to four significant digits
// without one, "n/a" where nothing can be estimated.
std::string readout_text(const ReadoutRow& row, const ReadoutValue& v, const char* separator);
// A number as a screen shows it: printf `format`, or "n/a" where it is NaN.
std::string number_text(double value, const char* format);

// The readouts as CSV: each row's key (the first is `tau`) and, where it has one, its error's
// key (the page's "Download data" has the same columns, from the manifest); a row per
// snapshot, full precision, an unknown number empty.
std::string readouts_csv_header();
std::string readouts_csv_row(const Snapshot& snapshot);

// The table in markdown, for docs/USAGE.md (a test compares the two).
std::string readouts_markdown();

}  // namespace vp
