// What the later stages read of a triangle mesh, built once per mesh and
// then shared read-only: adjacency, face and vertex normals, and (on
// request) curvature tensors (paper §2.1 Theorem 1, §3 strokes on meshes).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "mesh/mesh_curvature.hpp"
#include "mesh/mesh_normals.hpp"
#include "mesh/mesh_topology.hpp"

namespace silimp {

struct MeshData {
  const TriMesh* mesh = nullptr;
  std::shared_ptr<const MeshTopology> topology;
  FaceGeometry faces;
  std::vector<Vec3> vertexNormals;         // outward, unit
  std::optional<MeshCurvature> curvature;  // when asked for
};

// `topology` may be given (e.g. MeshImportance::topology) or null (built here).
MeshData prepareMesh(const TriMesh& mesh, std::shared_ptr<const MeshTopology> topology, bool withCurvature);

}  // namespace silimp
