// `vibropiston lesson check FILE.json`: a lesson a teacher wrote (docs/LESSONS.md), checked as
// the viewer and the page check it, without playing it.
#include <cstdio>
#include <iostream>

#include "app/cli.hpp"
#include "core/measure/lessons.hpp"

namespace vp::cli {

void add_lesson(CLI::App& app, LessonArgs& args) {
  auto* lesson = app.add_subcommand("lesson", "Lessons of one's own (docs/LESSONS.md): check a lesson file");
  auto* check = lesson->add_subcommand("check", "Check a lesson file: its fields, readouts, presets and claims");
  check->add_option("file", args.file, "Lesson file (JSON)")->required();
  lesson->require_subcommand(1);
}

int do_lesson(const LessonArgs& args) {
  try {
    const Lesson lesson = load_lesson_file(args.file);
    std::size_t claims = 0;
    for (const LessonStep& s : lesson.steps) claims += s.expect.kind != LessonExpect::Kind::none;
    std::cout << "lesson '" << lesson.name << "': \"" << lesson.title << "\", " << lesson.steps.size()
              << (lesson.steps.size() == 1 ? " step" : " steps") << " (" << claims
              << (claims == 1 ? " claim" : " claims") << " checked against the readouts): valid; play it with "
              << "`vibropiston view --lesson " << args.file << "`\n";
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "vibropiston: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace vp::cli
