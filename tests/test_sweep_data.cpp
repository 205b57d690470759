// Sweep outputs read back: CSV columns by name, errors naming the file and the column.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/research/sweep_data.hpp"
#include "errors.hpp"

using namespace vp;
using Catch::Matchers::Contains;
using vp::test::error_of;
namespace fs = std::filesystem;

TEST_CASE("read_csv_table finds columns by their header's names", "[sweep_data]") {
  const fs::path path = fs::temp_directory_path() / "vp_sweep_data_test.csv";
  std::ofstream(path) << "tau,z,extra\n1,2.5,x\n2,3.5,y\n";
  const CsvTable t = read_csv_table(path.string());
  REQUIRE(t.rows.size() == 2);
  const int z = t.column("z");
  CHECK(t.number(1, z) == 3.5);
  CHECK(t.text(0, t.column("extra")) == "x");
  CHECK_THAT(error_of([&] { t.column("missing"); }), Contains("missing") && Contains(path.string()));
  CHECK_THAT(error_of([&] { t.number(0, t.column("extra")); }), Contains(path.string()));
  fs::remove(path);
}

TEST_CASE("without_perf drops the timings only", "[sweep_data]") {
  const nlohmann::json s = {{"perf", {{"wall_seconds", 3}}}, {"piston", {{"L", 1}}}};
  const nlohmann::json w = without_perf(s);
  CHECK_FALSE(w.contains("perf"));
  CHECK(w["piston"]["L"] == 1);
}
