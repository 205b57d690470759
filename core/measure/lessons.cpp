#include "core/measure/lessons.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/engine/format.hpp"
#include "core/measure/live_controls.hpp"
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
  const ReadoutRow* watched = find_readout(s.watch);
  if (!watched || !watched->watchable)
    throw InputError(where + "'watch' = '" + s.watch + "' is not a readout (allowed: " + readout_keys(true) + ")");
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

// The readout `key`'s place in the table (and so in readouts_of's values).
std::size_t readout_index(const std::string& key) {
  return static_cast<std::size_t>(find_readout(key) - readout_table().data());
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

Lesson load_lesson_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("lesson '" + path + "': cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_lesson(text.str(), std::filesystem::path(path).stem().string());
}

const std::vector<Lesson>& lessons() {
  static const std::vector<Lesson> all = [] {
    std::vector<Lesson> out;
    for (const auto& [name, text] : detail::lesson_files()) out.push_back(parse_lesson(text, name));
    return out;
  }();
  return all;
}

std::string lesson_reference_markdown() {
  std::string md =
      "Readouts a step may `watch`:\n\n| key | shown as | has an error (claims need one) |\n|---|---|---|\n";
  for (const ReadoutRow& r : readout_table())
    if (r.watchable)
      md += "| `" + std::string(r.key) + "` | " + r.label + " | " + (*r.error_key ? "yes" : "no") + " |\n";
  md += "\nPresets a step may start from (`preset`):\n\n| preset | what it shows |\n|---|---|\n";
  for (const LivePreset& p : live_presets()) md += "| `" + std::string(p.name) + "` | " + p.description + " |\n";
  md += "\nSliders a step may change (`set`):\n\n| key | label | from | to |\n|---|---|---|---|\n";
  for (const LiveSlider& sl : live_sliders())
    md += "| `" + std::string(sl.key) + "` | " + sl.label + " | " + format_number(sl.min) + " | " +
          format_number(sl.max) + " |\n";
  return md;
}

nlohmann::json lesson_json(const Lesson& l) {
  nlohmann::json steps = nlohmann::json::array();
  for (const LessonStep& s : l.steps) {
    nlohmann::json set = nlohmann::json::array();  // [[key, value], ...] in order
    for (const auto& [key, value] : s.set) set.push_back({key, value});
    steps.push_back({{"text", s.text},
                     {"preset", s.preset},
                     {"set", set},
                     {"question", s.question},
                     {"answer", s.answer},
                     {"watch", s.watch},
                     {"watch_label", find_readout(s.watch)->label},
                     {"run", s.run},
                     {"speed", s.speed > 0 ? nlohmann::json(s.speed) : nlohmann::json()}});
  }
  return {{"name", l.name}, {"title", l.title}, {"summary", l.summary}, {"steps", steps}};
}

nlohmann::json lessons_json() {
  nlohmann::json all = nlohmann::json::array();
  for (const Lesson& l : lessons()) all.push_back(lesson_json(l));
  return all;
}

// ---- the player -------------------------------------------------------------------------

void LessonPlayer::start(LiveSimulation& live, int lesson, int step) {
  const auto& all = lessons();
  if (lesson < 0 || lesson >= static_cast<int>(all.size()))
    throw InputError("lesson " + std::to_string(lesson + 1) + " does not exist (allowed: 1 to " +
                     std::to_string(all.size()) + ")");
  play(live, all[lesson], lesson, step);
}

void LessonPlayer::start(LiveSimulation& live, const Lesson& lesson, int step) {
  play(live, lesson, -1, step);
}

void LessonPlayer::play(LiveSimulation& live, const Lesson& lesson, int index, int step) {
  const int steps = static_cast<int>(lesson.steps.size());
  if (step < 0 || step >= steps)
    throw InputError("lesson " + (index >= 0 ? std::to_string(index + 1) : "'" + lesson.name + "'") + " has no step " +
                     std::to_string(step + 1) + " (allowed: 1 to " + std::to_string(steps) + ")");
  lesson_ = std::make_shared<const Lesson>(lesson);
  index_ = index;
  remembered_.assign(lesson.steps.size(), {});
  // the scene of every step up to this one: from the last preset on, the changes in order
  int from = step;
  while (from > 0 && lesson.steps[from].preset.empty()) --from;
  for (int k = from; k <= step; ++k) apply(live, k);
}

void LessonPlayer::next(LiveSimulation& live) {
  if (active() && step_ + 1 < static_cast<int>(lesson_->steps.size())) apply(live, step_ + 1);
}

void LessonPlayer::back(LiveSimulation& live) {
  if (active() && step_ > 0) apply(live, step_ - 1);
}

const LessonStep& LessonPlayer::current() const {
  return lesson_->steps.at(step_);
}

void LessonPlayer::apply(LiveSimulation& live, int step) {
  const LessonStep& s = lesson_->steps[step];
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
  return active() && done(live, readouts_of(live.snapshot()));
}

bool LessonPlayer::done(const LiveSimulation& live, const std::vector<ReadoutValue>& readouts) const {
  const LessonStep& s = current();
  const double m = measured(live);
  if (m < s.run) return false;
  if (!needs_error(s) || m >= kWaitForError * s.run) return true;
  return std::isfinite(readouts[readout_index(s.watch)].error);
}

namespace {

// The claim of a step's "expect", checked on the watched readout and its error against the
// reference (a number, or the same readout at the end of an earlier step).
LessonCheck check_claim(const LessonExpect& expect, const ReadoutValue& watched, const ReadoutValue& earlier) {
  LessonCheck c;
  c.watched = watched;
  if (expect.kind == LessonExpect::Kind::none) return c;
  c.has_claim = true;
  c.sigmas = kLessonSE;
  c.reference = {expect.value, 0};
  bool beyond = false;  // the claim is that the value lies beyond 3 errors of the reference
  switch (expect.kind) {
    case LessonExpect::Kind::none:
      break;
    case LessonExpect::Kind::value:
      c.kind = "value";
      c.claimed = expect.value;
      c.claim = "within " + format_number(kLessonSE) + " errors of " + format_number(expect.value);
      break;
    case LessonExpect::Kind::differs_from:
      c.kind = "differs_from";
      c.claimed = expect.value;
      c.claim = "more than " + format_number(kLessonSE) + " errors from " + format_number(expect.value);
      beyond = true;
      break;
    case LessonExpect::Kind::below_step:
    case LessonExpect::Kind::above_step: {
      const bool below = expect.kind == LessonExpect::Kind::below_step;
      c.reference = earlier;
      c.kind = below ? "below_step" : "above_step";
      c.reference_step = expect.step + 1;
      c.claim = std::string(below ? "below" : "above") + " step " + std::to_string(expect.step + 1) +
                "'s value by more than " + format_number(kLessonSE) + " combined errors";
      beyond = true;
      break;
    }
  }
  const double combined = std::hypot(watched.error, c.reference.error);
  c.deviation = (watched.value - c.reference.value) / combined;  // NaN without errors
  if (std::isfinite(c.deviation)) {
    bool holds;
    if (expect.kind == LessonExpect::Kind::below_step)
      holds = c.deviation < -kLessonSE;
    else if (expect.kind == LessonExpect::Kind::above_step)
      holds = c.deviation > kLessonSE;
    else
      holds = beyond ? std::fabs(c.deviation) > kLessonSE : std::fabs(c.deviation) <= kLessonSE;
    c.holds = holds ? 1 : 0;
  }
  return c;
}

}  // namespace

LessonStatus LessonPlayer::status(const LiveSimulation& live) {
  const Lesson& l = *lesson_;
  const LessonStep& s = current();
  const std::vector<ReadoutValue> readouts = readouts_of(live.snapshot());
  const bool is_done = done(live, readouts);
  if (is_done) remembered_[step_] = readouts;
  const std::size_t watched = readout_index(s.watch);
  LessonStatus st;
  st.lesson = index_ + 1;  // (0: a lesson from a file)
  st.lessons = static_cast<int>(lessons().size());
  st.name = l.name;
  st.title = l.title;
  st.step = step_ + 1;
  st.steps = static_cast<int>(l.steps.size());
  st.text = s.text;
  st.question = s.question;
  st.watch = s.watch;
  st.watch_label = readout_table()[watched].label;
  st.run = s.run;
  st.speed = s.speed;
  st.measured = measured(live);
  st.progress = std::min(1.0, st.measured / s.run);
  st.done = is_done;
  st.answer = is_done ? s.answer : "";
  const bool refers =
      s.expect.kind == LessonExpect::Kind::below_step || s.expect.kind == LessonExpect::Kind::above_step;
  const ReadoutValue earlier =
      refers && !remembered_[s.expect.step].empty() ? remembered_[s.expect.step][watched] : ReadoutValue{};
  st.check = check_claim(s.expect, readouts[watched], earlier);
  return st;
}

nlohmann::json lesson_status_json(const LessonStatus& st) {
  nlohmann::json j{{"lesson", st.lesson},     {"lessons", st.lessons},
                   {"name", st.name},         {"title", st.title},
                   {"step", st.step},         {"steps", st.steps},
                   {"text", st.text},         {"question", st.question},
                   {"watch", st.watch},       {"watch_label", st.watch_label},
                   {"run", st.run},           {"speed", st.speed > 0 ? nlohmann::json(st.speed) : nlohmann::json()},
                   {"measured", st.measured}, {"progress", st.progress},
                   {"done", st.done},         {"answer", st.done ? nlohmann::json(st.answer) : nlohmann::json()}};
  const LessonCheck& c = st.check;
  nlohmann::json check{{"value", finite_or_null(c.watched.value)}, {"error", finite_or_null(c.watched.error)}};
  if (c.has_claim) {
    check["claim"] = c.claim;
    check["kind"] = c.kind;
    check["sigmas"] = c.sigmas;
    check["claimed"] = finite_or_null(c.claimed);
    check["reference_step"] = c.reference_step > 0 ? nlohmann::json(c.reference_step) : nlohmann::json();
    check["reference"] = finite_or_null(c.reference.value);
    check["reference_error"] = finite_or_null(c.reference.error);
    check["deviation"] = finite_or_null(c.deviation);
    check["holds"] = c.holds < 0 ? nlohmann::json() : nlohmann::json(c.holds == 1);
  }
  j["check"] = check;
  return j;
}

}  // namespace vp
