// The image module's contract (libsilimp_image.so, io/image/image_module.cpp),
// compiled into the program and the module alike: ABI version and entry
// points. Plumbing.
#pragma once

#include <string>

#include "core/module.hpp"
#include "io/image_file.hpp"

namespace silimp {

// Up by one whenever an entry point's signature or FloatImage changes.
inline constexpr ModuleAbi kImageModuleAbi{"silimp_image", 1};

}  // namespace silimp

// No exception leaves these: kExitOk, kExitBadInput or kExitFailure
// (core/error.hpp), with the message in *error.
// Writes nch channels of w x h floats (`data` interleaved) as `path`,
// stored as `pixelType` (a silimp::PixelType).
SILIMP_MODULE_EXPORT int silimp_image_write(const char* path, int w, int h, int nch, const char* const* names,
                                            const float* data, int pixelType, std::string* error);
SILIMP_MODULE_EXPORT int silimp_image_read(const char* path, silimp::FloatImage* img, std::string* error);
