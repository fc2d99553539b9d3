// Bilateral filtering of a mesh's face normals (Zheng, Fu, Au and Tai 2011),
// so that scan noise does not count as silhouette importance (Theorem 1
// reads dihedral angles) nor bend isoclines into small loops, while creases
// survive: a neighbour's normal counts less the more it differs.
#pragma once

#include "mesh/mesh_normals.hpp"
#include "mesh/mesh_topology.hpp"
#include "mesh/trimesh.hpp"

namespace silimp {

// Range of the filter: normals differing by |n_i - n_j| = this weigh
// exp(-1/2) as much as equal ones; a 30 degree crease (0.52) keeps about a
// tenth of its weight, scan noise of 10 degrees (0.17) four fifths.
inline constexpr double kNormalRange = 0.25;
// Beyond three ranges (a 44 degree crease) a neighbour weighs nothing, not a
// Gaussian's tail: a plane between creases keeps its one normal exactly, so
// no field is traced across it from rounding noise.
inline constexpr double kNormalCut = 3.0 * kNormalRange;

// Each pass replaces n_i by the normalised sum over the faces j sharing a
// vertex with i (and i itself) of A_j W_s(|c_i - c_j|) W_r(|n_i - n_j|) n_j,
// with Gaussian weights: W_s of width the mean edge length, W_r of width
// kNormalRange (cut at kNormalCut); c are centroids, A areas. Repeated passes diffuse like one
// Gaussian of width sqrt(passes) edge lengths, so `scale` (in mean edge
// lengths) takes ceil(scale^2) passes. Degenerate faces (zero normal) stay
// zero and are nobody's neighbour; scale <= 0 returns the normals as they
// are. Parallel, thread-count independent.
std::vector<Vec3> filteredFaceNormals(const TriMesh& mesh, const MeshTopology& topo, const FaceGeometry& faces,
                                      double scale);

// faceGeometry with the normals filtered at `scale` (areas unchanged).
FaceGeometry smoothedFaceGeometry(const TriMesh& mesh, const MeshTopology& topo, double scale);

}  // namespace silimp
