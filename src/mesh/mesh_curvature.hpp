// Per-vertex principal curvatures and directions of a triangle mesh
// (Rusinkiewicz 2004), for curvature-line strokes and the intrinsic
// importance density on meshes (paper §2.2–3; docs/importance.md, docs/strokes.md).
#pragma once

#include <vector>

#include "mesh/mesh_normals.hpp"

namespace silimp {

// Sign convention as nurbs/differential.hpp: the normal curvature along a
// unit tangent t is kappa(t) = -dN(t).t = S''.N, so a convex closed surface
// with outward normals has k <= 0 (a sphere of radius r: k1 = k2 = -1/r).
struct MeshCurvature {
  std::vector<double> k1, k2;    // k1 >= k2
  std::vector<Vec3> dir1, dir2;  // unit, orthogonal to the vertex normal and to each other
};

// Rusinkiewicz, "Estimating curvatures and their derivatives on triangle
// meshes" (3DPVT 2004): per triangle, the second fundamental form
// II = [[e, f], [f, g]] in an orthonormal frame (u, v) of its plane is the
// least-squares solution over its three edges e_i of
//     II (e_i.u, e_i.v)^T = ((N_j - N_i).u, (N_j - N_i).v)^T
// (N_i, N_j the vertex normals at the edge's ends: the normal's derivative
// along the edge). Each vertex then averages the tensors of its triangles,
// re-expressed in its own tangent frame (rotated into each triangle's plane
// about N_vertex x N_face), weighted by its Voronoi area in the triangle
// (Meyer et al. 2003, mixed areas for obtuse triangles). The eigenvalues of
// the average are the principal curvatures. Degenerate triangles are skipped;
// a vertex with none left gets zero curvature. Vertex normals must be the
// outward unit normals (vertexNormals).
MeshCurvature meshCurvature(const TriMesh& mesh, const MeshTopology& topo, const FaceGeometry& faces,
                            const std::vector<Vec3>& vertexNormals);

}  // namespace silimp
