#include "mesh/mesh_reach.hpp"

#include <algorithm>

namespace silimp {

MeshReach::MeshReach(const TriMesh& mesh) : mesh_(&mesh), vertexEdge_(mesh.vertexCount(), 0.0f) {
  for (const Eigen::Vector3i& T : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = T[k], b = T[(k + 1) % 3];
      const float len = static_cast<float>((mesh.positions[a] - mesh.positions[b]).norm());
      vertexEdge_[a] = std::max(vertexEdge_[a], len);
      vertexEdge_[b] = std::max(vertexEdge_[b], len);
    }
}

double MeshReach::of(int t) const {
  if (t < 0 || t >= mesh_->triangleCount()) return 0.0;
  const Eigen::Vector3i& T = mesh_->triangles[t];
  return kReachEdges * std::max({vertexEdge_[T[0]], vertexEdge_[T[1]], vertexEdge_[T[2]]});
}

}  // namespace silimp
