// Theorem 1 (paper §2.1) on triangle meshes: the probability alpha/pi that an
// edge is a silhouette from a random view, and triangle and vertex importance.
#pragma once

#include <memory>
#include <span>

#include "importance/scene_importance.hpp"
#include "mesh/mesh_normals.hpp"
#include "mesh/mesh_topology.hpp"
#include "mesh/trimesh.hpp"

namespace silimp {

// Theorem 1: alpha / pi, alpha the angle between two outward face normals
// of any (non-zero) length, in the robust form atan2(|n1 x n2|, n1.n2).
inline double dihedralProbability(const Vec3& n1, const Vec3& n2) { return angleBetween(n1, n2) / M_PI; }

// An edge shared by k >= 2 faces. Every face contains the edge, so every
// normal lies in the plane orthogonal to it; a random V enters only through
// its projection there, whose angle phi is uniform. All faces agree in the
// sign of V.N_i iff phi avoids the half-circles of the normals' "sign
// changes": with L the smallest arc holding all normals (L < pi) the
// directions giving all one sign fill 2 (pi - L) of the 2 pi, so
//   P(silhouette) = L / pi,  and 1 when no arc shorter than pi holds them.
// Zero normals are ignored; fewer than two non-zero ones give 0.
double fanProbability(std::span<const Vec3> normals, const Vec3& edgeDirection);

// Per edge of `topo`: out[e] = the probability above, informative[e] = 1
// when at least two faces with a non-zero normal meet there. Boundary edges
// (one face) and edges whose other faces are degenerate get 0 and are not
// informative. faceNormals of any length (FaceGeometry's unit ones; zero for
// degenerate triangles). Parallel, thread-count independent.
void edgeImportance(const TriMesh& mesh, const MeshTopology& topo, std::span<const Vec3> faceNormals,
                    std::span<float> out, std::span<std::uint8_t> informative);

// Edges, triangles (average or maximum over the triangle's informative
// edges; 0 if it has none) and vertices (average of the informative incident
// edges weighted by their length). The normalised arrays and seed weights
// are left empty: normalizeMesh fills them. The face normals and areas are
// computed here once and kept (MeshImportance::faces) for the later stages;
// normalSmoothing > 0 filters the normals first (smoothedFaceGeometry, in
// mean edge lengths), so the angles are those of the filtered normals.
MeshImportance meshImportance(const TriMesh& mesh, std::shared_ptr<const MeshTopology> topo, TriangleRule rule,
                              double normalSmoothing = 0.0);
MeshImportance meshImportance(const TriMesh& mesh, TriangleRule rule = TriangleRule::Average,
                              double normalSmoothing = 0.0);

// Divides by `normalizer` (clamped to [0, 1]; 0 gives all zeros) and sets
// seedWeight = triangleNormalized x triangle area.
void normalizeMesh(MeshImportance& m, double normalizer);

}  // namespace silimp
