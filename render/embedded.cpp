#include "render/embedded.hpp"

#include <stdexcept>

namespace vp::render {

std::string_view embedded(const std::string& name) {
  for (int k = 0; k < kEmbeddedFileCount; ++k)
    if (name == kEmbeddedFiles[k].name) return kEmbeddedFiles[k].contents;
  throw std::runtime_error("no embedded file '" + name + "'");
}

}  // namespace vp::render
