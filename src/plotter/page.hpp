// The physical page a plot goes on: its size and orientation, the margins,
// and how the picture (in output pixels) is fitted into what the margins
// leave, keeping its proportions.
#pragma once

#include <string>

#include "core/vec.hpp"

namespace silimp {

enum class Orientation { Auto, Portrait, Landscape };

struct PageSpec {
  double widthMm = 210.0, heightMm = 297.0;  // as named (portrait for the ISO and US sizes)
  Orientation orientation = Orientation::Auto;
  double marginMm = 15.0;
};

// "a3", "a4", "a5", "a6", "letter", "legal", "tabloid" (any case), or
// "WxHmm" / "WxHin" ("300x200mm"). InputError naming the option otherwise.
PageSpec parsePage(const std::string& name);

// Picture pixels to page millimetres: p_mm = offset + scale * p_px.
struct PageFit {
  double widthMm = 0, heightMm = 0;  // the page as placed (after orientation)
  double marginMm = 0;
  double scale = 1;                  // millimetres per pixel
  Vec2 offset = Vec2::Zero();        // where the picture's top left corner lands
  Vec2 pictureMm = Vec2::Zero();     // the picture's size on the page
  Vec2 toPage(const Vec2& px) const { return offset + scale * px; }
};

// The picture scaled to the largest size that fits within the margins,
// centred. Auto orientation turns the page to match the picture's shape.
// InputError when the margins leave no room.
PageFit fitPage(const PageSpec& page, int pictureWidth, int pictureHeight);

}  // namespace silimp
