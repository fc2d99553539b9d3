// What a pen can do with a stroke of some width: the passes it draws. The
// rule (docs/plotting.md): a stroke w wide drawn with a pen p wide gets a
// centre pass wherever it is drawn at all, and passes at ±j·d (j = 1, 2, …,
// d = max(p, the minimum spacing)) wherever w ≥ 2·j·p, so that the
// ink is within half a pen of the stroke's width. A tapered end is narrower,
// so its outer passes stop short of it; a thin stroke is one pass. Hidden
// lines (the dashed style) become dashes, one path each.
#pragma once

#include <vector>

#include "plotter/page.hpp"
#include "plotter/pen_plot.hpp"
#include "plotter/pens.hpp"
#include "render/style.hpp"
#include "render/visibility.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// The passes of every piece, clipped to the picture's rectangle on the page,
// in the pieces' order (the unoptimised plot): one layer per pen used.
PenPlot penPasses(const std::vector<StrokePiece>& pieces, const std::vector<Stroke>& strokes,
                  const StrokeStyle& style, const PenTable& pens, const PageFit& fit, double minPassSpacingMm);

// The parts of a polyline inside an axis-aligned box (Liang-Barsky per
// segment), as separate polylines.
std::vector<PlotPath> clipToBox(const PlotPath& path, const Vec2& lo, const Vec2& hi);

}  // namespace silimp
