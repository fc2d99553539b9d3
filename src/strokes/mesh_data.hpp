// What the stroke stage reads of a triangle mesh, built once per mesh and
// then shared read-only: adjacency, face and vertex normals, and (on
// request) curvature tensors (paper §3 strokes on polygonal models).
#pragma once

#include <memory>
#include <optional>
#include <span>

#include "mesh/mesh_curvature.hpp"
#include "mesh/mesh_normals.hpp"
#include "mesh/mesh_topology.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

struct MeshData {
  const TriMesh* mesh = nullptr;
  std::shared_ptr<const MeshTopology> topology;
  FaceGeometry faces;
  std::vector<Vec3> vertexNormals;        // outward, unit
  std::optional<MeshCurvature> curvature;  // when asked for
};

// `topology` may be given (e.g. MeshImportance::topology) or null (built here).
MeshData prepareMesh(const TriMesh& mesh, std::shared_ptr<const MeshTopology> topology, bool withCurvature);

// A vertex at barycentric (b0, b1, b2) of triangle t: position, the
// interpolated vertex normal (normalised), uv = (b1, b2), the triangle, and
// the interpolated per-vertex importance when given.
StrokeVertex meshVertex(const MeshData& m, int t, const Vec3& bary, std::span<const float> vertexImportance);
// The same at mesh vertex v (in the first triangle around it).
StrokeVertex meshCornerVertex(const MeshData& m, int v, std::span<const float> vertexImportance);
// The same at fraction s from a to b along the edge (a, b) of triangle t.
StrokeVertex meshEdgeVertex(const MeshData& m, int t, int a, int b, double s, std::span<const float> vertexImportance);

}  // namespace silimp
