#include "strokes/mesh_data.hpp"

#include <algorithm>

namespace silimp {

MeshData prepareMesh(const TriMesh& mesh, std::shared_ptr<const MeshTopology> topology, bool withCurvature) {
  MeshData m;
  m.mesh = &mesh;
  m.topology = topology ? std::move(topology) : std::make_shared<const MeshTopology>(buildTopology(mesh));
  m.faces = faceGeometry(mesh);
  m.vertexNormals = vertexNormals(mesh, *m.topology, m.faces);
  if (withCurvature) m.curvature = meshCurvature(mesh, *m.topology, m.faces, m.vertexNormals);
  return m;
}

StrokeVertex meshVertex(const MeshData& m, int t, const Vec3& b, std::span<const float> vertexImportance) {
  const Eigen::Vector3i& tri = m.mesh->triangles[t];
  StrokeVertex v;
  v.p = Vec3::Zero();
  Vec3 n = Vec3::Zero();
  double imp = 0.0;
  for (int k = 0; k < 3; ++k) {
    v.p += b[k] * m.mesh->positions[tri[k]];
    n += b[k] * m.vertexNormals[tri[k]];
    if (!vertexImportance.empty()) imp += b[k] * vertexImportance[tri[k]];
  }
  const double len = n.norm();
  v.n = len > 0.0 ? Vec3(n / len) : (m.faces.normals[t].squaredNorm() > 0.0 ? m.faces.normals[t] : Vec3::UnitZ());
  v.uv = Vec2(b[1], b[2]);
  v.triangle = t;
  v.importance = static_cast<float>(std::clamp(imp, 0.0, 1.0));
  return v;
}

StrokeVertex meshCornerVertex(const MeshData& m, int v, std::span<const float> vertexImportance) {
  const auto around = m.topology->trianglesAround(v);
  if (around.empty()) {
    StrokeVertex out;
    out.p = m.mesh->positions[v];
    out.n = m.vertexNormals[v];
    if (!vertexImportance.empty()) out.importance = std::clamp(vertexImportance[v], 0.0f, 1.0f);
    return out;
  }
  const int t = around[0];
  const Eigen::Vector3i& tri = m.mesh->triangles[t];
  Vec3 b = Vec3::Zero();
  b[tri[0] == v ? 0 : tri[1] == v ? 1 : 2] = 1.0;
  return meshVertex(m, t, b, vertexImportance);
}

StrokeVertex meshEdgeVertex(const MeshData& m, int t, int a, int b, double s, std::span<const float> vertexImportance) {
  const Eigen::Vector3i& tri = m.mesh->triangles[t];
  Vec3 w = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    if (tri[k] == a) w[k] += 1.0 - s;
    if (tri[k] == b) w[k] += s;
  }
  return meshVertex(m, t, w, vertexImportance);
}

}  // namespace silimp
