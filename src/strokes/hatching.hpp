// Hatching: tone on faces where the cosine shading field degenerates. On a
// planar face N is constant, so N.L has no level sets and orthoclines are
// undefined; such a face gets parallel lines instead, level sets of a
// world-linear function, spaced by its tone and crossed by a second family
// where it is dark, cut at the trim. The levels are fixed in the world, so
// the lines stay put from view to view and line up across coplanar faces.
#pragma once

#include <optional>
#include <vector>

#include "nurbs/face.hpp"
#include "nurbs/tessellate.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// The face's outward normal where every vertex normal of its tessellation
// is within `degrees` of it (a planar face); none otherwise.
std::optional<Vec3> flatNormal(const FaceTessellation& tessellation, double degrees = 0.5);

struct HatchOptions {
  double spacing = 1.0;     // between lines at full tone (3-D units); at tone t, spacing / t
  double crossAbove = 0.6;  // tones above this add the crossing family (each family then at half the density)
  Vec3 light = Vec3::UnitZ();  // lines run along the light's direction in the face's plane
  Vec3 up = Vec3::UnitZ();     // ... or, with the light square to the face, along up x N
};

// The hatching lines of a planar face at tone `tone` (in [0, 1]) from its
// tessellation: each level plane is cut with the triangles and the pieces
// chained; where a triangle crosses the trim, the line is cut at the trim.
// Each vertex is on the surface at its (u, v), with the face's normal.
std::vector<std::vector<StrokeVertex>> hatchFace(const Face& face, const FaceTessellation& tessellation,
                                                 const Vec3& normal, double tone, const HatchOptions& options);

}  // namespace silimp
