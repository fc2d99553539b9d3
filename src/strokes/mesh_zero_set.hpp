// Zero sets of per-vertex scalar fields on a triangle mesh: the mesh
// counterpart of strokes/zero_set.hpp, behind smooth mesh silhouettes and
// suggestive contours on meshes (docs/feature-lines.md).
#pragma once

#include <span>
#include <vector>

#include "strokes/mesh_vertex.hpp"

namespace silimp {

// On every edge whose ends' values g differ in sign, the crossing at
// s = g_a / (g_a - g_b); each triangle with two crossings (and, when
// `kept` is not empty, kept[t] set) adds the segment between them; the
// segments chained over shared edges (closed loops repeat their first
// vertex).
std::vector<std::vector<StrokeVertex>> meshZeroSet(const MeshData& m, std::span<const double> g,
                                                   std::span<const char> kept = {},
                                                   std::span<const float> vertexImportance = {});

}  // namespace silimp
