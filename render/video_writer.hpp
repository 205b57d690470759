// MP4/H.264 output in process through libavcodec, libavformat and libswscale. Frames are
// converted and encoded on a worker thread while the next ones are drawn; the file is
// written under a temporary name and renamed when complete, so a failed or interrupted
// encode leaves nothing under the final name.
#pragma once

#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "render/bounded_queue.hpp"
#include "render/image.hpp"

namespace vp::render {

struct VideoOptions {
  int width = 1280, height = 720;  // even
  int fps = 30;
  int crf = 23;  // x264 quality (lower: better, larger)
  std::string preset = "veryfast";
};

class VideoWriter {
 public:
  VideoWriter(const std::string& path, const VideoOptions& options);  // throws OutputError
  ~VideoWriter();                                                     // without finish(): abandons the file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  void push(Image image);  // rethrows the encoder's error
  void finish();           // flushes, writes the trailer, renames; rethrows
  struct Encoder;

 private:
  void check();
  std::string path_, tmp_;
  std::unique_ptr<Encoder> encoder_;
  BoundedQueue<Image> queue_{3};
  std::thread worker_;
  std::mutex error_mutex_;
  std::exception_ptr error_;
  bool finished_ = false;
};

// Frame count and duration (seconds) of a video file, read back with libavformat (tests).
struct VideoInfo {
  long long frames = 0;
  double duration = 0;
  int width = 0, height = 0;
  double fps = 0;
  std::string codec;
};
VideoInfo probe_video(const std::string& path);

}  // namespace vp::render
