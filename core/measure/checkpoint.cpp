#include "core/measure/checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/measure/atomic_file.hpp"

namespace vp {

namespace {

constexpr char kMagic[8] = {'V', 'I', 'B', 'R', 'O', 'C', 'K', 'P'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 8;

// The two framed files: a run's checkpoint and one engine's (vibropiston.Simulation).
struct FileKind {
  const char* magic;  // 8 bytes
  const char* name;   // in messages: "<name> '<path>': ..."
};
constexpr FileKind kRunFile{kMagic, "checkpoint"};
constexpr FileKind kEngineFile{"VIBROSIM", "simulation checkpoint"};

std::string where(const FileKind& kind, const std::string& path) {
  return std::string(kind.name) + " '" + path + "': ";
}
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

SceneParams parse_scene_text(const std::string& text) {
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
    throw CheckpointError(std::string("its scene is not valid (") + e.what() + ")");
  }
  return s;
}

// magic | version | payload bytes | FNV-1a of the payload | payload
std::string framed(const FileKind& kind, const std::string& payload) {
  std::string file(kind.magic, 8);
  ArchiveWriter head;
  head.io(kCheckpointVersion);
  head.io(static_cast<std::uint64_t>(payload.size()));
  head.io(fnv1a(payload.data(), payload.size()));
  file += head.bytes();
  file += payload;
  return file;
}

// The payload of a framed file, after checking magic, version, length and checksum.
ArchiveReader unframed(const std::string& file, const FileKind& kind, const std::string& path) {
  const std::string at = where(kind, path);
  if (file.size() < kHeaderBytes) throw CheckpointError(at + "truncated (" + std::to_string(file.size()) + " bytes)");
  if (file.compare(0, 8, kind.magic, 8) != 0)
    throw CheckpointError(at + "not a vibropiston " + kind.name + " (bad magic)");
  ArchiveReader h(file.data() + 8, 20);
  std::uint32_t version = 0;
  std::uint64_t size = 0, checksum = 0;
  h.io(version);
  h.io(size);
  h.io(checksum);
  if (version != kCheckpointVersion)
    throw CheckpointError(at + "format version " + std::to_string(version) + ", this program reads version " +
                          std::to_string(kCheckpointVersion));
  if (size != file.size() - kHeaderBytes)
    throw CheckpointError(at + "truncated or padded: header says " + std::to_string(size) +
                          " bytes of state, file has " + std::to_string(file.size() - kHeaderBytes));
  if (fnv1a(file.data() + kHeaderBytes, size) != checksum) throw CheckpointError(at + "checksum mismatch (corrupted)");
  return ArchiveReader(file.data() + kHeaderBytes, size);
}

std::string read_whole(const FileKind& kind, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(where(kind, path) + "cannot read the file");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

void write_checkpoint(const std::string& path, const RunState& state) {
  ArchiveWriter a;
  a.io(scene_text(state.scene));
  a.io(state.stage);
  MeasureConfig cfg = state.config;
  cfg.serialize(a);
  TargetProgress targets = state.targets;
  targets.serialize(a);
  a.io(state.pairs_done);
  a.io(state.wall_seconds);
  a.io(state.cpu_seconds);
  a.io(static_cast<std::uint32_t>(state.trajectories.size()));
  for (const auto& t : state.trajectories) t->write(a);
  write_file_atomic(path, framed(kRunFile, a.bytes()));
}

RunState read_checkpoint(const std::string& path, int threads) {
  return parse_checkpoint(read_whole(kRunFile, path), path, threads);
}

std::string checkpoint_checksum_fixed(std::string file) {
  if (file.size() < kHeaderBytes) return file;
  const std::uint64_t size = file.size() - kHeaderBytes;
  const std::uint64_t sum = fnv1a(file.data() + kHeaderBytes, size);
  std::memcpy(&file[sizeof kMagic + 4], &size, 8);
  std::memcpy(&file[sizeof kMagic + 12], &sum, 8);
  return file;
}

RunState parse_checkpoint(const std::string& file, const std::string& path, int threads) {
  ArchiveReader a = unframed(file, kRunFile, path);
  RunState st;
  try {
    std::string text;
    a.io(text);
    st.scene = parse_scene_text(text);
    a.io(st.stage);
    if (st.stage > 1) throw CheckpointError("unknown stage " + std::to_string(st.stage));
    st.config.serialize(a);
    st.targets.serialize(a);
    a.io(st.pairs_done);
    a.io(st.wall_seconds);
    a.io(st.cpu_seconds);
    std::uint32_t count = 0;
    a.io(count);
    if (count != static_cast<std::uint32_t>(st.scene.trajectories) || count > kMaxTrajectories)
      throw CheckpointError("holds " + std::to_string(count) + " trajectories, its scene says " +
                            std::to_string(st.scene.trajectories));
    const EngineTuning tuning = trajectory_tuning(st.scene, threads);
    for (std::uint32_t k = 0; k < count; ++k) st.trajectories.push_back(Trajectory::read(st.scene, a, tuning));
    if (!a.done()) throw CheckpointError("trailing bytes after the state");
  } catch (const CheckpointError& e) {
    throw CheckpointError(where(kRunFile, path) + e.what());
  }
  return st;
}

void write_engine_checkpoint(const std::string& path, Engine& engine) {
  ArchiveWriter a;
  a.io(scene_text(engine.scene()));
  engine.serialize(a);
  write_file_atomic(path, framed(kEngineFile, a.bytes()));
}

std::unique_ptr<Engine> read_engine_checkpoint(const std::string& path) {
  const std::string file = read_whole(kEngineFile, path);
  ArchiveReader a = unframed(file, kEngineFile, path);
  try {
    std::string text;
    a.io(text);
    const SceneParams scene = parse_scene_text(text);
    std::unique_ptr<Engine> engine = Engine::restore(scene, a);
    if (!a.done()) throw CheckpointError("trailing bytes after the state");
    return engine;
  } catch (const CheckpointError& e) {
    throw CheckpointError(where(kEngineFile, path) + e.what());
  }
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
