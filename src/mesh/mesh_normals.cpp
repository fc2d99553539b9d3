#include "mesh/mesh_normals.hpp"

#include <cmath>

#include "core/memory.hpp"
#include "core/parallel.hpp"

namespace silimp {

namespace {

constexpr std::size_t kGrain = 8192;

}  // namespace

FaceGeometry faceGeometry(const TriMesh& mesh) {
  FaceGeometry g;
  const std::size_t nt = mesh.triangles.size();
  // Huge pages, as the topology's arrays: a million triangles fault ~100 times, not ~6000.
  resizeHuge(g.normals, nt);
  resizeHuge(g.areas, nt);
  parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      const Eigen::Vector3i& f = mesh.triangles[t];
      const Vec3& a = mesh.positions[f[0]];
      const Vec3 n = (mesh.positions[f[1]] - a).cross(mesh.positions[f[2]] - a);
      const double len = n.norm();
      g.areas[t] = 0.5 * len;
      g.normals[t] = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
    }
  });
  return g;
}

Vec3 cornerAngles(const TriMesh& mesh, int t) {
  const Eigen::Vector3i& f = mesh.triangles[t];
  const Vec3 &a = mesh.positions[f[0]], &b = mesh.positions[f[1]], &c = mesh.positions[f[2]];
  return {angleBetween(b - a, c - a), angleBetween(c - b, a - b), angleBetween(a - c, b - c)};
}

std::vector<Vec3> vertexNormals(const TriMesh& mesh, const MeshTopology& topo, const FaceGeometry& faces) {
  const std::size_t nv = mesh.positions.size();
  std::vector<Vec3> normals(nv);
  // Gather per vertex (no scattered atomic sums), in the CSR's fixed order.
  parallelFor(nv, kGrain, [&](std::size_t v0, std::size_t v1) {
    for (std::size_t v = v0; v < v1; ++v) {
      Vec3 sum = Vec3::Zero();
      for (int t : topo.trianglesAround(static_cast<int>(v))) {
        const Eigen::Vector3i& f = mesh.triangles[t];
        const int k = f[0] == int(v) ? 0 : (f[1] == int(v) ? 1 : 2);
        const Vec3& p = mesh.positions[v];
        const double angle = angleBetween(mesh.positions[f[(k + 1) % 3]] - p, mesh.positions[f[(k + 2) % 3]] - p);
        sum += angle * faces.normals[t];
      }
      const double len = sum.norm();
      normals[v] = len > 0.0 ? Vec3(sum / len) : Vec3::UnitZ();
    }
  });
  return normals;
}

}  // namespace silimp
