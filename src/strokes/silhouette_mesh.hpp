// Silhouettes of triangle meshes from a view (paper §1, §4; docs/strokes.md): the
// edges between front- and back-facing triangles, and the smooth silhouette
// through the zero crossings of N_vertex.(C - P_vertex) (Hertzmann & Zorin 2000).
#pragma once

#include <span>
#include <vector>

#include "scene/view.hpp"
#include "strokes/mesh_vertex.hpp"

namespace silimp {

// Mesh edges whose two triangles face opposite ways (n_t.(C - centroid) or
// -n_t.d changes sign), chained through shared vertices into polylines
// whose vertices are mesh vertices.
std::vector<std::vector<StrokeVertex>> meshSilhouetteEdges(const MeshData& m, const ViewSpec& view,
                                                           std::span<const float> vertexImportance = {});

// The zero set (strokes/mesh_zero_set.hpp) of g_i = N_i . (unit direction
// from P_i to the viewer) per vertex.
std::vector<std::vector<StrokeVertex>> meshSmoothSilhouettes(const MeshData& m, const ViewSpec& view,
                                                             std::span<const float> vertexImportance = {});

}  // namespace silimp
