// Binary archives for checkpoints: plain values and vectors of them, written byte for byte
// (doubles included, so a resumed run continues bit-identically), read back with bounds
// checks. One `serialize(Archive&)` per class lists its state once for both directions.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace vp {

// A checkpoint that cannot be used (truncated, corrupted, other version or scene).
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ArchiveWriter {
 public:
  static constexpr bool reading = false;
  void io(bool v) { io(static_cast<std::uint8_t>(v ? 1 : 0)); }
  template <class T>
  void io(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void io(const std::vector<T>& v) {
    io(static_cast<std::uint64_t>(v.size()));
    if constexpr (std::is_trivially_copyable<T>::value) {
      if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const auto& x : v) io(x);
    }
  }
  void io(const std::string& s) {
    io(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ArchiveReader {
 public:
  static constexpr bool reading = true;
  ArchiveReader(const char* data, std::size_t size) : p_(data), end_(data + size) {}
  // A bool is one byte that must be 0 or 1: any other value would be undefined behaviour.
  void io(bool& v) {
    std::uint8_t b = 0;
    io(b);
    if (b > 1) throw CheckpointError("corrupted flag");
    v = b != 0;
  }
  template <class T>
  void io(T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    static_assert(!std::is_same<T, bool>::value, "bools go through io(bool&)");
    need(sizeof(T));
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
  }
  template <class T>
  void io(std::vector<T>& v) {
    std::uint64_t n = 0;
    io(n);
    if constexpr (std::is_trivially_copyable<T>::value) {
      if (n > static_cast<std::uint64_t>(end_ - p_) / (sizeof(T) ? sizeof(T) : 1)) throw CheckpointError("truncated");
      v.resize(n);
      if (n) std::memcpy(v.data(), p_, n * sizeof(T));
      p_ += n * sizeof(T);
    } else {
      if (n > static_cast<std::uint64_t>(end_ - p_)) throw CheckpointError("truncated");
      v.clear();
      v.resize(n);
      for (auto& x : v) io(x);
    }
  }
  void io(std::string& s) {
    std::uint64_t n = 0;
    io(n);
    need(n);
    s.assign(p_, n);
    p_ += n;
  }
  bool done() const { return p_ == end_; }

 private:
  void need(std::uint64_t n) {
    if (n > static_cast<std::uint64_t>(end_ - p_)) throw CheckpointError("truncated");
  }
  const char* p_;
  const char* end_;
};

}  // namespace vp
