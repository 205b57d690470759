// PNG output through libpng: single images (atomically: temporary file, then rename) and a
// numbered frame sequence compressed on worker threads.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "render/bounded_queue.hpp"
#include "render/image.hpp"

namespace vp::render {

// Writes an RGB PNG; throws vp::OutputError (core/measure/atomic_file.hpp) naming the file.
void write_png(const std::string& path, const Image& image, int compression_level = 3);

// Reads an 8-bit RGB or RGBA PNG (tests, golden images); throws OutputError.
Image read_png(const std::string& path, int* channels = nullptr);

class PngSequenceWriter {
 public:
  // frame_000000.png, frame_000001.png, ... in dir (created), on `threads` workers.
  PngSequenceWriter(const std::string& dir, int threads);
  ~PngSequenceWriter();
  void push(Image image);  // frames in order; rethrows a worker's error
  void finish();           // waits for every frame; rethrows a worker's error
  static std::string frame_name(std::uint64_t index);

 private:
  void check();
  std::string dir_;
  BoundedQueue<std::pair<std::uint64_t, Image>> queue_;
  std::vector<std::thread> workers_;
  std::uint64_t next_ = 0;
  std::mutex error_mutex_;
  std::exception_ptr error_;
  bool finished_ = false;
};

}  // namespace vp::render
