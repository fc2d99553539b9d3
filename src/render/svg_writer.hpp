// SVG text of a Drawing: one <g id="kind"> per stroke kind, paths as `d`
// strings with coordinates rounded to 0.01 px. Written by hand because
// Cairo's SVG surface cannot name groups. Plumbing (output of paper §4).
#pragma once

#include <string>

#include "render/drawing.hpp"

namespace silimp {

// An SVG colour, #rrggbb, each channel clamped to [0, 1] and rounded.
std::string svgColour(const Rgb& c);

// The whole document. Deterministic: equal drawings give equal bytes.
std::string svgDocument(const Drawing& drawing);

// Writes svgDocument(drawing) to path atomically (core/atomic_file.hpp).
void writeSvg(const Drawing& drawing, const std::string& path);

}  // namespace silimp
