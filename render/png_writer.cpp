#include "render/png_writer.hpp"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/measure/atomic_file.hpp"

namespace vp::render {

namespace fs = std::filesystem;

namespace {

// libpng reports errors by longjmp: keep that inside one function with nothing to unwind.
bool encode_png(FILE* f, const Image& image, int compression_level) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_compression_level(png, compression_level);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(image.rgb.data() + static_cast<std::size_t>(y) * image.width * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png(const std::string& path, const Image& image, int compression_level) {
  const fs::path final_path(path);
  const std::string tmp = (final_path.parent_path() / ("." + final_path.filename().string() + ".tmp" +
                                                       std::to_string(static_cast<long>(::getpid()))))
                              .string();
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw OutputError("cannot write '" + path + "': " + std::strerror(errno));
  const bool ok = encode_png(f, image, compression_level);
  const int flushed = std::fflush(f);
  const int synced = ok && flushed == 0 ? ::fsync(::fileno(f)) : -1;
  const int closed = std::fclose(f);
  if (!ok || flushed != 0 || synced != 0 || closed != 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw OutputError("cannot write '" + path + "'" + (err ? std::string(": ") + std::strerror(err) : std::string()));
  }
}

Image read_png(const std::string& path, int* channels) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) throw OutputError("cannot read PNG '" + path + "'");
  if (channels) *channels = PNG_IMAGE_PIXEL_CHANNELS(img.format);
  img.format = PNG_FORMAT_RGB;
  Image out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) {
    png_image_free(&img);
    throw OutputError("cannot decode PNG '" + path + "'");
  }
  return out;
}

std::string PngSequenceWriter::frame_name(std::uint64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06llu.png", static_cast<unsigned long long>(index));
  return name;
}

PngSequenceWriter::PngSequenceWriter(const std::string& dir, int threads)
    : dir_(dir), queue_(static_cast<std::size_t>(2 * std::max(threads, 1))) {
  make_output_dir(dir);
  for (int t = 0; t < std::max(threads, 1); ++t)
    workers_.emplace_back([this] {
      while (auto item = queue_.pop()) {
        try {
          write_png(dir_ + "/" + frame_name(item->first), item->second);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex_);
          if (!error_) error_ = std::current_exception();
        }
      }
    });
}

PngSequenceWriter::~PngSequenceWriter() {
  queue_.close();
  for (auto& w : workers_)
    if (w.joinable()) w.join();
}

void PngSequenceWriter::check() {
  std::lock_guard<std::mutex> lock(error_mutex_);
  if (error_) std::rethrow_exception(error_);
}

void PngSequenceWriter::push(Image image) {
  check();
  queue_.push({next_++, std::move(image)});
}

void PngSequenceWriter::finish() {
  if (!finished_) {
    finished_ = true;
    queue_.close();
    for (auto& w : workers_) w.join();
  }
  check();
}

}  // namespace vp::render
