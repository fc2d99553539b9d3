// A polygon mesh (faces of any size): the control mesh of a subdivision
// surface before OpenSubdiv refines it. Plumbing for paper §2.2 on meshes.
#pragma once

#include <vector>

#include "core/vec.hpp"

namespace silimp {

// Face f has faceSizes[f] corners, listed counter-clockwise seen from
// outside in faceIndices, starting at the sum of the sizes before it.
struct PolygonMesh {
  std::vector<Vec3> positions;
  std::vector<int> faceSizes;
  std::vector<int> faceIndices;

  int vertexCount() const { return static_cast<int>(positions.size()); }
  int faceCount() const { return static_cast<int>(faceSizes.size()); }
};

// Throws InputError naming the first problem (and the element): no faces, a
// non-finite coordinate, a face with fewer than 3 corners, sizes that do not
// match the index count, an index out of range or repeated within a face.
void validatePolygonMesh(const PolygonMesh& mesh);

}  // namespace silimp
