// libFuzzer target: sweep plans (parsed, then every profile expanded into scenes).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/research/plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vp::Plan plan = vp::parse_plan(text, "fuzz.toml");
    std::size_t points = 0;
    for (const auto& [name, keys] : plan.profiles) points += vp::expand_plan(plan, name).size();
    (void)points;
  } catch (const vp::InputError&) {
  }
  return 0;
}
