// Boxes and normal cones of the pieces of a smooth surface: where a
// silhouette cannot be (paper §2 Theorem 2: a patch holds a silhouette from
// V only if V is orthogonal to one of its normals), and how finely to look.
#pragma once

#include <cmath>

#include "core/vec.hpp"
#include "nurbs/domain.hpp"

namespace silimp {

// A cone of directions: every normal n satisfies angle(n, axis) <= halfAngle.
// halfAngle >= pi/2 means the cone says nothing.
struct NormalCone {
  Vec3 axis = Vec3::UnitZ();
  double halfAngle = M_PI;
  // True when some direction in the cone is orthogonal to d (unit).
  bool maySilhouette(const Vec3& d) const;
};

// One piece of a surface (a Bézier patch of a NURBS surface, a patch of a
// subdivision surface's ptex face) over a rectangle of its domain.
struct PatchBounds {
  Domain domain;  // the patch's part of the parameter domain
  Box3 box;       // contains the patch
  NormalCone cone;
};

}  // namespace silimp
