// All polygons of a mesh file as read, before welding across the file's
// meshes: what the mesh reader's steps pass along (io/mesh_reader.cpp). Plumbing.
#pragma once

#include <cstddef>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

struct RawPolygons {
  std::vector<Vec3> positions;
  std::vector<int> faceSizes, faceIndices;
  std::vector<int> polygonSizes;  // when triangulated: the source polygons
  bool polygonSizesValid = true;
  std::size_t pointsAndLines = 0;  // primitives of fewer than 3 corners, left out (no surface)
};

}  // namespace silimp
