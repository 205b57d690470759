// How a subcommand fails: one line on stderr and an exit code by kind of error, the same for
// every command (scripts rely on the codes): bad input, unwritable output or an unusable
// checkpoint 2, an engine error 3, a render error 4.
#pragma once

namespace vp::cli {

// Call inside a catch block only. Prints "vibropiston: <kind>: <message>" (after a newline
// if a progress line is showing) and returns the exit code; an exception of another kind is
// rethrown.
int report_failure(bool progress_shown);

// A subcommand this build lacks: "vibropiston: error: this build has no WHAT (REMEDY)", exit 2.
int missing_from_build(const char* what, const char* remedy);

}  // namespace vp::cli
