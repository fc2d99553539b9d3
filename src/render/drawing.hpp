// A finished picture as a display list: groups of paths in output pixels,
// one group per stroke kind, that the SVG writer and Cairo draw alike.
// Plumbing (the output side of paper §4).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

struct Rgb {
  double r = 0, g = 0, b = 0;
};
inline Rgb rgbOf(const Vec3& c) { return {c.x(), c.y(), c.z()}; }

// A polyline (stroked with the group's pen, or `width` when > 0) or a closed
// outline (filled with the group's colour, non-zero winding).
struct DrawPath {
  std::vector<Vec2> points;  // output pixels, y down
  double width = 0.0;        // stroked groups: this path's pen width; 0: the group's
  std::optional<Rgb> color;  // this path's colour (the colour of its face); none: the group's
};

struct DrawGroup {
  std::string id;       // the stroke kind ("silhouette", ...) or "hidden-<kind>"
  bool filled = false;  // paths are outlines to fill, not lines to stroke
  Rgb color;
  double width = 1.0;         // stroked groups: default pen width in pixels
  std::vector<double> dash;   // stroked groups: on/off lengths in pixels; empty: solid
  std::vector<DrawPath> paths;
};

struct Drawing {
  int width = 0, height = 0;
  Rgb background{1.0, 1.0, 1.0};
  bool clearBackground = false;  // no background: transparent PNG, SVG and PDF without one
  std::vector<DrawGroup> groups;  // drawn in order (later on top)
  std::size_t pathCount() const;
  std::size_t pointCount() const;
};

// Douglas-Peucker: drops points while the polyline stays within `tolerance`
// of the original (distances in the points' own space; the first and last
// points are kept). Works on any dimension (2-D paths, or x, y, half-width).
template <int D>
std::vector<Eigen::Matrix<double, D, 1>> simplifyPolyline(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                                                          double tolerance);

// Per vertex of a polyline, the left unit normal scaled by the mitre factor
// (capped at 2), so that offsetting every vertex by d times it gives lines
// at distance d from each segment: the one offset used by filled outlines
// and by pen passes.
std::vector<Vec2> mitredNormals(const std::vector<Vec2>& points);

}  // namespace silimp
