// Plans: grid expansion, the dilution rule, per-point seeds, and one-line errors on bad plans.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/research/plan.hpp"

using namespace vp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::string write_plan(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("vibropiston_plan_" + name + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

const char* kProfiles = R"(
[profiles.smoke]
duration = 10
[profiles.quick]
duration = 100
trajectories = 3
[profiles.paper]
duration = 1000
)";

}  // namespace

TEST_CASE("a plan expands its grid in a fixed order with profile and dilution rule applied", "[plan]") {
  const std::string path = write_plan("grid", std::string(R"(
figure = "5"
title = "test"
[base]
alpha_p = 0.8
seed = 7
[grid]
mass_ratio = [24, 60]
alpha = [0.85, 0.95, 0.98]
[dilute]
max_packing_fraction = 0.03
v_wall = 40
alpha = 0.95
mass_ratio = 60
alpha_exponent = 1.1
mass_ratio_exponent = 0.5
)") + kProfiles);
  const Plan plan = load_plan(path);
  CHECK(plan.name == "vibropiston_plan_grid");
  CHECK(plan.figure == "5");
  CHECK(plan.dilute.max_packing_fraction == 0.03);
  const auto points = expand_plan(plan, "quick");
  REQUIRE(points.size() == 6);
  // keys sorted, last varies fastest
  CHECK(points[0].name == "alpha=0.85_mass_ratio=24");
  CHECK(points[1].name == "alpha=0.85_mass_ratio=60");
  CHECK(points[5].name == "alpha=0.98_mass_ratio=60");
  std::set<std::uint64_t> seeds;
  for (const auto& p : points) {
    CHECK(p.scene.alpha_p == 0.8);
    CHECK(p.scene.duration == 100);
    CHECK(p.scene.trajectories == 3);
    seeds.insert(p.scene.seed);
    const double expected = 40 * std::pow((1 - p.scene.alpha * p.scene.alpha) / (1 - 0.95 * 0.95), 1.1) *
                            std::sqrt(p.scene.mass_ratio / 60);
    CHECK(p.scene.v_wall == Approx(expected).epsilon(1e-10));
  }
  CHECK(seeds.size() == points.size());         // independent points
  CHECK(points[3].scene.v_wall == Approx(40));  // the reference point itself
  // a point's seed depends on its name only, not on the rest of the grid
  const std::string smaller = write_plan("grid2", std::string(R"(
figure = "5"
[base]
alpha_p = 0.8
seed = 7
[grid]
mass_ratio = [60]
alpha = [0.95]
)") + kProfiles);
  const auto one = expand_plan(load_plan(smaller), "quick");
  REQUIRE(one.size() == 1);
  CHECK(one[0].name == points[3].name);
  CHECK(one[0].scene.seed == points[3].scene.seed);
  CHECK_THROWS_WITH(expand_plan(plan, "huge"), Contains("--profile 'huge'") && Contains("paper, quick, smoke"));
}

TEST_CASE("bad plans: one line naming the file, line and key", "[plan]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"figure = \"5\"\nbogus = 1\n", "unknown key 'bogus'"},
      {"figure = \"12\"\n", "'figure' = '12'"},
      {"figure = \"5\"\n[grid]\nalpha = [0.9, 1.5]\n", "key 'alpha'"},
      {"figure = \"5\"\n[grid]\nalpha = []\n", "non-empty array"},
      {"figure = \"5\"\n[grid]\nalpha = [0.9, 0.9]\n", "repeats"},
      {"figure = \"5\"\n[base]\nwarp = 3\n", "warp"},
      {"figure = \"5\"\n[base]\nn = \"30\"\n", "key 'n' takes a number, not the string"},
      {"figure = \"5\"\n[grid]\nalpha = [\"0.9\", \"0.95\"]\n", "key 'alpha' takes a number"},
      {"figure = \"5\"\n[base]\nv_wall = 3\n[dilute]\nv_wall = 40\n", "also sets v_wall"},
      {"figure = \"5\"\n[dilute]\nmax_packing_fraction = 2\n", "dilute.max_packing_fraction"},
      {"figure = \"5\"\n[grid\n", "line 2"},
      {"figure = \"8\"\n[analysis]\nlaw = \"cubic\"\n", "'analysis.law' must be \"log\" or \"log_corrected\""},
      {"figure = \"8\"\n[analysis]\nplateau = 60\n", "unknown key 'analysis.plateau'"},
      {"figure = \"8\"\n[analysis]\nderivative_window = 2\n", "'analysis.derivative_window' = 2 is out of range"},
      {"figure = \"8\"\n[analysis]\nderivative_window = 3\nderivative_degree = 3\n", "at least derivative_degree + 1"},
  };
  int k = 0;
  for (const auto& [text, needle] : cases) {
    const bool with_profiles = text.find("[grid\n") == std::string::npos;
    const std::string path = write_plan("bad" + std::to_string(k++), text + (with_profiles ? kProfiles : ""));
    INFO(text);
    try {
      load_plan(path);
      FAIL("accepted");
    } catch (const InputError& e) {
      const std::string what = e.what();
      CHECK_THAT(what, Contains(needle));
      CHECK_THAT(what, Contains("plan '"));
      CHECK(what.find('\n') == std::string::npos);
    }
  }
  const std::string good =
      write_plan("law", std::string("figure = \"8\"\n[analysis]\nlaw = \"log_corrected\"\n") + kProfiles);
  CHECK(load_plan(good).law == "log_corrected");
  const std::string no_paper = write_plan("nopaper", "figure = \"5\"\n[profiles.smoke]\n[profiles.quick]\n");
  CHECK_THROWS_WITH(load_plan(no_paper), Contains("profile 'paper' is missing"));
  CHECK_THROWS_WITH(load_plan(write_plan("noprofile", "figure = \"5\"\n[grid]\nalpha = [0.9]\n")),
                    Contains("at least one profile"));
  // a plan of one's own may set its lengths in [base] alone: one profile, "default"
  const Plan lengths_in_base = load_plan(write_plan("inbase", "[base]\nduration = 10\n[grid]\nalpha = [0.9]\n"));
  CHECK(lengths_in_base.profiles.size() == 1);
  CHECK(expand_plan(lengths_in_base, "default").front().scene.duration == 10);
  // a plan of one's own (no research figure): any profile names, no figure
  const std::string own = write_plan("own",
                                     "[base]\nn = 30\nwidth = 10\n[grid]\nalpha = [0.9, 0.95]\n"
                                     "[profiles.short]\nduration = 10\n");
  const Plan plan = load_plan(own);
  CHECK(plan.figure.empty());
  CHECK(expand_plan(plan, "short").size() == 2);
  CHECK_THROWS_WITH(expand_plan(plan, "quick"), Contains("has profiles short"));
}

TEST_CASE("every plan in assets/plans loads and expands in every profile", "[plan]") {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(VIBROPISTON_SOURCE_DIR "/assets/plans")) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path());
    const Plan plan = load_plan(entry.path().string());
    for (const char* profile : {"smoke", "quick", "paper"}) CHECK_FALSE(expand_plan(plan, profile).empty());
    ++count;
  }
  CHECK(count == 12);  // figures 1, 2, 4..11, table 3, the equilibrium check
}
