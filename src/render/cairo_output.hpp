// PDF and anti-aliased PNG of a Drawing through Cairo (the same groups and
// paths as the SVG). Plumbing (output of paper §4).
#pragma once

#include <string>

#include "render/drawing.hpp"

namespace silimp {

enum class PictureFormat { Svg, Pdf, Png };

// From the path's extension (.svg, .pdf, .png; any case); InputError otherwise.
PictureFormat pictureFormatOf(const std::string& path);

// One pixel is one PDF point. PDFs carry a fixed creation date, so equal
// drawings give equal files. Written atomically (core/atomic_file.hpp).
void writePdf(const Drawing& drawing, const std::string& path);
void writePng(const Drawing& drawing, const std::string& path);

// Any of the three, by extension.
void writeDrawing(const Drawing& drawing, const std::string& path);

}  // namespace silimp
