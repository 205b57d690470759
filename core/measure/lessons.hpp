// Guided lessons for the live demos (`vibropiston view --lesson`, the page's ?lesson=): small
// data files in assets/lessons/ (compiled in, so the page in one file has them too), each a
// sequence of steps: text, the scene to set (a preset, slider changes), how long to run,
// which readout to watch, a question, and the answer the simulation then shows, with the
// claim it makes checked against the readout and its error. One player for every front end.
//
// A step in JSON: {"text", "preset"?, "set"?: {slider key: value}, "run" (collisions per
// particle measured before the answer shows), "speed"? (the pace it suggests, collisions per
// particle per second), "watch" (a watchable readout's key, readouts.hpp), "question", "answer",
// "expect"?: {"value": X} (within 3 errors of X) | {"differs_from": X} (beyond 3 errors) |
// {"below_step": K} | {"above_step": K} (the same readout at the end of step K, 1-based, by
// more than 3 combined errors)}.
#pragma once

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/measure/live.hpp"
#include "core/measure/readouts.hpp"

namespace vp {

struct LessonExpect {
  enum class Kind { none, value, differs_from, below_step, above_step };
  Kind kind = Kind::none;
  double value = 0;  // value, differs_from
  int step = 0;      // below_step, above_step: 0-based
};

struct LessonStep {
  std::string text, preset;
  std::vector<std::pair<std::string, double>> set;  // slider keys and values, in order
  double run = 0, speed = 0;                        // speed 0: the pace is left as it is
  std::string watch, question, answer;
  LessonExpect expect;
  // A later step compares with this one's readout, or measures T_eff from its mass: it needs
  // its errors before it is done.
  bool referenced = false;
};

struct Lesson {
  std::string name;  // the file's name without .json
  std::string title, summary;
  std::vector<LessonStep> steps;
};

// A lesson from its JSON text; InputError "lesson 'SOURCE': step N: ..." naming the field.
Lesson parse_lesson(const std::string& json_text, const std::string& source);
// A lesson a teacher wrote, from its file (its name: the file's without .json); InputError
// naming the file, or the lesson, step and field.
Lesson load_lesson_file(const std::string& path);
// The lessons of assets/lessons/, in their files' order.
const std::vector<Lesson>& lessons();
// The tables a lesson's author needs, in markdown for docs/LESSONS.md (a test compares the two):
// the readouts a step may watch, the presets it may start from, the sliders it may set.
std::string lesson_reference_markdown();
// Every lesson as JSON for the page: [{name, title, summary, steps: [{text, preset ("" for
// none), set, question, answer, watch, watch_label, run, speed}]}] (the page shows an answer
// when the player's status says the step is done; the manifest's lets it check translations).
nlohmann::json lessons_json();
nlohmann::json lesson_json(const Lesson& lesson);  // one of them (a teacher's file, for the page)

// Where a lesson stands, for the front ends (typed; JSON only at the page's and the log's
// edge, lesson_status_json).
struct LessonCheck {
  bool has_claim = false;           // the step makes a claim (its "expect")
  std::string claim;                // "within 3 errors of 1", ...
  std::string kind;                 // the claim's kind as in "expect": value, differs_from, below_step, above_step
  double sigmas = 0;                // how many errors the claim allows or demands (kLessonSE)
  double claimed = std::nan("");    // a value claim's number; NaN for a step claim
  int reference_step = 0;           // a step claim's step, 1-based; 0 for a value claim
  ReadoutValue watched;             // the watched readout now
  ReadoutValue reference;           // what it is compared with (a number has no error: 0)
  double deviation = std::nan("");  // (value - reference) / combined error, NaN without errors
  int holds = -1;                   // 1 holds, 0 does not hold, -1 cannot tell yet (no error)
};

struct LessonStatus {
  int lesson = 0, lessons = 0;  // 1-based, and how many there are
  std::string name, title;
  int step = 0, steps = 0;  // 1-based
  std::string text, question, watch, watch_label;
  double run = 0, speed = 0;  // speed 0: none suggested
  double measured = 0, progress = 0;
  bool done = false;
  std::string answer;  // "" until done
  LessonCheck check;
};

// {lesson, lessons, name, title, step, steps, text, question, watch, watch_label, run,
//  speed (null for none), measured, progress (0..1), done, answer (null until done), check:
//  {value, error, and for a claim: claim (its words), kind, sigmas, claimed (a value claim's
//  number, else null), reference_step (a step claim's, 1-based, else null), reference,
//  reference_error, deviation, holds (true, false, or null without an error)}}: the parts let
//  a page say the claim in its own language.
nlohmann::json lesson_status_json(const LessonStatus& status);

// Plays a lesson on a live simulation: applies each step's scene when it begins, and reports
// the step's progress, its answer once the step has run, and the check of its claim.
class LessonPlayer {
 public:
  // Lesson `lesson` (0-based) at step `step` (0-based): the scene of every step up to it is
  // applied in order (a linked step starts from its lesson's scene). InputError on a bad index.
  void start(LiveSimulation& live, int lesson, int step);
  // A lesson of one's own (load_lesson_file), from step `step` (0-based).
  void start(LiveSimulation& live, const Lesson& lesson, int step);
  void next(LiveSimulation& live);  // (past the last step: stays)
  void back(LiveSimulation& live);  // re-applies the step before (its scene, from now)
  void stop() { lesson_.reset(); }
  bool active() const { return lesson_ != nullptr; }
  int lesson() const { return index_; }  // 0-based among the built-in ones; -1 for a file's
  int step() const { return step_; }
  const LessonStep& current() const;
  // Collisions per particle measured in this step so far (0 while settling).
  double measured(const LiveSimulation& live) const;
  // The step has run its length and its watched readout has an error where its claim (or a
  // later step's comparison with it) needs one, or has run 10 times its length without one.
  bool done(const LiveSimulation& live) const;
  // The current step's status (call only while active()). Remembers the readouts of the step
  // while it is done (below_step compares with them).
  LessonStatus status(const LiveSimulation& live);

 private:
  void apply(LiveSimulation& live, int step);
  bool done(const LiveSimulation& live, const std::vector<ReadoutValue>& readouts) const;
  void play(LiveSimulation& live, const Lesson& lesson, int index, int step);
  std::shared_ptr<const Lesson> lesson_;  // the lesson being played (null: none)
  int index_ = -1, step_ = 0;
  double step_start_tau_ = 0;
  std::vector<std::vector<ReadoutValue>> remembered_;  // each step's readouts when last seen done (empty: never)
};

}  // namespace vp
