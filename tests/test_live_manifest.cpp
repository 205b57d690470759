// The page's manifest: every table the page builds its controls from, made in one place.
#include <catch2/catch.hpp>

#include "core/measure/lessons.hpp"
#include "core/measure/live_controls.hpp"
#include "core/measure/live_manifest.hpp"
#include "core/measure/readouts.hpp"

using namespace vp;

TEST_CASE("the page's copy of the tables", "[live]") {
  const nlohmann::json j = live_manifest({"auto", "column"});
  CHECK(j["presets"].size() == live_presets().size());
  CHECK(j["sliders"].size() == live_sliders().size());
  CHECK(j["pace"]["max"] == kLivePace.max);
  for (const auto& s : j["sliders"])
    if (s["key"] == "v_wall") CHECK(s["walls"] == nlohmann::json::array({"sawtooth"}));
  for (const auto& a : j["actions"]) CHECK(a["command"] != "quit");  // (the browser closes a page)
  CHECK(j["actions"].size() == live_actions().size() - 2);
  CHECK(j["readouts"].size() == readout_table().size());
  CHECK(j["readouts"][0]["key"] == "tau");
  CHECK(j["readouts"][0]["shown"] == "always");
  CHECK(j["lessons"].size() == lessons().size());
  CHECK(j["views"] == nlohmann::json::array({"auto", "column"}));
}

TEST_CASE("the page's buttons come from the actions table, each with its place and id", "[live]") {
  const nlohmann::json j = live_manifest({});
  int buttons = 0;
  for (const auto& a : j["actions"]) {
    const std::string place = a["place"];
    if (place.empty()) continue;
    ++buttons;
    INFO(a["command"]);
    CHECK((place == "run" || place == "media" || place == "lesson"));
    CHECK_FALSE(a["button"].get<std::string>().empty());
    CHECK_FALSE(a["id"].get<std::string>().empty());
  }
  CHECK(buttons == 8);  // pause, step, reset, reseed, screenshot, record, back, next
}
