// The docs against the code they describe (issue 38): every module of the product is named in
// docs/ARCHITECTURE.md, and each verb's options in docs/USAGE.md are what its --help prints.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "process.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A module is a source file's name up to its first dot (`engine_predict`, `lessons_data`,
// `app`); the folders of tests and installed packages are not the product's.
std::set<std::string> modules_under(const fs::path& root) {
  static const std::set<std::string> sources = {".cpp", ".hpp", ".in", ".js",   ".mjs",
                                                ".py",  ".pyi", ".sh", ".html", ".css"};
  std::set<std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == "tests" || name == "node_modules")) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || !sources.count(it->path().extension().string())) continue;
    out.insert(name.substr(0, name.find('.')));
  }
  return out;
}

// `vibropiston VERB --help` with the program's path as the docs write it.
std::string help_of(const std::string& verb) {
  std::string text = vp::test::vibropiston(verb + " --help", true).err;
  const std::string path = VIBROPISTON_BINARY;
  for (auto at = text.find(path); at != std::string::npos; at = text.find(path))
    text.replace(at, path.size(), "vibropiston");
  return text;
}

}  // namespace

TEST_CASE("every module of core/, render/, app/, web/ and python/ is in docs/ARCHITECTURE.md", "[docs]") {
  const fs::path source = VIBROPISTON_SOURCE_DIR;
  const std::string doc = read_text(source / "docs" / "ARCHITECTURE.md");
  REQUIRE(!doc.empty());
  int checked = 0;
  for (const char* folder : {"core", "render", "app", "web", "python"}) {
    for (const std::string& module : modules_under(source / folder)) {
      INFO(folder << "/ module '" << module << "': name it in docs/ARCHITECTURE.md as `" << module << "...`");
      // named as code: `cell_order.*`, `engine.cpp`, `app.js`, `__init__.py`
      CHECK((doc.find("`" + module + ".") != std::string::npos || doc.find("`" + module + "`") != std::string::npos));
      ++checked;
    }
  }
  CHECK(checked > 80);  // (the walk found the tree)
}

TEST_CASE("each verb's options in docs/USAGE.md are its --help", "[docs]") {
  const std::string doc = read_text(fs::path(VIBROPISTON_SOURCE_DIR) / "docs" / "USAGE.md");
  REQUIRE(!doc.empty());
  for (const std::string verb : {"run", "sweep", "analyze", "render", "view", "lesson"}) {
    INFO(verb);
    const std::string begin =
        "<!-- help: " + verb + " begin (`vibropiston " + verb + " --help`; tests/test_docs.cpp) -->\n";
    const std::string end = "<!-- help: " + verb + " end -->";
    const auto a = doc.find(begin), b = doc.find(end);
    REQUIRE(a != std::string::npos);
    REQUIRE(b != std::string::npos);
    const std::string shown = doc.substr(a + begin.size(), b - a - begin.size());
    const std::string expected = "```text\n" + help_of(verb) + "```\n";
    if (shown != expected) {
      const std::string file = "USAGE.help_" + verb + ".md";
      std::ofstream(file) << expected;
      FAIL("docs/USAGE.md's options of `" + verb + "` differ from `vibropiston " + verb +
           " --help`: the block to paste between its markers is in " + file + " (the test's working directory)");
    }
  }
}

// Issue 41: every path the README gives exists after its first command (the build in build/,
// this test's build directory; a part this build leaves out, the page or the Python module, is
// not checked).
TEST_CASE("every path the README names exists", "[docs]") {
  const fs::path source = VIBROPISTON_SOURCE_DIR, build = VIBROPISTON_BUILD_DIR;
  const std::string readme = read_text(source / "README.md");
  REQUIRE(!readme.empty());
  // (scanned by hand: GCC 12 with the sanitizers warns inside <regex>)
  std::set<std::string> paths;
  const auto path_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '/' || c == '-';
  };
  for (const char* top : {"assets/", "docs/", "bench/", "examples/", "web/", "python/", "core/", "render/", "app/",
                          "tests/", "build/", ".ci/"}) {
    for (auto at = readme.find(top); at != std::string::npos; at = readme.find(top, at + 1)) {
      const char before = at == 0 ? ' ' : readme[at - 1];
      if (!(std::isspace(static_cast<unsigned char>(before)) || before == '`' || before == '(' || before == '[' ||
            before == '='))
        continue;  // (inside a longer path: build/web/site's web/)
      std::size_t end = at;
      while (end < readme.size() && path_char(readme[end])) ++end;
      std::string p = readme.substr(at, end - at);
      while (!p.empty() && (p.back() == '.' || p.back() == ',')) p.pop_back();  // (a sentence's end)
      paths.insert(p);
    }
  }
  CHECK(paths.size() > 15);
  for (const std::string& p : paths) {
    INFO("README.md names '" << p << "'");
    if (p.rfind("build/", 0) == 0) {
      const fs::path built = build / p.substr(6);
      const bool part_left_out = (p.rfind("build/web/", 0) == 0 && !fs::exists(build / "web" / "site")) ||
                                 (p.rfind("build/python", 0) == 0 && !fs::exists(build / "python"));
      if (!part_left_out) CHECK(fs::exists(built));
    } else {
      CHECK(fs::exists(source / p));
    }
  }
}
