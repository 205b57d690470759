// A section of a doc made from the program's tables: the text between its markers must be
// what the program writes now. On a difference the test fails, writing the section to paste
// into its working directory.
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace vp::test {

inline void check_doc_section(const std::string& doc_path, const std::string& begin, const std::string& end,
                              const std::string& expected, const std::string& scratch) {
  std::ifstream file(std::filesystem::path(VIBROPISTON_SOURCE_DIR) / doc_path);
  const std::string doc((std::istreambuf_iterator<char>(file)), {});
  const auto a = doc.find(begin), b = doc.find(end);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  if (doc.substr(a + begin.size(), b - a - begin.size()) != expected) {
    std::ofstream(scratch) << expected;
    FAIL(doc_path + "'s section differs from the program's tables: the one to paste between its markers is in " +
         scratch + " (the test's working directory)");
  }
}

}  // namespace vp::test
