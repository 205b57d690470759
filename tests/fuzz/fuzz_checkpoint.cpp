// libFuzzer target: the checkpoint loader. Inputs starting with an even byte are files as
// they are (header, version, size and checksum checks); odd ones are edits (offset, byte)
// applied to a real checkpoint whose size and checksum are then made to match, so the fuzzer
// reaches the state behind the checksum. Either way: a RunState or a CheckpointError.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/measure/checkpoint.hpp"
#include "core/measure/run.hpp"

namespace {

// A checkpoint of a small run, stopped in its measurement.
std::string make_base() {
  vp::SceneParams s;
  s.n = 6;
  s.width = 6;
  s.v_wall = 5;
  s.transient = 20;
  s.duration = 400;
  s.trajectories = 1;
  const std::string path = (std::filesystem::temp_directory_path() / "vibropiston_fuzz_base.bin").string();
  std::atomic<int> stop{0};
  vp::RunOptions o;
  o.threads = 1;
  o.checkpoint_path = path;
  o.checkpoint_every = 1e9;
  o.stop = &stop;
  o.slice_events = 1000;
  o.on_slice = [&](std::uint64_t k) {
    if (k == 8) stop = 1;
  };
  try {
    vp::run_scene(s, o);
  } catch (const vp::Interrupted&) {
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = make_base();
  std::string file;
  if (size > 0 && (data[0] & 1)) {
    file = base;
    for (std::size_t k = 1; k + 4 < size; k += 5) {
      const std::uint32_t offset = (std::uint32_t(data[k]) | std::uint32_t(data[k + 1]) << 8 |
                                    std::uint32_t(data[k + 2]) << 16 | std::uint32_t(data[k + 3]) << 24) %
                                   static_cast<std::uint32_t>(file.size());
      file[offset] = static_cast<char>(data[k + 4]);
    }
    file = vp::checkpoint_checksum_fixed(file);
  } else {
    file.assign(reinterpret_cast<const char*>(data), size);
  }
  try {
    const vp::RunState state = vp::parse_checkpoint(file, "fuzz.bin");
    (void)state;
  } catch (const vp::CheckpointError&) {
  }
  return 0;
}
