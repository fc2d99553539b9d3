// Face normals and areas, and angle-weighted vertex normals of a triangle
// mesh: the normals of Theorem 1 (paper §2.1) and of mesh silhouettes (§4).
#pragma once

#include <cmath>
#include <vector>

#include "mesh/mesh_topology.hpp"
#include "mesh/trimesh.hpp"

namespace silimp {

struct FaceGeometry {
  std::vector<Vec3> normals;   // unit (b - a) x (c - a); zero for degenerate triangles
  std::vector<double> areas;   // |(b - a) x (c - a)| / 2
};

FaceGeometry faceGeometry(const TriMesh& mesh);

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

// Interior angles of triangle t at its corners 0, 1, 2 (radians; zero for
// a degenerate corner).
Vec3 cornerAngles(const TriMesh& mesh, int t);

// Angle-weighted vertex normals (Thürmer & Wüthrich 1998): the sum over the
// triangles at v of (corner angle at v) x (unit face normal), normalised.
// Independent of how a flat region is triangulated. Vertices with no
// non-degenerate triangle (isolated ones) get (0, 0, 1), so the result is
// always unit length and never NaN.
std::vector<Vec3> vertexNormals(const TriMesh& mesh, const MeshTopology& topo, const FaceGeometry& faces);

}  // namespace silimp
