// Grows strokes on a triangle mesh by marching from triangle to triangle
// across edges (paper §3: "the intersection of the forward stroke direction
// and the boundary of the current triangle"), with interpolated normals.
#pragma once

#include <span>

#include "strokes/mesh_vertex.hpp"
#include "strokes/surface_tracer.hpp"

namespace silimp {

struct MeshTraceOptions {
  double length = 1.0;                    // whole stroke; half each way from the seed
  std::span<const float> vertexImportance;  // per vertex, for vertex values and the threshold stop
  double threshold = -1.0;                // stop where interpolated importance < threshold (< 0: never)
  int maxSteps = 100000;                  // triangles crossed per direction
};

// Traces the field (isoclines, orthoclines, lines of curvature; meshes have
// no iso-parametric lines: empty) both ways from the seed. f_i = N_i.d at
// the vertices (N_i the vertex normals) is interpolated linearly, so inside
// a triangle:
//  - an isocline is the straight level segment f = f0 (f0 at the seed); on
//    each edge (i, j) it crosses at t N_i.d + (1 - t) N_j.d = f0 (the
//    paper's formula), so every vertex of the stroke is exactly on the
//    interpolated level set;
//  - an orthocline runs along the triangle's constant gradient of f;
//  - a curvature line runs straight along the principal direction blended
//    from the vertices' (each aligned with the stroke's last direction and
//    projected into the triangle's plane) at the point it enters.
// Vertices are edge crossings (their mesh points on the triangle left).
// A direction stops at boundary and non-manifold edges, where the field
// turns back into the triangle it came from, at singular triangles (f
// constant, umbilic or degenerate), where importance falls below the
// threshold, and at the length (the last segment shortened to fit).
TracedStroke traceOnMesh(const MeshData& m, const MeshPoint& seed, const DirectionField& field,
                         const MeshTraceOptions& options);

}  // namespace silimp
