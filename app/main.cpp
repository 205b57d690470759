// vibropiston: event-driven simulator of a vibrated granular gas under a movable piston.
#include <cstdio>
#include <exception>

#include "app/cli.hpp"
#include "app/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vibropiston: event-driven simulation of a vibrated granular gas under a piston"};
  app.set_version_flag("--version", vp::cli::version_text(), "Print the version, the commit and the build type");
  app.require_subcommand(1);
  vp::cli::RunArgs run_args;
  vp::cli::add_run(app, run_args);
  vp::cli::SweepArgs sweep_args;
  vp::cli::add_sweep(app, sweep_args);
  vp::cli::AnalyzeArgs analyze_args;
  vp::cli::add_analyze(app, analyze_args);
  vp::cli::RenderArgs render_args;
  vp::cli::add_render(app, render_args);
  vp::cli::ViewArgs view_args;
  vp::cli::add_view(app, view_args);
  vp::cli::LessonArgs lesson_args;
  vp::cli::add_lesson(app, lesson_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    const int code = app.exit(e);
    // `sweep PLAN --help`: the plan's own profiles too
    if (!sweep_args.plan_file.empty()) try {
        const vp::Plan plan = vp::cli::load_plan_argument(sweep_args.plan_file);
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
    if (app.got_subcommand("run")) return vp::cli::do_run(run_args);
    if (app.got_subcommand("sweep")) return vp::cli::do_sweep(sweep_args);
    if (app.got_subcommand("analyze")) return vp::cli::do_analyze(analyze_args);
    if (app.got_subcommand("render")) return vp::cli::do_render(render_args);
    if (app.got_subcommand("view")) return vp::cli::do_view(view_args);
    if (app.got_subcommand("lesson")) return vp::cli::do_lesson(lesson_args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vibropiston: internal error: %s\n", e.what());
    return 1;
  }
  return 2;
}
