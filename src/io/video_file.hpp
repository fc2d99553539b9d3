// Video files (MP4 with H.264, WebM with VP9, animated GIF and WebP) through FFmpeg's
// libraries, in a module opened only when a video is written (like the
// image module: FFmpeg loads many shared libraries).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace silimp {

enum class VideoFormat { Mp4, Webm, Gif, Webp };

// From the path's extension (.mp4, .webm, .gif, .webp; any case); none otherwise.
std::optional<VideoFormat> videoFormatOf(const std::string& path);

class VideoWriter {
 public:
  // Opens `path` for width x height frames at fps a second. quality in
  // [0, 100]: the encoder's constant-quality level (75: visually clean line
  // art); colour false: a GIF may be grey only. Throws ModuleError when the
  // video module cannot be loaded, InputError naming `path` otherwise.
  VideoWriter(const std::string& path, VideoFormat format, int width, int height, double fps, int quality, bool colour);
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  // Unfinished, the file is left incomplete: write it to a temporary
  // (core/atomic_file.hpp) that a failure removes.
  ~VideoWriter();

  // One frame: height rows of width packed 8-bit RGB pixels.
  void add(std::span<const std::uint8_t> rgb);
  // Flushes the encoder and completes the file.
  void finish();

 private:
  std::string path_;
  int width_ = 0, height_ = 0;
  void* video_ = nullptr;
};

}  // namespace silimp
