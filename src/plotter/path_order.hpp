// The order (and direction) in which one pen draws its paths, chosen to
// shorten pen-up travel: greedy nearest neighbour from a spatial index, then
// 2-opt and Or-opt moves within a work budget. The budget counts evaluated
// moves, not seconds, so the result does not depend on the machine.
#pragma once

#include <cstdint>
#include <vector>

#include "plotter/pen_plot.hpp"

namespace silimp {

struct OrderOptions {
  // Improvement moves evaluated at most, per path (so the work grows
  // linearly with the path count); 0: greedy order only.
  std::int64_t movesPerPath = 200;
  int neighbours = 8;  // candidate ends per end considered by the moves
};

// Reorders `paths` in place, reversing any of them, to shorten
// penUpTravel(paths, home). Never lengthens it; deterministic.
void orderPaths(std::vector<PlotPath>& paths, const Vec2& home, const OrderOptions& options = {});

}  // namespace silimp
