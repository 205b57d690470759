#include "core/measure/xyz_dump.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/engine/engine.hpp"
#include "core/engine/format.hpp"
#include "core/engine/periodic.hpp"
#include "core/measure/atomic_file.hpp"

namespace vp {

namespace fs = std::filesystem;

namespace {

constexpr double kDefaultIntervals = 100;
constexpr double kBytesPerRow = 112;  // "Ar id", 6 numbers at 17 digits and 2 short ones (measured)
constexpr double kBytesPerHeader = 300;
// Disks are argon and the piston ASE's placeholder "X": ASE accepts only element names, and
// OVITO colours and sizes particles by species.
constexpr const char* kDiskSpecies = "Ar";
constexpr const char* kPistonSpecies = "X";

// format_number's text (%.17g), without a stream per number: a frame holds 8 numbers a disk.
void append_number(std::string& out, double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.17g", x);
  out += buf;
}

void append_row(std::string& out, const char* species, long long id, double x, double z, double vx, double vz,
                double radius) {
  out += species;
  out += ' ';
  out += std::to_string(id);
  for (double v : {x, z, 0.0, vx, vz, 0.0, std::sqrt(vx * vx + vz * vz), radius}) append_number(out, v);
  out += '\n';
}

// Number of the byte just past frame `frames` of a file whose frames hold `rows` rows each
// (a count line, a comment line, then the rows); -1 if the file holds fewer frames.
long long offset_after_frames(const std::string& path, std::uint64_t frames, std::uint64_t rows) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return -1;
  const std::uint64_t lines = frames * (rows + 2);
  std::uint64_t seen = 0;
  long long offset = 0;
  char buf[1 << 16];
  while (seen < lines && in) {
    in.read(buf, sizeof buf);
    const std::streamsize got = in.gcount();
    for (std::streamsize k = 0; k < got && seen < lines; ++k) {
      ++offset;
      if (buf[k] == '\n') ++seen;
    }
  }
  return seen == lines ? offset : -1;
}

}  // namespace

double dump_interval_tau(const SceneParams& s) {
  return s.dump_every > 0 ? s.dump_every : s.duration / kDefaultIntervals;
}

std::uint64_t dump_frame_count(const SceneParams& s) {
  if (s.dump.empty()) return 0;
  // a hair of slack so that duration = k * dump_every gives its last frame despite rounding
  return static_cast<std::uint64_t>(std::floor(s.duration / dump_interval_tau(s) * (1 + 1e-12))) + 1;
}

std::uint64_t dump_rows_per_frame(const SceneParams& s) {
  return static_cast<std::uint64_t>(s.n) + (s.has_piston() ? 1 : 0);
}

double dump_size_estimate(const SceneParams& s) {
  const double rows = static_cast<double>(dump_rows_per_frame(s));
  return static_cast<double>(dump_frame_count(s)) * (kBytesPerHeader + rows * kBytesPerRow);
}

std::string dump_size_warning(const SceneParams& s) {
  const double bytes = dump_size_estimate(s);
  if (bytes <= 1e9) return "";
  char text[96];
  std::snprintf(text, sizeof text, "will hold about %.1f GB (%llu frames of %llu rows)", bytes / 1e9,
                static_cast<unsigned long long>(dump_frame_count(s)),
                static_cast<unsigned long long>(dump_rows_per_frame(s)));
  return "the trajectory file '" + s.dump + "' " + text;
}

void check_dump_target(const SceneParams& s, const std::string& dir, bool overwrite) {
  if (s.dump.empty()) return;
  const fs::path path = fs::path(dir) / s.dump;
  std::error_code ec;
  if (fs::exists(path, ec) && !overwrite)
    throw OutputError("trajectory file '" + path.string() + "' exists: overwrite it (--force) or choose another");
  if (!path.parent_path().empty()) check_output_dir(path.parent_path().string());
}

std::string xyz_frame(const Engine& e, double time) {
  const SceneParams& s = e.scene();
  const bool piston = s.has_piston();
  const double piston_z = piston ? e.piston_height_at(time) : 0;
  const double piston_v = piston ? e.piston_velocity_at(time) : 0;
  const double cell_height = piston ? piston_z : s.height;
  std::string out;
  out.reserve(static_cast<std::size_t>(kBytesPerHeader + (s.n + 1) * kBytesPerRow));
  out += std::to_string(dump_rows_per_frame(s)) + "\n";
  out += "Lattice=\"" + format_number(s.width) + " 0 0 0 " + format_number(cell_height) + " 0 0 0 " +
         format_number(s.diameter) + "\"";
  out += " Properties=species:S:1:id:I:1:pos:R:3:vel:R:3:speed:R:1:radius:R:1";
  out += " Time=" + format_number(e.time_offset() + time) + " tau=" + format_number(e.tau());
  if (piston) out += " piston_Z=" + format_number(piston_z) + " piston_V=" + format_number(piston_v);
  out += piston ? " pbc=\"T F F\"\n" : " pbc=\"T T F\"\n";
  for (int i = 0; i < s.n; ++i) {
    double x, z, vx, vz;
    e.disk_at(i, time, x, z, vx, vz);
    x = wrap_periodic(x, s.width);  // a disk past x = W before its crossing event
    if (!piston) z -= s.height * std::floor(z / s.height);
    append_row(out, kDiskSpecies, i, x, z, vx, vz, 0.5 * s.diameter);
  }
  if (piston) append_row(out, kPistonSpecies, s.n, 0.5 * s.width, piston_z, 0, piston_v, 0.5 * s.diameter);
  return out;
}

XyzDump::XyzDump(const SceneParams& scene, std::string path, std::uint64_t frames_done)
    : path_(std::move(path)), part_(path_ + ".part") {
  std::error_code ec;
  const fs::path parent = fs::path(path_).parent_path();
  if (!parent.empty()) make_output_dir(parent.string());
  if (frames_done == 0) {
    file_ = std::fopen(part_.c_str(), "wb");
  } else {
    const long long keep = offset_after_frames(part_, frames_done, dump_rows_per_frame(scene));
    if (keep < 0)
      throw OutputError("trajectory file '" + part_ + "': missing or shorter than the " + std::to_string(frames_done) +
                        " frames the checkpoint has written; cannot resume it");
    fs::resize_file(part_, static_cast<std::uintmax_t>(keep), ec);
    if (ec) throw OutputError("trajectory file '" + part_ + "': " + ec.message());
    file_ = std::fopen(part_.c_str(), "ab");
  }
  if (!file_) throw OutputError("trajectory file '" + part_ + "': cannot open it for writing");
}

XyzDump::~XyzDump() {
  if (file_) std::fclose(file_);
}

void XyzDump::write(const FrameView& view) {
  const std::string frame = xyz_frame(view.engine, view.time);
  if (std::fwrite(frame.data(), 1, frame.size(), file_) != frame.size())
    throw OutputError("trajectory file '" + part_ + "': write failed (disk full?)");
}

void XyzDump::flush() {
  if (std::fflush(file_) != 0) throw OutputError("trajectory file '" + part_ + "': write failed (disk full?)");
}

void XyzDump::finish() {
  const bool ok = std::fflush(file_) == 0 && std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw OutputError("trajectory file '" + part_ + "': write failed (disk full?)");
  std::error_code ec;
  fs::rename(part_, path_, ec);
  if (ec) throw OutputError("trajectory file '" + path_ + "': cannot rename '" + part_ + "' to it: " + ec.message());
}

void XyzDump::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  fs::remove(part_, ec);
}

}  // namespace vp
