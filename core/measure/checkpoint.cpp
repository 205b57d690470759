#include "core/measure/checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/measure/atomic_file.hpp"

namespace vp {

namespace {

constexpr char kMagic[8] = {'V', 'I', 'B', 'R', 'O', 'C', 'K', 'P'};
constexpr std::uint64_t kMaxTrajectories = 1u << 20;

std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(p[k]);
    h *= 1099511628211ull;
  }
  return h;
}

std::string scene_text(const SceneParams& s) {
  std::string out;
  for (const auto& [k, v] : scene_as_text(s)) out += k + "=" + v + "\n";
  return out;
}

SceneParams parse_scene_text(const std::string& text, const std::string& path) {
  SceneParams s;
  std::istringstream in(text);
  std::string line;
  try {
    while (std::getline(in, line)) {
      const auto eq = line.find('=');
      if (eq == std::string::npos) throw CheckpointError("bad scene line");
      set_scene_key(s, line.substr(0, eq), line.substr(eq + 1));
    }
    validate_scene(s);
  } catch (const std::runtime_error& e) {
    throw CheckpointError("checkpoint '" + path + "': its scene is not valid (" + e.what() + ")");
  }
  return s;
}

}  // namespace

void write_checkpoint(const std::string& path, const RunState& state) {
  ArchiveWriter a;
  a.io(scene_text(state.scene));
  a.io(state.stage);
  MeasureConfig cfg = state.config;
  cfg.serialize(a);
  a.io(state.pairs_done);
  a.io(state.wall_seconds);
  a.io(state.cpu_seconds);
  a.io(static_cast<std::uint32_t>(state.trajectories.size()));
  for (const auto& t : state.trajectories) t->write(a);
  const std::string& payload = a.bytes();
  std::string file(kMagic, sizeof kMagic);
  ArchiveWriter head;
  head.io(kCheckpointVersion);
  head.io(static_cast<std::uint64_t>(payload.size()));
  head.io(fnv1a(payload.data(), payload.size()));
  file += head.bytes();
  file += payload;
  write_file_atomic(path, file);
}

RunState read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("checkpoint '" + path + "': cannot read the file");
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_checkpoint(file, path);
}

std::string checkpoint_checksum_fixed(std::string file) {
  constexpr std::size_t header = sizeof kMagic + 4 + 8 + 8;
  if (file.size() < header) return file;
  const std::uint64_t size = file.size() - header;
  const std::uint64_t sum = fnv1a(file.data() + header, size);
  std::memcpy(&file[sizeof kMagic + 4], &size, 8);
  std::memcpy(&file[sizeof kMagic + 12], &sum, 8);
  return file;
}

RunState parse_checkpoint(const std::string& file, const std::string& path) {
  const std::string where = "checkpoint '" + path + "': ";
  const std::size_t header = sizeof kMagic + 4 + 8 + 8;
  if (file.size() < header) throw CheckpointError(where + "truncated (" + std::to_string(file.size()) + " bytes)");
  if (file.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw CheckpointError(where + "not a vibropiston checkpoint (bad magic)");
  ArchiveReader h(file.data() + sizeof kMagic, 20);
  std::uint32_t version = 0;
  std::uint64_t size = 0, checksum = 0;
  h.io(version);
  h.io(size);
  h.io(checksum);
  if (version != kCheckpointVersion)
    throw CheckpointError(where + "format version " + std::to_string(version) + ", this program reads version " +
                          std::to_string(kCheckpointVersion));
  if (size != file.size() - header)
    throw CheckpointError(where + "truncated or padded: header says " + std::to_string(size) +
                          " bytes of state, file has " + std::to_string(file.size() - header));
  if (fnv1a(file.data() + header, size) != checksum) throw CheckpointError(where + "checksum mismatch (corrupted)");
  RunState st;
  try {
    ArchiveReader a(file.data() + header, size);
    std::string text;
    a.io(text);
    st.scene = parse_scene_text(text, path);
    a.io(st.stage);
    if (st.stage > 1) throw CheckpointError("unknown stage " + std::to_string(st.stage));
    st.config.serialize(a);
    a.io(st.pairs_done);
    a.io(st.wall_seconds);
    a.io(st.cpu_seconds);
    std::uint32_t count = 0;
    a.io(count);
    if (count != static_cast<std::uint32_t>(st.scene.trajectories) || count > kMaxTrajectories)
      throw CheckpointError("holds " + std::to_string(count) + " trajectories, its scene says " +
                            std::to_string(st.scene.trajectories));
    for (std::uint32_t k = 0; k < count; ++k) st.trajectories.push_back(Trajectory::read(st.scene, a));
    if (!a.done()) throw CheckpointError("trailing bytes after the state");
  } catch (const CheckpointError& e) {
    const std::string what = e.what();
    if (what.rfind("checkpoint '", 0) == 0) throw;
    throw CheckpointError(where + what);
  }
  return st;
}

SceneParams checkpoint_scene(const std::string& path) {
  return read_checkpoint(path).scene;
}

void require_same_scene(const SceneParams& checkpoint, const SceneParams& requested, const std::string& path) {
  const auto a = scene_as_text(checkpoint), b = scene_as_text(requested);
  for (const auto& [key, value] : a)
    if (b.at(key) != value)
      throw CheckpointError("checkpoint '" + path + "' belongs to another scene: key '" + key + "' is " + value +
                            " there, " + b.at(key) + " here");
}

}  // namespace vp
