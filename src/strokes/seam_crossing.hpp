// Where a stroke that leaves a face through its boundary goes on: across a
// smooth join onto the neighbouring face, found from the prepared scene's
// face adjacency (paper §3: strokes grown by marching on the surface, which
// does not end where one patch meets the next).
#pragma once

#include <optional>

#include "prepared/prepared_scene.hpp"

namespace silimp {

// The point on the other side of a seam.
struct SeamEntry {
  PartId part;
  Vec2 uv = Vec2::Zero();
};

// The face across the boundary point uv of `from`, when the two meet there
// smoothly: their outward normals within `creaseAngleDegrees` (creases and
// open boundaries stop strokes). The point across is the nearest point of
// the neighbour's edge. Looked up in the part's filed seams
// (SurfacePart::seams).
std::optional<SeamEntry> acrossSeam(const PreparedScene& scene, const SurfacePart& from, const Vec2& uv,
                                    double creaseAngleDegrees);

}  // namespace silimp
