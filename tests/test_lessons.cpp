// The lessons (core/measure/lessons.hpp, assets/lessons/): each file parses, bad ones are
// refused with a message naming the field, and every lesson played through on the live
// simulation makes each of its claims come true within its errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/engine/format.hpp"
#include "core/measure/lessons.hpp"
#include "core/measure/live_controls.hpp"
#include "doc_section.hpp"

using namespace vp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const char* kStep = R"({"text": "t", "run": 10, "watch": "L_star", "question": "q", "answer": "a")";

std::string lesson_text(const std::string& first_step_extra, const std::string& more_steps = "") {
  return std::string(R"({"title": "T", "summary": "S", "steps": [)") + kStep + first_step_extra + "}" + more_steps +
         "]}";
}

}  // namespace

namespace {

// A small scene for the player's tests (its runs are short; its physics is not under test).
SceneParams small_live_scene() {
  SceneParams base;
  base.n = 60;
  base.width = 12;
  base.transient = 20;
  return base;
}

}  // namespace

TEST_CASE("lessons: the four of assets/lessons, each from a preset, every readout known", "[lessons]") {
  const auto& all = lessons();
  REQUIRE(all.size() >= 4);
  for (const Lesson& l : all) {
    INFO(l.name);
    CHECK_FALSE(l.steps.front().preset.empty());
    for (const LessonStep& s : l.steps) CHECK(s.run > 0);
  }
  const nlohmann::json j = lessons_json();
  REQUIRE(j.size() == all.size());
  CHECK(j[0]["steps"][0]["watch_label"] == "wall force / weight");
  // (the page shows the answer once the step has run; the manifest's lets it check translations)
  CHECK(j[0]["steps"][0]["answer"] == all[0].steps[0].answer);
}

TEST_CASE("lessons: a bad file is refused naming the lesson, the step and the field", "[lessons]") {
  CHECK_NOTHROW(parse_lesson(lesson_text(R"(, "preset": "heavy")"), "ok"));
  CHECK_THROWS_WITH(parse_lesson("{", "x"), Contains("lesson 'x': not JSON"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(""), "x"), Contains("step 1: 'preset' is missing"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(R"(, "preset": "huge")"), "x"), Contains("preset 'huge' is not one of"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(R"(, "preset": "heavy", "colour": 1)"), "x"),
                    Contains("lesson 'x': step 1: key 'colour' is unknown"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(R"(, "preset": "heavy", "watch": "T_P")"), "x"),
                    Contains("'watch' = 'T_P' is not a readout (allowed: z_star, L_star,"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(R"(, "preset": "heavy", "set": {"n": 3})"), "x"),
                    Contains("'set.n' is not a live slider"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(R"(, "preset": "heavy", "set": {"alpha": 2})"), "x"),
                    Contains("'set.alpha' must be a number from 0.5 to 1"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(R"(, "preset": "heavy", "speed": 5000)"), "x"),
                    Contains("'speed' must be a pace from 1 to 2000"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(R"(, "preset": "heavy", "expect": {"below_step": 1})"), "x"),
                    Contains("'expect.below_step' = 1 must name an earlier step (1 to 0)"));
  CHECK_THROWS_WITH(parse_lesson(lesson_text(R"(, "preset": "heavy", "expect": {"near": 1})"), "x"),
                    Contains("'expect.near' is unknown"));
  CHECK_THROWS_WITH(
      parse_lesson(lesson_text(R"(, "preset": "heavy")", std::string(",") + kStep + R"(, "run": -1})"), "x"),
      Contains("step 2: "));
}

TEST_CASE("lessons: the player applies a step's scene, links start from the lesson's, ranges are checked",
          "[lessons]") {
  LiveSimulation live(small_live_scene());
  LessonPlayer player;
  CHECK_FALSE(player.active());
  CHECK_THROWS_WITH(player.start(live, 99, 0), Contains("lesson 100 does not exist (allowed: 1 to"));
  CHECK_THROWS_WITH(player.start(live, 0, 99), Contains("lesson 1 has no step 100"));
  // lesson 3, step 3 (alpha 0.8 after the default preset): the scene of steps 2 and 3
  player.start(live, 2, 2);
  CHECK(live.scene().alpha == 0.8);
  CHECK(live.scene().wall == WallKind::sawtooth);
  CHECK(live.scene().n == 60);  // (a preset keeps the base's size)
  const LessonStatus s = player.status(live);
  CHECK(s.lesson == 3);
  CHECK(s.step == 3);
  CHECK(s.done == false);
  CHECK(s.answer.empty());
  CHECK(s.check.holds == -1);  // no error yet
  // the page's and the log's JSON of it
  const nlohmann::json j = lesson_status_json(s);
  CHECK(j["lesson"] == 3);
  CHECK(j["answer"].is_null());
  CHECK(j["check"]["holds"].is_null());
  // the claim's parts, for a page that says it in its own language
  CHECK(j["check"]["kind"] == "differs_from");
  CHECK(j["check"]["sigmas"] == 3);
  CHECK(j["check"]["claimed"] == 1);
  CHECK(j["check"]["reference_step"].is_null());
  CHECK(j["check"]["claim"] == "more than 3 errors from 1");
  player.back(live);
  CHECK(live.scene().wall == WallKind::sawtooth);
  CHECK(live.scene().alpha == 0.95);  // step 2's preset again
  player.back(live);
  CHECK(live.scene().wall == WallKind::thermal);
  player.back(live);  // (stays at the first)
  CHECK(player.step() == 0);
}

namespace {

// Lesson `lesson` on the default scene (N = 420, a fixed seed): each step run until it is
// done (its length, and its readout's error where a claim needs one), then its check read.
void play_through(int lesson) {
  REQUIRE(lesson < static_cast<int>(lessons().size()));
  SceneParams base;
  base.seed = 7;
  LiveSimulation live(base);
  LessonPlayer player;
  player.start(live, lesson, 0);
  for (;;) {
    const LessonStep& step = player.current();
    int frames = 0;
    while (!player.done(live) && frames++ < 200000) {
      live.advance(20);
      player.status(live);
    }
    const nlohmann::json s = lesson_status_json(player.status(live));
    INFO(lessons()[lesson].name << " step " << player.step() + 1 << ": " << s["check"].dump());
    REQUIRE(s["done"] == true);
    CHECK(s["answer"] == step.answer);
    if (step.expect.kind != LessonExpect::Kind::none) CHECK(s["check"]["holds"] == true);
    if (player.step() + 1 == static_cast<int>(lessons()[lesson].steps.size())) break;
    player.next(live);
  }
}

}  // namespace

// One test case per lesson (they run in parallel under ctest).
TEST_CASE("lessons: lesson 1 played through, each claim holds within its errors", "[lessons][physics]") {
  play_through(0);
}
TEST_CASE("lessons: lesson 2 played through, each claim holds within its errors", "[lessons][physics]") {
  play_through(1);
}
TEST_CASE("lessons: lesson 3 played through, each claim holds within its errors", "[lessons][physics]") {
  play_through(2);
}
TEST_CASE("lessons: lesson 4 played through, each claim holds within its errors", "[lessons][physics]") {
  play_through(3);
}
// (written from docs/LESSONS.md alone, as a test of the document: issue 39)
TEST_CASE("lessons: lesson 5 played through, each claim holds within its errors", "[lessons][physics]") {
  play_through(4);
}

// Issue 39: a lesson a teacher wrote, from its file: checked as the built-in ones, and played.
TEST_CASE("lessons: a lesson from a file is checked and played as a built-in one", "[lessons]") {
  const fs::path dir = fs::temp_directory_path() / "vibropiston_lesson_file";
  fs::create_directories(dir);
  std::ofstream(dir / "my_lesson.json") << R"({"title": "Mine", "summary": "A teacher's own.", "steps": [
    {"text": "Look.", "preset": "heavy", "run": 20, "watch": "L_star", "question": "Where?", "answer": "There."},
    {"text": "Lighter.", "set": {"mass_ratio": 30}, "run": 20, "watch": "sigma_star", "question": "And now?",
     "answer": "Higher."}]})";
  const Lesson lesson = load_lesson_file((dir / "my_lesson.json").string());
  CHECK(lesson.name == "my_lesson");
  CHECK(lesson.steps.size() == 2);
  LiveSimulation live(small_live_scene());
  LessonPlayer player;
  player.start(live, lesson, 1);  // step 2: the heavy preset, then M/m 30
  CHECK(player.active());
  CHECK(player.lesson() == -1);
  CHECK(live.scene().mass_ratio == 30);
  const LessonStatus s = player.status(live);
  CHECK(s.lesson == 0);  // (not a built-in one)
  CHECK(s.title == "Mine");
  CHECK(s.step == 2);
  std::ofstream(dir / "bad.json") << R"({"title": "t", "summary": "s", "steps": [{"text": "x", "preset": "heavy",
    "run": 10, "watch": "L_stra", "question": "q?", "answer": "a"}]})";
  CHECK_THROWS_WITH(load_lesson_file((dir / "bad.json").string()),
                    Contains("lesson 'bad': step 1: 'watch' = 'L_stra' is not a readout"));
  CHECK_THROWS_WITH(load_lesson_file((dir / "none.json").string()), Contains("cannot read the file"));
  CHECK_THROWS_WITH(player.start(live, lesson, 5), Contains("lesson 'my_lesson' has no step 6"));
  fs::remove_all(dir);
}

TEST_CASE("lessons: docs/LESSONS.md names the readouts, presets and sliders of the tables", "[lessons][docs]") {
  const std::string begin =
      "<!-- lesson tables: begin (made from core/measure/lessons.cpp; tests/test_lessons.cpp) -->\n";
  vp::test::check_doc_section("docs/LESSONS.md", begin, "<!-- lesson tables: end -->", lesson_reference_markdown(),
                              "LESSONS.tables.md");
  std::ifstream file(fs::path(VIBROPISTON_SOURCE_DIR) / "docs" / "LESSONS.md");
  const std::string doc((std::istreambuf_iterator<char>(file)), {});
  // the document's example is a valid lesson
  const auto start = doc.find("```json\n"), stop = doc.find("```", start + 8);
  REQUIRE(start != std::string::npos);
  CHECK_NOTHROW(parse_lesson(doc.substr(start + 8, stop - start - 8), "docs_example"));
}
