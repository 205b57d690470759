// The test runner. Each test process works in its own temporary directory (TMPDIR, which
// std::filesystem::temp_directory_path and mktemp honour), so suites running side by side
// (ctest -j, a second build's tests) never share or clobber each other's files.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/vibropiston-tests-XXXXXX";
  char* dir = mkdtemp(pattern.data());
  if (dir) setenv("TMPDIR", dir, 1);
  const int code = Catch::Session().run(argc, argv);
  if (dir) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return code;
}
