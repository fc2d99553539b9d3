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

// g_i = N_i . (unit direction from P_i to the viewer) per vertex; on every
// edge whose ends differ in sign the crossing at s = g_a / (g_a - g_b); each
// triangle with two crossings adds the segment between them; chained over
// shared edges (closed loops repeat their first vertex).
std::vector<std::vector<StrokeVertex>> meshSmoothSilhouettes(const MeshData& m, const ViewSpec& view,
                                                             std::span<const float> vertexImportance = {});

}  // namespace silimp
