// How far a smooth mesh silhouette may lie from its mesh's own facets that
// cover it, per triangle (paper §4, hidden lines of polygonal models
// through the Z-buffer).
#pragma once

#include <vector>

#include "mesh/trimesh.hpp"

namespace silimp {

// A smooth silhouette of a mesh (the zero of the interpolated N.(C - P))
// lies up to about an edge length from the polygonal contour, on facets
// that may face away or lie behind the neighbouring front-facing facets; a
// ray from such a point to the viewer crosses the own surface within about
// an edge length of it. So on a coarse mesh the own flat facets near the
// outline are no evidence that it is hidden. The reach of triangle t is the
// depth gap up to which the own mesh does not hide a silhouette point on t:
// kReachEdges times the longest edge at t's corners. Other objects, and the
// own mesh farther away (a leg behind a leg), hide it as before.
class MeshReach {
 public:
  static constexpr double kReachEdges = 2.0;

  // Linear in the mesh size.
  explicit MeshReach(const TriMesh& mesh);

  // The reach of triangle t (0 when t is not a triangle of the mesh).
  double of(int t) const;

 private:
  const TriMesh* mesh_;
  std::vector<float> vertexEdge_;  // per vertex, the longest edge at it
};

}  // namespace silimp
