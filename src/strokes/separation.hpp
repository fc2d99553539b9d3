// Even stroke spacing (Style::separation): strokes end where they come within
// a distance of strokes accepted before them, in seed order, so the result
// does not depend on scheduling. Plumbing for paper §3's stroke selection.
#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "strokes/surface_tracer.hpp"

namespace silimp {

// Accepted stroke samples in a 3-D hash grid with cells of the query radius.
class SampleGrid {
 public:
  explicit SampleGrid(double radius);
  // True when some stored sample is closer than the radius to p.
  bool near(const Vec3& p) const;
  // Stores the polyline's vertices and points between them at spacing
  // <= radius / 2 (so a point within 3/4 radius of a segment is near).
  void addPolyline(std::span<const StrokeVertex> points);

 private:
  std::int64_t key(const Vec3& p, int dx = 0, int dy = 0, int dz = 0) const;
  void add(const Vec3& p);
  double r_;
  std::unordered_map<std::int64_t, std::vector<Vec3>> cells_;
};

// In order: each stroke keeps the vertices from its seed outwards up to the
// first one near an earlier kept stroke; a stroke whose seed is near one,
// or that keeps fewer than two vertices, is emptied. The kept parts join
// the grid one stroke at a time (a stroke does not stop itself).
void separateStrokes(std::vector<TracedStroke>& strokes, double radius);

}  // namespace silimp
