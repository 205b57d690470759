// Output files written whole or not at all.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/measure/atomic_file.hpp"

using namespace vp;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

}  // namespace

TEST_CASE("atomic file: the contents arrive whole, replace an old file, and leave no temporary", "[atomic_file]") {
  const fs::path dir = fresh_dir("atomic_file_whole");
  make_output_dir((dir / "a" / "b").string());  // parents made too
  const fs::path file = dir / "a" / "b" / "out.csv";
  write_file_atomic(file.string(), "old contents\n");
  std::string big(3 << 20, 'x');  // larger than any single write
  big[12345] = '\0';              // binary-safe
  write_file_atomic(file.string(), big);
  CHECK(read(file) == big);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir / "a" / "b")) entries += e.is_regular_file();
  CHECK(entries == 1);  // the temporary was renamed, not left beside it
  fs::remove_all(dir);
}

TEST_CASE("atomic file: an unwritable place throws, names the path, and leaves the old file", "[atomic_file]") {
  const fs::path dir = fresh_dir("atomic_file_fail");
  fs::create_directories(dir);
  const fs::path file = dir / "keep.txt";
  write_file_atomic(file.string(), "kept");
  // a directory stands where the file's temporary or final name would go
  const fs::path blocked = dir / "blocked";
  fs::create_directories(blocked / "x");
  try {
    write_file_atomic(blocked.string(), "new");
    FAIL("no error writing over a directory");
  } catch (const OutputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("blocked"));
  }
  try {
    write_file_atomic((dir / "no" / "such" / "dir" / "f.txt").string(), "new");
    FAIL("no error writing into a missing directory");
  } catch (const OutputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("no/such/dir"));
  }
  CHECK(read(file) == "kept");
  fs::remove_all(dir);
}

TEST_CASE("check_output_dir: a file in the way is an error, a missing directory is not created", "[atomic_file]") {
  const fs::path dir = fresh_dir("atomic_file_check");
  check_output_dir((dir / "later").string());  // may be created later: fine
  CHECK_FALSE(fs::exists(dir / "later"));      // and nothing was created
  fs::create_directories(dir);
  write_file_atomic((dir / "plain").string(), "a file");
  CHECK_THROWS_AS(check_output_dir((dir / "plain").string()), OutputError);
  fs::remove_all(dir);
}
