// Stroke vertices on a triangle mesh: position, interpolated normal and
// importance at a point of a triangle (paper §3 strokes on polygonal models).
#pragma once

#include <span>

#include "mesh/mesh_data.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// A vertex at barycentric (b0, b1, b2) of triangle t: position, the
// interpolated vertex normal (normalised), the mesh point (t, (b1, b2)), and
// the interpolated per-vertex importance when given.
StrokeVertex meshVertex(const MeshData& m, int t, const Vec3& bary, std::span<const float> vertexImportance);
// The same at mesh vertex v (in the first triangle around it).
StrokeVertex meshCornerVertex(const MeshData& m, int v, std::span<const float> vertexImportance);
// The same at fraction s from a to b along the edge (a, b) of triangle t.
StrokeVertex meshEdgeVertex(const MeshData& m, int t, int a, int b, double s, std::span<const float> vertexImportance);

// The point of the mesh at p (a point of a stroke on the mesh between two
// vertices on triangles t0 and t1; -1: none), looked for in the triangles
// around the corners of t0 and t1 (which hold every segment of a stroke):
// the triangle nearest to p and p's barycentrics in it.
MeshPoint meshPointAt(const MeshData& m, const Vec3& p, int t0, int t1);

}  // namespace silimp
