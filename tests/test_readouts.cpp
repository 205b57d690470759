// The readouts' table: each readout computed from a snapshot in scaled units, nothing from
// the transient after a change, texts to the error's precision, and its copy in the docs.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/measure/readouts.hpp"
#include "doc_section.hpp"

using namespace vp;

namespace {

// Readout `key` of a snapshot.
ReadoutValue readout(const Snapshot& s, const std::string& key) {
  const ReadoutRow* row = find_readout(key);
  REQUIRE(row);
  return readouts_of(s)[static_cast<std::size_t>(row - readout_table().data())];
}

std::string text(const std::string& key, double value, double error) {
  return readout_text(*find_readout(key), {value, error}, " +- ");
}

}  // namespace

TEST_CASE("readouts_of scales, and says nothing while settling", "[readouts]") {
  Snapshot s;
  s.unit_length = 2;
  s.piston_z = 10;
  s.L = 8;
  s.sigma = 1;
  s.ell3 = 0.1;
  s.ell4 = 3;
  s.T_P = 2;
  s.T_L = 4;
  CHECK(readout(s, "z_star").value == 5);
  CHECK(readout(s, "L_star").value == 4);
  CHECK(readout(s, "sigma_star").value == 0.5);
  CHECK(readout(s, "tp_over_tl").value == 0.5);
  CHECK(std::isnan(readout(s, "tp_over_tl").error));
  s.settling = true;
  CHECK(readout(s, "z_star").value == 5);  // the piston is shown; no statistic from before the transient
  CHECK(std::isnan(readout(s, "L_star").value));
  CHECK(std::isnan(readout(s, "tp_over_tl").value));
  CHECK(number_text(std::nan(""), "%.3f") == "n/a");
  CHECK(number_text(0.5, "%.3f") == "0.500");
}

TEST_CASE("readout_text: estimates to their error's precision, n/a where none", "[readouts]") {
  const double nan = std::nan("");
  CHECK(text("tau", 1234.56, nan) == "1234.6");
  CHECK(text("z_star", 5.123456, nan) == "5.123");
  CHECK(text("L_star", 4.98765, nan) == "4.988");
  CHECK(text("sigma_star", 0.51234, nan) == "0.5123");
  CHECK(text("force_balance", 1.0012, 0.0034) == "1.0012 +- 0.0034");
  CHECK(text("teff_over_tp", nan, nan) == "n/a");
  CHECK(text("L_star", 4.98765, 0.0123) == "4.988 +- 0.012");
  CHECK(text("teff_over_tp", 1.23456, nan) == "1.235");
  CHECK(text("ell3", 0.0123456, nan) == "0.01235");
  CHECK(text("ell4", 3.00049, nan) == "3");
  CHECK(text("tp_over_tl", 0.8423, 0.1234) == "0.84 +- 0.12");
  CHECK(text("tp_over_tl", 0.8423, nan) == "0.8423");
  CHECK(text("L_star", nan, 0.0123) == "n/a");
  CHECK(text("tp_over_tl", nan, nan) == "n/a");
}

TEST_CASE("the readouts' table: unique keys, errors named, a lesson may watch every estimate", "[readouts]") {
  std::set<std::string> keys;
  for (const ReadoutRow& row : readout_table()) {
    INFO(row.key);
    CHECK(keys.insert(row.key).second);
    if (*row.error_key) CHECK(keys.insert(row.error_key).second);
    CHECK(*row.label);
    CHECK(*row.how);
    if (row.overlay_line > 0) CHECK(*row.ascii_label);
    for (const char* c = row.ascii_label; *c; ++c) CHECK(static_cast<unsigned char>(*c) < 128);
    if (row.shown == ReadoutShown::measuring) CHECK(row.watchable);
  }
  CHECK_FALSE(find_readout("tau")->watchable);
  CHECK(find_readout("nope") == nullptr);
}

TEST_CASE("the readouts' table of docs/USAGE.md is the table's", "[readouts][docs]") {
  vp::test::check_doc_section(
      "docs/USAGE.md",
      "<!-- readouts: begin (made from core/measure/readouts.cpp's table; tests/test_readouts.cpp) -->\n",
      "<!-- readouts: end -->", readouts_markdown(), "USAGE.readouts.md");
}

TEST_CASE("the readouts as CSV: tau, each readout and its error, full precision, unknown empty", "[readouts]") {
  std::string expected;
  for (const ReadoutRow& r : readout_table())
    expected += (expected.empty() ? "" : ",") + std::string(r.key) +
                (*r.error_key ? std::string(",") + r.error_key : std::string());
  CHECK(expected.rfind("tau,", 0) == 0);  // (the table's first readout is the time)
  CHECK(readouts_csv_header() == expected + "\n");
  Snapshot s;
  s.tau = 12.5;
  s.unit_length = 3;
  s.piston_z = 10;
  s.L = 8;
  s.sigma = 1;
  s.settling = true;  // statistics unknown: empty cells
  const std::string row = readouts_csv_row(s);
  std::vector<std::string> cells;
  std::stringstream in(row.substr(0, row.size() - 1));
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (row[row.size() - 2] == ',') cells.push_back("");  // (a trailing empty cell)
  const std::size_t columns = static_cast<std::size_t>(std::count(expected.begin(), expected.end(), ',')) + 1;
  REQUIRE(cells.size() == columns);
  CHECK(cells[0] == "12.5");
  CHECK(std::stod(cells[1]) == 10.0 / 3);  // z_star to full precision
  CHECK(cells[2].empty());                 // L_star while settling
}
