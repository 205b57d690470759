// Files compiled into the program at build time (shaders/, assets/colormaps/): see
// cmake/embed_files.cmake.
#pragma once

#include <string>
#include <string_view>

namespace vp::render {

struct EmbeddedFile {
  const char* name;
  std::string_view contents;
};

extern const EmbeddedFile kEmbeddedFiles[];
extern const int kEmbeddedFileCount;

// The contents of an embedded file by name; throws std::runtime_error if there is none.
std::string_view embedded(const std::string& name);

}  // namespace vp::render
