// Where a stroke that leaves a face through its boundary goes on: across a
// smooth join onto the neighbouring face, found from the prepared scene's
// face adjacency (paper §3: strokes grown by marching on the surface, which
// does not end where one patch meets the next).
#pragma once

#include <optional>
#include <vector>

#include "nurbs/segment_grid.hpp"
#include "prepared/prepared_scene.hpp"

namespace silimp {

// The point on the other side of a seam.
struct SeamEntry {
  PartId part;
  Vec2 uv = Vec2::Zero();
};

// The faces' edges of a prepared scene, indexed by face, for finding what
// lies across a boundary point.
class SeamIndex {
 public:
  explicit SeamIndex(const PreparedScene& scene);
  // The face across the boundary point uv of `from`, when the two meet there
  // smoothly: their outward normals within `creaseAngleDegrees` (creases and
  // open boundaries stop strokes). The point across is the nearest point of
  // the neighbour's edge.
  std::optional<SeamEntry> across(const SurfacePart& from, const Vec2& uv, double creaseAngleDegrees) const;

 private:
  const PreparedScene& scene_;
  // Per part: the pieces of its edges that have a face across, as (index
  // into its object's edges, piece), within reach of tolerance_.
  std::vector<SegmentGrid> piecesOfPart_;
  double tolerance_ = 0.0;
};

}  // namespace silimp
