// Bounding boxes and normal cones of NURBS patches (convex hull property and
// a cone around the normals of a Bézier patch). Used to skip silhouette
// search where no silhouette can be (paper §2 Theorem 2: a patch holds a
// silhouette from V only if V is orthogonal to one of its normals).
#pragma once

#include <vector>

#include "nurbs/patch_bounds.hpp"
#include "nurbs/refine.hpp"

namespace silimp {

// A conservative normal cone of a Bézier patch from the control net of
// S_u x S_v (computed from the hodographs' Bézier forms; weights handled
// through the homogeneous form's sign-definite numerator).
NormalCone normalCone(const NurbsSurface& bezierPatch);

// Bounds and cones per Bézier patch of s (NurbsSurface::patches()).
std::vector<PatchBounds> patchBounds(const NurbsSurface& s);

}  // namespace silimp
