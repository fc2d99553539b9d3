// Raster image files (EXR, TIFF, PNG, ...) through OpenImageIO, which lives in
// a module opened on first use (it loads ~260 libraries, ~0.4 s). Used for
// importance maps (paper §3: "an importance texture map usable by any renderer").
#pragma once

#include <string>
#include <vector>

namespace silimp {

struct FloatImage {
  int width = 0, height = 0;
  std::vector<std::string> channels;  // names, e.g. {"R"} or {"paper", "exact", "intrinsic", "mask"}
  std::vector<float> pixels;          // row-major from the top row, channels interleaved
};

// How values are stored: float (EXR, TIFF), half (EXR) or 16-bit integer
// (PNG, TIFF; values clamped to [0, 1]). Auto picks by extension: .exr and
// .tif/.tiff -> float, .png -> uint16.
enum class PixelType { Auto, Float, Half, UInt16 };

// Writes atomically (temporary file, then rename). Throws InputError naming
// the file when the format or the write fails.
void writeImageFile(const std::string& path, const FloatImage& image, PixelType type = PixelType::Auto);
FloatImage readImageFile(const std::string& path);

}  // namespace silimp
