// vibropiston: event-driven simulator of a vibrated granular gas under a movable piston.
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>

#include "app/cli.hpp"
#include "app/version.hpp"

namespace {
// A verb: its subcommand and how it runs once its options are parsed into its arguments.
struct Verb {
  const CLI::App* command;
  std::function<int()> run;
};

template <class Args>
Verb verb(CLI::App& app, std::shared_ptr<Args> args, void (*add)(CLI::App&, Args&), int (*run)(const Args&)) {
  add(app, *args);
  const CLI::App* command = app.get_subcommands([](const CLI::App*) { return true; }).back();
  return {command, [args, run] { return run(*args); }};
}
template <class Args>
Verb verb(CLI::App& app, void (*add)(CLI::App&, Args&), int (*run)(const Args&)) {
  return verb(app, std::make_shared<Args>(), add, run);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vibropiston: event-driven simulation of a vibrated granular gas under a piston"};
  app.set_version_flag("--version", vp::cli::version_text(), "Print the version, the commit and the build type");
  app.require_subcommand(1);
  const auto sweep_args = std::make_shared<vp::cli::SweepArgs>();  // (read again by `sweep PLAN --help`)
  const Verb verbs[] = {
      verb<vp::cli::RunArgs>(app, vp::cli::add_run, vp::cli::do_run),
      verb(app, sweep_args, vp::cli::add_sweep, vp::cli::do_sweep),
      verb<vp::cli::AnalyzeArgs>(app, vp::cli::add_analyze, vp::cli::do_analyze),
      verb<vp::cli::RenderArgs>(app, vp::cli::add_render, vp::cli::do_render),
      verb<vp::cli::ViewArgs>(app, vp::cli::add_view, vp::cli::do_view),
      verb<vp::cli::LessonArgs>(app, vp::cli::add_lesson, vp::cli::do_lesson),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    const int code = app.exit(e);
    // `sweep PLAN --help`: the plan's own profiles too
    if (!sweep_args->plan_file.empty()) try {
        const vp::Plan plan = vp::cli::load_plan_argument(sweep_args->plan_file);
        std::string names;
        for (const auto& [name, keys] : plan.profiles) names += (names.empty() ? "" : ", ") + name;
        std::printf("\nPlan %s has the profiles: %s\n", plan.name.c_str(), names.c_str());
      } catch (const std::exception&) {
        // (a plan that does not load says so when swept)
      }
    return code;
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "vibropiston: error: %s (see vibropiston --help)\n", e.what());
    return 2;
  }
  try {
    for (const Verb& v : verbs)
      if (v.command->parsed()) return v.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vibropiston: internal error: %s\n", e.what());
    return 1;
  }
  return 2;
}
