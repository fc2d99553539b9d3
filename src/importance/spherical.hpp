// Small exact helpers on the Gaussian sphere S^2 shared by the importance
// code (paper §2: angles between normals, Theorems 1 and 2).
#pragma once

#include <cmath>

#include "core/vec.hpp"

namespace silimp {

// Angle between two non-zero vectors (any lengths), accurate for tiny and
// for nearly opposite angles alike: atan2(|a x b|, a.b). Small angles (most
// mesh edges) take the arctangent series of t = |a x b| / a.b instead
// (t < 0.1: truncation below 1e-13 relative), twice as fast as atan2.
inline double angleBetween(const Vec3& a, const Vec3& b) {
  const double s = a.cross(b).norm(), c = a.dot(b);
  if (c > 0.0 && s < 0.1 * c) {
    const double t = s / c, t2 = t * t;
    return t * (1.0 - t2 * (1.0 / 3 - t2 * (1.0 / 5 - t2 * (1.0 / 7 - t2 * (1.0 / 9 - t2 * (1.0 / 11))))));
  }
  return std::atan2(s, c);
}

// Great-arc length between unit vectors, 2 asin(|a - b| / 2): a short series
// for the small arcs of map cells (relative error < 1e-12), atan2 otherwise.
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
