#include "render/video_writer.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "core/measure/atomic_file.hpp"

namespace vp::render {

namespace fs = std::filesystem;

namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

struct VideoWriter::Encoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::int64_t next_pts = 0;
  bool header_written = false;
  std::string path;

  ~Encoder() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  void fail(const std::string& what, int code) {
    throw OutputError("video '" + path + "': " + what + (code ? ": " + av_error(code) : std::string()));
  }

  void open(const std::string& tmp, const VideoOptions& o) {
    av_log_set_level(AV_LOG_ERROR);  // no encoder statistics on stderr: errors come back as exceptions
    int r = avformat_alloc_output_context2(&format, nullptr, "mp4", tmp.c_str());
    if (r < 0 || !format) fail("cannot set up the MP4 container", r);
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (!h264) h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (!h264) fail("no H.264 encoder in this libavcodec", 0);
    stream = avformat_new_stream(format, nullptr);
    codec = avcodec_alloc_context3(h264);
    if (!stream || !codec) fail("out of memory", 0);
    codec->width = o.width;
    codec->height = o.height;
    codec->pix_fmt = AV_PIX_FMT_YUV420P;
    codec->time_base = AVRational{1, o.fps};
    codec->framerate = AVRational{o.fps, 1};
    codec->gop_size = 2 * o.fps;
    codec->thread_count = 1;  // one encoder thread: drawing and simulation use the other core
    if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* opts = nullptr;
    av_dict_set(&opts, "preset", o.preset.c_str(), 0);
    av_dict_set(&opts, "crf", std::to_string(o.crf).c_str(), 0);
    r = avcodec_open2(codec, h264, &opts);
    av_dict_free(&opts);
    if (r < 0) fail("cannot open the H.264 encoder", r);
    r = avcodec_parameters_from_context(stream->codecpar, codec);
    if (r < 0) fail("cannot set the stream parameters", r);
    stream->time_base = codec->time_base;
    r = avio_open(&format->pb, tmp.c_str(), AVIO_FLAG_WRITE);
    if (r < 0) fail("cannot open the file", r);
    r = avformat_write_header(format, nullptr);
    if (r < 0) fail("cannot write the MP4 header", r);
    header_written = true;
    frame = av_frame_alloc();
    packet = av_packet_alloc();
    if (!frame || !packet) fail("out of memory", 0);
    frame->format = codec->pix_fmt;
    frame->width = o.width;
    frame->height = o.height;
    r = av_frame_get_buffer(frame, 0);
    if (r < 0) fail("cannot allocate a frame", r);
    sws = sws_getContext(o.width, o.height, AV_PIX_FMT_RGB24, o.width, o.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                         nullptr, nullptr, nullptr);
    if (!sws) fail("cannot set up the colour conversion", 0);
  }

  void drain() {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) fail("encoding failed", r);
      // one frame per packet: set its duration before rescaling, or the file ends a frame short
      packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(format, packet);
      av_packet_unref(packet);
      if (w < 0) fail("cannot write a packet", w);
    }
  }

  void encode(const Image& image) {
    int r = av_frame_make_writable(frame);
    if (r < 0) fail("cannot write a frame", r);
    const std::uint8_t* src[1] = {image.rgb.data()};
    const int stride[1] = {3 * image.width};
    sws_scale(sws, src, stride, 0, image.height, frame->data, frame->linesize);
    frame->pts = next_pts++;
    r = avcodec_send_frame(codec, frame);
    if (r < 0) fail("encoding failed", r);
    drain();
  }

  void close() {
    const int r = avcodec_send_frame(codec, nullptr);
    if (r < 0) fail("encoding failed", r);
    drain();
    const int t = av_write_trailer(format);
    if (t < 0) fail("cannot write the MP4 trailer", t);
    avio_closep(&format->pb);
  }
};

VideoWriter::VideoWriter(const std::string& path, const VideoOptions& options)
    : path_(path), encoder_(std::make_unique<Encoder>()) {
  if (options.width % 2 || options.height % 2 || options.width < 16 || options.height < 16)
    throw OutputError("--size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                      ": H.264 needs even sizes of at least 16");
  const fs::path p(path);
  tmp_ = (p.parent_path() /
          ("." + p.filename().string() + ".tmp" + std::to_string(static_cast<long>(::getpid())) + ".mp4"))
             .string();
  encoder_->path = path;
  try {
    encoder_->open(tmp_, options);
  } catch (...) {
    encoder_.reset();
    std::remove(tmp_.c_str());
    throw;
  }
  worker_ = std::thread([this] {
    while (auto image = queue_.pop()) {
      try {
        encoder_->encode(*image);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (!error_) error_ = std::current_exception();
        queue_.close();
      }
    }
  });
}

VideoWriter::~VideoWriter() {
  queue_.close();
  if (worker_.joinable()) worker_.join();
  if (!finished_) {
    encoder_.reset();
    std::remove(tmp_.c_str());
  }
}

void VideoWriter::check() {
  std::lock_guard<std::mutex> lock(error_mutex_);
  if (error_) std::rethrow_exception(error_);
}

void VideoWriter::push(Image image) {
  check();
  queue_.push(std::move(image));
}

void VideoWriter::finish() {
  queue_.close();
  if (worker_.joinable()) worker_.join();
  check();
  try {
    encoder_->close();
    encoder_.reset();
  } catch (...) {
    encoder_.reset();
    std::remove(tmp_.c_str());
    throw;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw OutputError("cannot write '" + path_ + "'");
  }
  finished_ = true;
}

VideoInfo probe_video(const std::string& path) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0)
    throw OutputError("cannot open video '" + path + "'");
  VideoInfo info;
  if (avformat_find_stream_info(format, nullptr) >= 0) {
    for (unsigned k = 0; k < format->nb_streams; ++k) {
      const AVStream* s = format->streams[k];
      if (s->codecpar->codec_type != AVMEDIA_TYPE_VIDEO) continue;
      info.width = s->codecpar->width;
      info.height = s->codecpar->height;
      info.codec = avcodec_get_name(s->codecpar->codec_id);
      info.fps = av_q2d(s->avg_frame_rate);
      if (s->duration != AV_NOPTS_VALUE) info.duration = s->duration * av_q2d(s->time_base);
      // count the packets: exact, whatever the container's header says
      AVPacket* packet = av_packet_alloc();
      while (av_read_frame(format, packet) >= 0) {
        if (packet->stream_index == static_cast<int>(k)) ++info.frames;
        av_packet_unref(packet);
      }
      av_packet_free(&packet);
      break;
    }
  }
  avformat_close_input(&format);
  return info;
}

}  // namespace vp::render
