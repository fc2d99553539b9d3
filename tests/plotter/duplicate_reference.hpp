// The reference for ink drawn twice, independent of the plotter's removal:
// dense sample points tested against segments (a plain hash grid only
// narrows which), with the removal's definition spelled out directly.
#pragma once

#include <vector>

#include "plotter/pen_plot.hpp"

namespace silimp::test {

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

struct Sample {
  Vec2 p;
  double s;  // arc length
  Vec2 dir;  // unit direction of the segment it lies on (at a vertex: the one before; zero: none)
};

// The path's vertices and points between them at most `spacing` apart.
std::vector<Sample> samples(const PlotPath& path, double spacing);

// Layers by decreasing pen width, then in their order: the order in which
// ink counts as drawn before other ink.
std::vector<std::size_t> penOrder(const std::vector<PenLayer>& layers);

// The longest stretch of ink (arc length between the first and the last
// sample of a run of covered samples, `spacing` apart) lying within tol of
// ink drawn before it, running the same way (within `angleDeg`, either
// direction; the removal's is 30°): earlier paths in pen order, and the
// path's own ink more than 3 tol back along it (around the loop when it is
// closed: its ends within tol). With `slack` for coordinates rounded in a
// file: ink within tol - slack, a loop's ends within tol + slack.
double longestDuplicate(const std::vector<PenLayer>& layers, double tol, double spacing, double angleDeg = 30.0,
                        double slack = 0.0);

}  // namespace silimp::test
