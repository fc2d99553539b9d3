// A drawing for a pen plotter: the page in millimetres and, per pen, the
// polylines that pen draws (pen down along each, up between them), in
// plotting order. Plot-ready output (docs/plotting.md); the plotter layer
// reads what render made and writes files a plotter takes as they are.
#pragma once

#include <vector>

#include "core/vec.hpp"
#include "render/drawing.hpp"

namespace silimp {

struct Pen {
  int number = 1;        // the plotter's pen (HPGL "SP n"), 1 .. 8
  double widthMm = 0.3;  // tip width: every line this pen draws is this wide
  Rgb color;
};

// Millimetres on the page: x right, y down, origin at the page's top left
// corner. At least two points.
using PlotPath = std::vector<Vec2>;

struct PenLayer {
  Pen pen;
  std::vector<PlotPath> paths;  // in plotting order
};

struct PenPlot {
  double widthMm = 210.0, heightMm = 297.0;  // the page
  double marginMm = 10.0;                    // nothing is drawn nearer the edge
  std::vector<PenLayer> layers;              // one per pen used, by pen number
};

double pathLength(const PlotPath& path);

// Pen-up travel of paths drawn in this order from `home` (the pen's park
// position), back to it after the last: what ordering shortens.
double penUpTravel(const std::vector<PlotPath>& paths, const Vec2& home);

}  // namespace silimp
