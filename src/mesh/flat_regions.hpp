// Flat regions of a triangle mesh: where its shading field N.L is constant,
// so that tone comes from hatching (strokes/hatching.hpp) instead of
// orthoclines.
#pragma once

#include <vector>

#include "mesh/mesh_data.hpp"

namespace silimp {

// A flat region of a triangle mesh: triangles connected through shared
// edges whose face normals lie within `degrees` of the first one's, holding
// at least one vertex whose triangles all belong to it. There the vertex
// normals, and so the shading field, are constant. A lone planar facet (a
// quad split in two) has no such vertex and is left to the field.
struct FlatRegion {
  Vec3 normal = Vec3::Zero();  // the first triangle's
  std::vector<int> triangles;  // ascending
  double area = 0.0;
};
std::vector<FlatRegion> flatRegions(const MeshData& mesh, double degrees = 0.05);

}  // namespace silimp
