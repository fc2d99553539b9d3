#include "mesh/polygon_mesh.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace silimp {

void validatePolygonMesh(const PolygonMesh& mesh) {
  if (mesh.faceSizes.empty()) throw InputError("mesh has no faces");
  const int n = mesh.vertexCount();
  for (int i = 0; i < n; ++i)
    if (!mesh.positions[i].allFinite())
      throw InputError("vertex " + std::to_string(i) + " has a non-finite coordinate");
  std::size_t at = 0;
  std::vector<int> corners;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const int size = mesh.faceSizes[f];
    if (size < 3)
      throw InputError("face " + std::to_string(f) + " has " + std::to_string(size) + " corners (at least 3 needed)");
    if (at + size > mesh.faceIndices.size())
      throw InputError("face sizes need more indices than the " + std::to_string(mesh.faceIndices.size()) + " given");
    corners.assign(mesh.faceIndices.begin() + at, mesh.faceIndices.begin() + at + size);
    for (int v : corners)
      if (v < 0 || v >= n)
        throw InputError("face " + std::to_string(f) + " has vertex index " + std::to_string(v) + " out of range [0, " +
                         std::to_string(n) + ")");
    std::sort(corners.begin(), corners.end());
    const auto dup = std::adjacent_find(corners.begin(), corners.end());
    if (dup != corners.end())
      throw InputError("face " + std::to_string(f) + " repeats vertex " + std::to_string(*dup));
    at += size;
  }
  if (at != mesh.faceIndices.size())
    throw InputError("face sizes use " + std::to_string(at) + " of the " + std::to_string(mesh.faceIndices.size()) +
                     " indices given");
}

}  // namespace silimp
