#include "strokes/mesh_vertex.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/barycentric.hpp"

namespace silimp {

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
  v.n = len > 0.0 ? Vec3(n / len) : (m.faces->normals[t].squaredNorm() > 0.0 ? m.faces->normals[t] : Vec3::UnitZ());
  v.mesh.bary = Vec2(b[1], b[2]);
  v.mesh.triangle = t;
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

MeshPoint meshPointAt(const MeshData& m, const Vec3& p, int t0, int t1) {
  MeshPoint best;
  double bestDistance = HUGE_VAL;
  for (int t : {t0, t1}) {
    if (t < 0 || t >= m.mesh->triangleCount()) continue;
    for (int k = 0; k < 3 && bestDistance > 0.0; ++k)
      for (const int c : m.topology->trianglesAround(m.mesh->triangles[t][k])) {
        const Eigen::Vector3i& tri = m.mesh->triangles[c];
        const Vec3 &A = m.mesh->positions[tri[0]], &B = m.mesh->positions[tri[1]], &C = m.mesh->positions[tri[2]];
        const Vec3 w = barycentricOf(p, A, B, C);
        // How far p is from the triangle: from the point at its weights
        // clamped into the triangle (0 exactly when p lies in it).
        const Vec3 inside = w.cwiseMax(0.0) / std::max(w.cwiseMax(0.0).sum(), 1e-300);
        const double distance = (inside[0] * A + inside[1] * B + inside[2] * C - p).norm();
        if (distance < bestDistance) {
          bestDistance = distance;
          best = MeshPoint{c, Vec2(w[1], w[2])};
        }
      }
  }
  return best;
}

}  // namespace silimp
