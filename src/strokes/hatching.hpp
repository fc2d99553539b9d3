// Hatching: tone on faces where the cosine shading field degenerates. On a
// planar face N is constant, so N.L has no level sets and orthoclines are
// undefined; such a face gets parallel lines instead, level sets of a
// world-linear function, spaced by its tone and crossed by a second family
// where it is dark, cut at the trim. The levels are fixed in the world, so
// the lines stay put from view to view and line up across coplanar faces.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "mesh/flat_regions.hpp"
#include "mesh/mesh_data.hpp"
#include "nurbs/face.hpp"
#include "nurbs/tessellate.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

struct HatchOptions {
  double spacing = 1.0;        // between lines at full tone (3-D units); at tone t, spacing / t
  double crossAbove = 0.6;     // tones above this add the crossing family (each family then at half the density)
  Vec3 light = Vec3::UnitZ();  // lines run along the light's direction in the face's plane
  Vec3 up = Vec3::UnitZ();     // ... or, with the light square to the face, along up x N
};

// The hatching lines of a planar face at tone `tone` (in [0, 1]) from its
// tessellation: each level plane is cut with the triangles and the pieces
// chained; where a triangle crosses the trim, the line is cut at the trim.
// Each vertex is on the surface at its (u, v), with the face's normal.
std::vector<std::vector<StrokeVertex>> hatchFace(const Face& face, const FaceTessellation& tessellation,
                                                 const Vec3& normal, double tone, const HatchOptions& options);

// The hatching of a flat mesh region, as hatchFace does a face's: the same
// levels, fixed in the world, over the region's triangles. Each vertex is on
// a region edge, with the region's normal.
std::vector<std::vector<StrokeVertex>> hatchRegion(const MeshData& mesh, const FlatRegion& region, double tone,
                                                   const HatchOptions& options,
                                                   std::span<const float> vertexImportance);

}  // namespace silimp
