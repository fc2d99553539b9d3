// The video module's contract (libsilimp_video.so, io/video/video_module.cpp,
// FFmpeg's libraries), compiled into the program and the module alike: ABI
// version and entry points. Plumbing.
#pragma once

#include <cstdint>
#include <string>

#include "core/module.hpp"

namespace silimp {

// Up by one whenever an entry point's signature changes.
inline constexpr ModuleAbi kVideoModuleAbi{"silimp_video", 1};

}  // namespace silimp

// No exception leaves these: kExitOk, kExitBadInput or kExitFailure
// (core/error.hpp), with the message in *error.
// Opens `path` for a video in `container` ("mp4": H.264, "webm": VP9, "gif",
// "webp": animated WebP)
// of w x h pixels at fps frames a second. quality in [0, 100] sets the
// encoder's constant-quality level; colour 0 lets a GIF be grey only.
SILIMP_MODULE_EXPORT int silimp_video_open(const char* path, const char* container, int w, int h, double fps,
                                           int quality, int colour, void** video, std::string* error);
// Encodes one frame: h rows of w packed 8-bit RGB pixels.
SILIMP_MODULE_EXPORT int silimp_video_frame(void* video, const std::uint8_t* rgb, std::string* error);
// finish != 0: flushes the encoder and writes the file's trailer; either way
// closes the file and frees the video.
SILIMP_MODULE_EXPORT int silimp_video_close(void* video, int finish, std::string* error);
