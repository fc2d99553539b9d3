// Face normals and areas, and angle-weighted vertex normals of a triangle
// mesh: the normals of Theorem 1 (paper §2.1) and of mesh silhouettes (§4).
#pragma once

#include <vector>

#include "mesh/mesh_topology.hpp"
#include "mesh/trimesh.hpp"

namespace silimp {

struct FaceGeometry {
  std::vector<Vec3> normals;   // unit (b - a) x (c - a); zero for degenerate triangles
  std::vector<double> areas;   // |(b - a) x (c - a)| / 2
};

FaceGeometry faceGeometry(const TriMesh& mesh);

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
