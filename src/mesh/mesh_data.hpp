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
  std::shared_ptr<const FaceGeometry> faces;  // unit normals and areas
  std::vector<Vec3> vertexNormals;         // outward, unit
  std::optional<MeshCurvature> curvature;  // when asked for
};

// `topology` and `faces` may be given (MeshImportance's) or null (built
// here, with the normals filtered at normalSmoothing: normal_filter.hpp).
// The vertex normals, and so the curvature, follow the face normals.
MeshData prepareMesh(const TriMesh& mesh, std::shared_ptr<const MeshTopology> topology,
                     std::shared_ptr<const FaceGeometry> faces, bool withCurvature, double normalSmoothing = 0.0);

}  // namespace silimp
