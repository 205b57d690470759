// The run's output files: the rules every writer follows (null where no number can be
// estimated, full precision, an interrupted run's summary), and the completeness check.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/measure/run_output.hpp"

using namespace vp;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

TEST_CASE("finite_or_null: an error that cannot be estimated is null, never 0", "[run_output]") {
  CHECK(finite_or_null(std::nan("")).is_null());
  CHECK(finite_or_null(1.0 / 0.0).is_null());
  CHECK(finite_or_null(0.1).get<double>() == 0.1);  // full precision
}

TEST_CASE("params_json holds every scene key, typed by the scene table", "[run_output]") {
  SceneParams s;
  s.seed = 9007199254740992ull;
  const nlohmann::json p = params_json(s);
  CHECK(p.size() == scene_keys().size());
  CHECK(p["wall"] == "sawtooth");
  CHECK(p["dump"] == "");
  CHECK(p["alpha"].get<double>() == 0.95);  // the value itself, every digit
  CHECK(p["n"].get<int>() == 420);
  CHECK(p["seed"].get<std::uint64_t>() == 9007199254740992ull);
}

TEST_CASE("an interrupted run's summary says how to continue, and is not complete", "[run_output]") {
  const nlohmann::json j = interrupted_summary_json(SceneParams{}, "SIGINT", 0.25, "vibropiston run --resume d");
  CHECK(j["complete"] == false);
  CHECK(j["interrupted_by"] == "SIGINT");
  CHECK(j["progress"] == 0.25);
  CHECK(j["resume"] == "vibropiston run --resume d");
  const fs::path dir = fs::temp_directory_path() / "vp_run_output_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  CHECK_FALSE(holds_complete_summary(dir.string()));  // no summary
  std::ofstream(dir / "summary.json") << j.dump();
  CHECK_FALSE(holds_complete_summary(dir.string()));  // an interrupted one
  std::ofstream(dir / "summary.json") << "{\"complete\": true}";
  CHECK(holds_complete_summary(dir.string()));
  std::ofstream(dir / "summary.json") << "{not json";
  CHECK_FALSE(holds_complete_summary(dir.string()));  // damaged: not results to keep
  fs::remove_all(dir);
}

TEST_CASE("hist_ell.csv: its documented columns, one row per bin", "[run_output]") {
  std::vector<EllBin> bins(2);
  bins[0].lo = -1;
  bins[0].hi = 0;
  bins[0].centre = -0.5;
  bins[0].p = 0.25;
  bins[0].p_error = std::nan("");
  const std::string csv = hist_ell_csv(bins);
  CHECK_THAT(csv, StartsWith("ell_lo,ell_hi,ell,p,p_error,gaussian\n"));
  CHECK_THAT(csv, Contains("-1,0,-0.5,0.25,nan,"));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 3);
}
