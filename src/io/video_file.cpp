#include "io/video_file.hpp"

#include <stdexcept>

#include "core/error.hpp"
#include "core/module.hpp"
#include "core/path_names.hpp"
#include "io/video_module_abi.hpp"

namespace silimp {
namespace {

template <typename Fn>
Fn symbol(const char* name) {
  return moduleEntry<Fn>(kVideoModuleAbi, name, "video files need FFmpeg's libraries");
}

const char* containerOf(VideoFormat f) {
  switch (f) {
    case VideoFormat::Mp4:
      return "mp4";
    case VideoFormat::Webm:
      return "webm";
    case VideoFormat::Gif:
      return "gif";
    case VideoFormat::Webp:
      return "webp";
  }
  return "mp4";
}

void check(int status, const std::string& path, const std::string& error) {
  if (status == kExitBadInput) throw InputError(path + ": " + error);
  if (status != kExitOk) throw std::runtime_error(path + ": " + error);
}

}  // namespace

std::optional<VideoFormat> videoFormatOf(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".mp4") return VideoFormat::Mp4;
  if (ext == ".webm") return VideoFormat::Webm;
  if (ext == ".gif") return VideoFormat::Gif;
  if (ext == ".webp") return VideoFormat::Webp;
  return std::nullopt;
}

VideoWriter::VideoWriter(const std::string& path, VideoFormat format, int width, int height, double fps, int quality,
                         bool colour)
    : path_(path), width_(width), height_(height) {
  const auto open = symbol<decltype(&silimp_video_open)>("silimp_video_open");
  std::string error;
  check(open(path.c_str(), containerOf(format), width, height, fps, quality, colour ? 1 : 0, &video_, &error), path,
        error);
}

VideoWriter::~VideoWriter() {
  if (!video_) return;
  std::string ignored;
  symbol<decltype(&silimp_video_close)>("silimp_video_close")(video_, 0, &ignored);
}

void VideoWriter::add(std::span<const std::uint8_t> rgb) {
  if (rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw std::invalid_argument("VideoWriter::add: the frame is not width x height RGB pixels");
  std::string error;
  check(symbol<decltype(&silimp_video_frame)>("silimp_video_frame")(video_, rgb.data(), &error), path_, error);
}

void VideoWriter::finish() {
  std::string error;
  void* v = video_;
  video_ = nullptr;
  check(symbol<decltype(&silimp_video_close)>("silimp_video_close")(v, 1, &error), path_, error);
}

}  // namespace silimp
