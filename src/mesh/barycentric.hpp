// Barycentric coordinates of a point in a triangle of 3-D space: where on a
// mesh a stroke point lies (paper §3 strokes on polygonal models).
#pragma once

#include <cmath>

#include "core/vec.hpp"

namespace silimp {

// Weights (w0, w1, w2), summing to 1, of p's projection onto the plane of
// the triangle abc; (1, 0, 0) for a degenerate triangle.
inline Vec3 barycentricOf(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, d = p - a;
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), det = d11 * d22 - d12 * d12;
  if (!(std::abs(det) > 1e-300)) return {1.0, 0.0, 0.0};
  const double p1 = d.dot(e1), p2 = d.dot(e2);
  const double l1 = (d22 * p1 - d12 * p2) / det, l2 = (d11 * p2 - d12 * p1) / det;
  return {1.0 - l1 - l2, l1, l2};
}

}  // namespace silimp
