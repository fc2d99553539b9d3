#include "mesh/trimesh.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace silimp {

Box3 TriMesh::bounds() const {
  Box3 b;
  for (const Vec3& p : positions) b.add(p);
  return b;
}

void validateMesh(const TriMesh& mesh) {
  if (mesh.triangles.empty()) throw InputError("mesh has no triangles");
  const int n = mesh.vertexCount();
  for (int i = 0; i < n; ++i)
    if (!mesh.positions[i].allFinite())
      throw InputError("vertex " + std::to_string(i) + " has a non-finite coordinate");
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || f[k] >= n)
        throw InputError("triangle " + std::to_string(t) + " has vertex index " + std::to_string(f[k]) +
                         " out of range [0, " + std::to_string(n) + ")");
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
      throw InputError("triangle " + std::to_string(t) + " repeats vertex " +
                       std::to_string(f[0] == f[1] || f[0] == f[2] ? f[0] : f[1]));
  }
  if (!mesh.polygonSizes.empty()) {
    long long total = 0;
    for (std::size_t k = 0; k < mesh.polygonSizes.size(); ++k) {
      if (mesh.polygonSizes[k] < 3)
        throw InputError("polygon " + std::to_string(k) + " has " + std::to_string(mesh.polygonSizes[k]) +
                         " corners (at least 3 needed)");
      total += mesh.polygonSizes[k] - 2;
    }
    if (total != mesh.triangleCount())
      throw InputError("polygon sizes account for " + std::to_string(total) + " triangles, the mesh has " +
                       std::to_string(mesh.triangleCount()));
  }
}

}  // namespace silimp
