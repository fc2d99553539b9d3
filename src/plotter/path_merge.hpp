// Paths of one pen whose ends meet joined into longer paths, reversing as
// needed, so the pen stays down across the join.
#pragma once

#include <vector>

#include "plotter/pen_plot.hpp"

namespace silimp {

// Joins paths end to end wherever an end lies within `tolerance` of another
// path's end (nearest first; a path closes on itself only as a loop, never
// joins twice at one end). Returns the number of joins made. Deterministic:
// the result depends only on the input order.
int mergePaths(std::vector<PlotPath>& paths, double tolerance);

}  // namespace silimp
