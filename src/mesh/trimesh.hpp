// An indexed triangle mesh: the compact core from which every mesh property
// (topology, normals, curvature) is computed once. Paper §2.1 (polygonal models).
#pragma once

#include <vector>

#include "core/vec.hpp"

namespace silimp {

// Plain data, shared read-only (std::shared_ptr<const TriMesh>) once built.
// Triangles run counter-clockwise seen from outside, so (b - a) x (c - a)
// is the outward normal (the OBJ/PLY/STL/OFF convention).
struct TriMesh {
  std::vector<Vec3> positions;
  std::vector<Eigen::Vector3i> triangles;
  // Optional record of the source polygons: polygon k had polygonSizes[k]
  // corners and became the next polygonSizes[k] - 2 triangles, in order.
  // Empty when the source held triangles only.
  std::vector<int> polygonSizes;

  int vertexCount() const { return static_cast<int>(positions.size()); }
  int triangleCount() const { return static_cast<int>(triangles.size()); }
  Box3 bounds() const;
};

// Area of triangle t, |(b - a) x (c - a)| / 2.
inline double triangleArea(const TriMesh& m, std::size_t t) {
  const Eigen::Vector3i& f = m.triangles[t];
  return 0.5 * (m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]).norm();
}

// Throws InputError naming the first problem found (and the element): no
// triangles, a non-finite coordinate, an index out of range or repeated
// within a triangle, polygon sizes that are < 3 or do not add up.
void validateMesh(const TriMesh& mesh);

}  // namespace silimp
