// The message of the InputError a call throws, for tests of one-line errors ("" if none).
#pragma once

#include <functional>
#include <string>

#include "core/engine/scene.hpp"

namespace vp::test {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vp::test
