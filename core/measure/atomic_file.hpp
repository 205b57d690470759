// Output files written whole or not at all: a temporary file in the same directory, fsync,
// then rename over the final name. A failure (full disk, no permission) throws and leaves
// nothing under the final name.
#pragma once

#include <stdexcept>
#include <string>

namespace vp {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void write_file_atomic(const std::string& path, const std::string& contents);

// Checks early (before a long run) that `dir` exists as a writable directory or can be
// created; throws OutputError naming it. Creates nothing.
void check_output_dir(const std::string& dir);

// Creates the directory (and parents) if missing.
void make_output_dir(const std::string& dir);

}  // namespace vp
