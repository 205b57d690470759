#include "core/measure/state_file.hpp"

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

namespace vp {

namespace {

constexpr int kStateFileVersion = 1;

std::string hex(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", v);
  return text;
}

double number(const nlohmann::json& j, const std::string& source, const std::string& what) {
  if (!j.is_string()) throw InputError(source + ": " + what + " is not a number written as text");
  const std::string& text = j.get_ref<const std::string&>();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw InputError(source + ": " + what + " = '" + text + "' is not a number");
  return v;
}

}  // namespace

EngineStart engine_start(const Engine& engine, std::uint64_t stream) {
  EngineStart start;
  start.scene = engine.scene();
  start.stream = stream;
  const double now = engine.now();
  start.disks.resize(static_cast<std::size_t>(engine.disks()));
  for (int i = 0; i < engine.disks(); ++i) {
    DiskState& d = start.disks[static_cast<std::size_t>(i)];
    engine.disk_at(i, now, d.x, d.z, d.vx, d.vz);
    d.t = 0;
  }
  start.piston = {engine.piston_height_at(now), engine.piston_velocity_at(now), 0};
  return start;
}

std::string state_file_text(const EngineStart& start) {
  nlohmann::json j;
  j["format"] = "vibropiston-state";
  j["version"] = kStateFileVersion;
  nlohmann::json scene = nlohmann::json::object();
  for (const auto& [key, value] : scene_as_text(start.scene)) scene[key] = value;
  j["scene"] = scene;
  j["stream"] = std::to_string(start.stream);
  j["piston"] = {hex(start.piston.z), hex(start.piston.v)};
  nlohmann::json disks = nlohmann::json::array();
  for (const DiskState& d : start.disks) disks.push_back({hex(d.x), hex(d.z), hex(d.vx), hex(d.vz)});
  j["disks"] = disks;
  return j.dump() + "\n";
}

EngineStart parse_state_file(const std::string& text, const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(source + ": not a JSON object");
  if (j.value("format", "") != "vibropiston-state")
    throw InputError(source + ": 'format' is not \"vibropiston-state\"");
  if (!j.contains("version") || j["version"] != kStateFileVersion)
    throw InputError(source + ": 'version' is not " + std::to_string(kStateFileVersion));
  EngineStart start;
  if (!j.contains("scene") || !j["scene"].is_object()) throw InputError(source + ": 'scene' is not an object");
  for (const auto& [key, value] : j["scene"].items()) {
    if (!value.is_string()) throw InputError(source + ": scene key '" + key + "' is not text");
    set_scene_key(start.scene, key, value.get<std::string>());
  }
  validate_scene(start.scene);
  const std::string stream = j.value("stream", "");
  char* end = nullptr;
  start.stream = std::strtoull(stream.c_str(), &end, 10);
  if (stream.empty() || *end != '\0') throw InputError(source + ": 'stream' is not a whole number");
  const nlohmann::json& piston = j.value("piston", nlohmann::json());
  if (!piston.is_array() || piston.size() != 2) throw InputError(source + ": 'piston' is not [Z, V]");
  start.piston = {number(piston[0], source, "piston Z"), number(piston[1], source, "piston V"), 0};
  const nlohmann::json& disks = j.value("disks", nlohmann::json());
  if (!disks.is_array() || disks.size() != static_cast<std::size_t>(start.scene.n))
    throw InputError(source + ": 'disks' is not a list of n = " + std::to_string(start.scene.n) + " disks");
  for (std::size_t i = 0; i < disks.size(); ++i) {
    const nlohmann::json& d = disks[i];
    const std::string what = "disk " + std::to_string(i);
    if (!d.is_array() || d.size() != 4) throw InputError(source + ": " + what + " is not [x, z, vx, vz]");
    start.disks.push_back({number(d[0], source, what + " x"), number(d[1], source, what + " z"),
                           number(d[2], source, what + " vx"), number(d[3], source, what + " vz"), 0});
  }
  return start;
}

}  // namespace vp
