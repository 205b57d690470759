#include "core/measure/lessons.hpp"

#include <cmath>

#include "core/engine/format.hpp"
#include "core/measure/live_controls.hpp"
#include "core/measure/live_readouts.hpp"
#include "core/measure/run_output.hpp"

namespace vp {

namespace detail {
const std::vector<std::pair<const char*, const char*>>& lesson_files();  // (generated: lessons_data.cpp)
}  // namespace detail

namespace {

// A claim holds within this many errors (and differs beyond it).
constexpr double kLessonSE = 3;
// A step whose readout has no error yet waits for one, up to this many times its length.
constexpr double kWaitForError = 10;

const LessonReadout* find_readout(const std::string& key) {
  for (const LessonReadout& r : lesson_readouts())
    if (key == r.key) return &r;
  return nullptr;
}

std::string readout_keys() {
  std::string keys;
  for (const LessonReadout& r : lesson_readouts()) keys += (keys.empty() ? "" : ", ") + std::string(r.key);
  return keys;
}

bool needs_error(const LessonStep& s) {
  return s.expect.kind != LessonExpect::Kind::none || s.referenced;
}

LessonExpect parse_expect(const nlohmann::json& j, int steps_before, const std::string& where) {
  LessonExpect e;
  if (!j.is_object() || j.size() != 1)
    throw InputError(where +
                     "'expect' must be one of {\"value\": X}, {\"differs_from\": X}, {\"below_step\": K}, "
                     "{\"above_step\": K}");
  const std::string key = j.begin().key();
  const nlohmann::json& value = j.begin().value();
  if (!value.is_number()) throw InputError(where + "'expect." + key + "' must be a number");
  if (key == "value" || key == "differs_from") {
    e.kind = key == "value" ? LessonExpect::Kind::value : LessonExpect::Kind::differs_from;
    e.value = value.get<double>();
  } else if (key == "below_step" || key == "above_step") {
    e.kind = key == "below_step" ? LessonExpect::Kind::below_step : LessonExpect::Kind::above_step;
    const double k = value.get<double>();
    if (!(k >= 1 && k <= steps_before && k == std::floor(k)))
      throw InputError(where + "'expect." + key + "' = " + format_number(k) + " must name an earlier step (1 to " +
                       std::to_string(steps_before) + ")");
    e.step = static_cast<int>(k) - 1;
  } else {
    throw InputError(where + "'expect." + key + "' is unknown (allowed: value, differs_from, below_step, above_step)");
  }
  return e;
}

std::string text_field(const nlohmann::json& j, const char* key, const std::string& where, bool required) {
  if (!j.contains(key)) {
    if (required) throw InputError(where + "'" + key + "' is missing");
    return "";
  }
  if (!j[key].is_string() || (required && j[key].get<std::string>().empty()))
    throw InputError(where + "'" + key + "' must be a non-empty text");
  return j[key].get<std::string>();
}

LessonStep parse_step(const nlohmann::json& j, int index, const std::string& source) {
  const std::string where = "lesson '" + source + "': step " + std::to_string(index + 1) + ": ";
  if (!j.is_object()) throw InputError(where + "must be an object");
  static const char* const kKeys[] = {"text", "preset", "set", "run", "speed", "watch", "question", "answer", "expect"};
  for (const auto& item : j.items()) {
    bool known = false;
    for (const char* k : kKeys) known = known || item.key() == k;
    if (!known)
      throw InputError(where + "key '" + item.key() +
                       "' is unknown (allowed: text, preset, set, run, speed, watch, question, answer, expect)");
  }
  LessonStep s;
  s.text = text_field(j, "text", where, true);
  s.question = text_field(j, "question", where, true);
  s.answer = text_field(j, "answer", where, true);
  s.watch = text_field(j, "watch", where, true);
  if (!find_readout(s.watch))
    throw InputError(where + "'watch' = '" + s.watch + "' is not a readout (allowed: " + readout_keys() + ")");
  s.preset = text_field(j, "preset", where, false);
  if (!s.preset.empty()) live_preset_description(s.preset);  // (InputError naming the presets)
  if (j.contains("set")) {
    if (!j["set"].is_object()) throw InputError(where + "'set' must be an object of slider keys and values");
    for (const auto& [key, value] : j["set"].items()) {
      const LiveSlider* slider = find_live_slider(key);
      if (!slider) throw InputError(where + "'set." + key + "' is not a live slider");
      if (!value.is_number() || !(value.get<double>() >= slider->min && value.get<double>() <= slider->max))
        throw InputError(where + "'set." + key + "' must be a number from " + format_number(slider->min) + " to " +
                         format_number(slider->max));
      s.set.emplace_back(key, value.get<double>());
    }
  }
  if (!j.contains("run") || !j["run"].is_number() || !(j["run"].get<double>() > 0 && j["run"].get<double>() <= 1e6))
    throw InputError(where + "'run' must be a number of collisions per particle, above 0 and at most 1e6");
  s.run = j["run"].get<double>();
  if (j.contains("speed")) {
    const double v = j["speed"].is_number() ? j["speed"].get<double>() : std::nan("");
    if (!(v >= kLivePace.min && v <= kLivePace.max))
      throw InputError(where + "'speed' must be a pace from " + format_number(kLivePace.min) + " to " +
                       format_number(kLivePace.max) + " collisions per particle per second");
    s.speed = v;
  }
  if (j.contains("expect")) s.expect = parse_expect(j["expect"], index, where);
  return s;
}

// The watched readout's value and error in a readouts JSON (NaN where null).
std::pair<double, double> readout_value(const nlohmann::json& readouts, const LessonReadout& r) {
  const auto number = [&](const char* key) {
    return *key && readouts.contains(key) && readouts[key].is_number() ? readouts[key].get<double>() : std::nan("");
  };
  return {number(r.key), number(r.error_key)};
}

}  // namespace

Lesson parse_lesson(const std::string& json_text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("lesson '" + source + "': not JSON (" + e.what() + ")");
  }
  const std::string where = "lesson '" + source + "': ";
  if (!j.is_object()) throw InputError(where + "must be an object with title, summary and steps");
  Lesson l;
  l.name = source;
  l.title = text_field(j, "title", where, true);
  l.summary = text_field(j, "summary", where, true);
  if (!j.contains("steps") || !j["steps"].is_array() || j["steps"].empty())
    throw InputError(where + "'steps' must be a list of at least one step");
  for (std::size_t k = 0; k < j["steps"].size(); ++k)
    l.steps.push_back(parse_step(j["steps"][k], static_cast<int>(k), source));
  for (std::size_t k = 0; k < l.steps.size(); ++k) {
    const LessonStep& s = l.steps[k];
    if (s.expect.kind == LessonExpect::Kind::below_step || s.expect.kind == LessonExpect::Kind::above_step)
      l.steps[s.expect.step].referenced = true;
    // T_eff's error needs the previous mass's L and sigma_Z with theirs (LiveSimulation keeps
    // a segment's errors as they were when its mass was changed)
    if (k > 0 && s.watch == "teff_over_tp" && s.expect.kind != LessonExpect::Kind::none)
      l.steps[k - 1].referenced = true;
  }
  if (l.steps.front().preset.empty())
    throw InputError(where + "step 1: 'preset' is missing (a lesson starts from a preset)");
  return l;
}

const std::vector<Lesson>& lessons() {
  static const std::vector<Lesson> all = [] {
    std::vector<Lesson> out;
    for (const auto& [name, text] : detail::lesson_files()) out.push_back(parse_lesson(text, name));
    return out;
  }();
  return all;
}

const std::vector<LessonReadout>& lesson_readouts() {
  static const std::vector<LessonReadout> readouts = {
      {"force_balance", "wall force / weight", "force_balance_error"},
      {"L_star", "L*", "L_star_error"},
      {"sigma_star", "σ*_Z", "sigma_star_error"},
      {"z_star", "Z*", ""},
      {"ell3", "⟨ℓ³⟩", ""},
      {"ell4", "⟨ℓ⁴⟩", ""},
      {"tp_over_tl", "T_P/T_L", "tp_over_tl_error"},
      {"teff_over_tp", "T_eff/T_P", "teff_over_tp_error"},
  };
  return readouts;
}

nlohmann::json lessons_json() {
  nlohmann::json all = nlohmann::json::array();
  for (const Lesson& l : lessons()) {
    nlohmann::json steps = nlohmann::json::array();
    for (const LessonStep& s : l.steps)
      steps.push_back({{"text", s.text},
                       {"preset", s.preset},
                       {"question", s.question},
                       {"watch", s.watch},
                       {"watch_label", find_readout(s.watch)->label},
                       {"run", s.run},
                       {"speed", s.speed > 0 ? nlohmann::json(s.speed) : nlohmann::json()}});
    all.push_back({{"name", l.name}, {"title", l.title}, {"summary", l.summary}, {"steps", steps}});
  }
  return all;
}

// ---- the player -------------------------------------------------------------------------

void LessonPlayer::start(LiveSimulation& live, int lesson, int step) {
  const auto& all = lessons();
  if (lesson < 0 || lesson >= static_cast<int>(all.size()))
    throw InputError("lesson " + std::to_string(lesson + 1) + " does not exist (allowed: 1 to " +
                     std::to_string(all.size()) + ")");
  const int steps = static_cast<int>(all[lesson].steps.size());
  if (step < 0 || step >= steps)
    throw InputError("lesson " + std::to_string(lesson + 1) + " has no step " + std::to_string(step + 1) +
                     " (allowed: 1 to " + std::to_string(steps) + ")");
  lesson_ = lesson;
  remembered_.assign(all[lesson].steps.size(), nlohmann::json());
  // the scene of every step up to this one: from the last preset on, the changes in order
  int from = step;
  while (from > 0 && all[lesson].steps[from].preset.empty()) --from;
  for (int k = from; k <= step; ++k) apply(live, k);
}

void LessonPlayer::next(LiveSimulation& live) {
  if (active() && step_ + 1 < static_cast<int>(lessons()[lesson_].steps.size())) apply(live, step_ + 1);
}

void LessonPlayer::back(LiveSimulation& live) {
  if (active() && step_ > 0) apply(live, step_ - 1);
}

const LessonStep& LessonPlayer::current() const {
  return lessons().at(lesson_).steps.at(step_);
}

void LessonPlayer::apply(LiveSimulation& live, int step) {
  const LessonStep& s = lessons()[lesson_].steps[step];
  if (!s.preset.empty()) live.apply(live_preset(s.preset, live.scene()));
  for (const auto& [key, value] : s.set) live.set(key, value);
  step_ = step;
  step_start_tau_ = live.tau();
}

double LessonPlayer::measured(const LiveSimulation& live) const {
  if (!active() || live.settling()) return 0;
  return live.tau() - std::max(step_start_tau_, live.restart_tau());
}

bool LessonPlayer::done(const LiveSimulation& live) const {
  return active() && done(live, live_readouts(live));
}

bool LessonPlayer::done(const LiveSimulation& live, const nlohmann::json& readouts) const {
  const LessonStep& s = current();
  const double m = measured(live);
  if (m < s.run) return false;
  if (!needs_error(s) || m >= kWaitForError * s.run) return true;
  return std::isfinite(readout_value(readouts, *find_readout(s.watch)).second);
}

nlohmann::json LessonPlayer::status(const LiveSimulation& live) {
  if (!active()) return nullptr;
  const Lesson& l = lessons()[lesson_];
  const LessonStep& s = current();
  const LessonReadout& watched = *find_readout(s.watch);
  const nlohmann::json readouts = live_readouts(live);
  const bool is_done = done(live, readouts);
  if (is_done) remembered_[step_] = readouts;
  const double m = measured(live);
  nlohmann::json j{{"lesson", lesson_ + 1}, {"lessons", lessons().size()},
                   {"name", l.name},        {"title", l.title},
                   {"step", step_ + 1},     {"steps", l.steps.size()},
                   {"text", s.text},        {"question", s.question},
                   {"watch", s.watch},      {"watch_label", watched.label},
                   {"run", s.run},          {"speed", s.speed > 0 ? nlohmann::json(s.speed) : nlohmann::json()},
                   {"measured", m},         {"progress", std::min(1.0, m / s.run)},
                   {"done", is_done},       {"answer", is_done ? nlohmann::json(s.answer) : nlohmann::json()}};

  // the claim, checked on the readout and its error
  const auto [value, error] = readout_value(readouts, watched);
  nlohmann::json check{{"value", finite_or_null(value)}, {"error", finite_or_null(error)}};
  double reference = s.expect.value, reference_error = 0;
  std::string claim;
  bool beyond = false;  // the claim is that the value lies beyond 3 errors of the reference
  switch (s.expect.kind) {
    case LessonExpect::Kind::none:
      break;
    case LessonExpect::Kind::value:
      claim = "within " + format_number(kLessonSE) + " errors of " + format_number(reference);
      break;
    case LessonExpect::Kind::differs_from:
      claim = "more than " + format_number(kLessonSE) + " errors from " + format_number(reference);
      beyond = true;
      break;
    case LessonExpect::Kind::below_step:
    case LessonExpect::Kind::above_step: {
      const bool below = s.expect.kind == LessonExpect::Kind::below_step;
      const auto [v, e] = remembered_[s.expect.step].is_null() ? std::pair<double, double>{std::nan(""), std::nan("")}
                                                               : readout_value(remembered_[s.expect.step], watched);
      reference = v, reference_error = e;
      claim = std::string(below ? "below" : "above") + " step " + std::to_string(s.expect.step + 1) +
              "'s value by more than " + format_number(kLessonSE) + " combined errors";
      beyond = true;
      break;
    }
  }
  if (s.expect.kind != LessonExpect::Kind::none) {
    const double combined = std::hypot(error, reference_error);
    const double deviation = (value - reference) / combined;  // NaN without errors
    nlohmann::json holds = nullptr;
    if (std::isfinite(deviation)) {
      if (s.expect.kind == LessonExpect::Kind::below_step)
        holds = deviation < -kLessonSE;
      else if (s.expect.kind == LessonExpect::Kind::above_step)
        holds = deviation > kLessonSE;
      else
        holds = beyond ? std::fabs(deviation) > kLessonSE : std::fabs(deviation) <= kLessonSE;
    }
    check["claim"] = claim;
    check["reference"] = finite_or_null(reference);
    check["reference_error"] = finite_or_null(reference_error);
    check["deviation"] = finite_or_null(deviation);
    check["holds"] = holds;
  }
  j["check"] = check;
  return j;
}

}  // namespace vp
