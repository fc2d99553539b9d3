// Small exact helpers on the Gaussian sphere S^2 shared by the importance
// code (paper §2: arcs between normals, Theorems 1 and 2).
#pragma once

#include <cmath>

#include "core/vec.hpp"
#include "mesh/mesh_normals.hpp"

namespace silimp {

// Great-arc length between unit vectors, 2 asin(|a - b| / 2): a short series
// for the small arcs of map cells (relative error < 1e-12), angleBetween
// (mesh/mesh_normals.hpp) otherwise.
inline double arcLength(const Vec3& a, const Vec3& b) {
  const double x = 0.5 * (a - b).norm();
  if (x < 0.1) {
    const double x2 = x * x;
    return 2.0 * x * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0 + x2 * (35.0 / 1152.0)))));
  }
  return angleBetween(a, b);
}

// A unit vector orthogonal to the unit vector n.
inline Vec3 anyOrthogonal(const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(helper).normalized();
}

}  // namespace silimp
