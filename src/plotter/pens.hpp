// Which pen draws which stroke kind, and what each pen is (its number, tip
// width and colour). Defaults: outlines with a 0.5 mm pen, importance
// strokes with a 0.3 mm one, shading and hidden lines each on a pen of their
// own, so a plotter user can load four pens, or one pen four times.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "plotter/pen_plot.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

struct PenTable {
  std::vector<Pen> pens;                      // by number, no two alike
  std::array<int, kStrokeKindCount> kindPen;  // pen number per StrokeKind
  int hiddenPen = 4;                          // dashed hidden lines (--hidden dashed)
  const Pen& pen(int number) const;           // InputError when there is no such pen
};

// 1: black 0.5 mm (silhouettes, boundaries, creases); 2: black 0.3 mm
// (isoclines, lines of curvature, iso-parametric lines); 3: dark grey 0.3 mm
// (shading strokes, orthoclines); 4: grey 0.3 mm (hidden lines).
PenTable defaultPens();

// "N:WIDTH[:#RRGGBB]" (width in mm, e.g. "2:0.25:#1f4e9c"): sets or adds pen N.
void setPen(PenTable& table, const std::string& spec);
// "KIND=N,KIND=N,..." with the stroke kinds' names and "hidden": which pen
// draws them (pens not defined get the 0.3 mm black of pen 2).
void mapPens(PenTable& table, const std::string& spec);

}  // namespace silimp
