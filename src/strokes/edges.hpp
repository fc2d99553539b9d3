// View-independent feature lines: face boundaries that no other face shares
// and creases, where adjacent faces meet at an angle (paper §3: lines drawn
// besides importance strokes; Theorem 1's dihedral angle on meshes).
#pragma once

#include <span>
#include <vector>

#include "nurbs/face.hpp"
#include "nurbs/face_adjacency.hpp"
#include "strokes/mesh_vertex.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

struct EdgeOptions {
  bool boundaries = true, creases = true;
  double creaseAngleDegrees = 30.0;
  double chordTol = 1e-4;  // 3-D chord tolerance of the polylines
};

struct FaceEdgeLine {
  StrokeKind kind = StrokeKind::Boundary;  // Boundary or Crease
  int face = -1;
  std::vector<StrokeVertex> points;  // p, outward n and uv on `face`
};

// Boundaries and creases of one object's faces, from their edges and what
// is across each piece (nurbs/face_adjacency.hpp): runs of pieces with
// nothing across are boundaries; runs of shared ones where the angle
// between the two faces' outward normals at the piece's midpoint exceeds
// creaseAngleDegrees are creases (a kink's two sides are its own face on
// either side of the line), reported once (by the lower (face, edge) of
// the pair). Shared pieces below the angle are smooth joins: not drawn.
std::vector<FaceEdgeLine> surfaceEdgeLines(std::span<const Face> faces, std::span<const FaceEdge> edges,
                                           const EdgeOptions& options);
// The same with the edges found here (faceEdges at options.chordTol).
std::vector<FaceEdgeLine> surfaceEdgeLines(std::span<const Face> faces, const EdgeOptions& options);

// Mesh boundary edges (one triangle), chained through shared vertices.
std::vector<std::vector<StrokeVertex>> meshBoundaries(const MeshData& m, std::span<const float> vertexImportance = {});

// Mesh creases: manifold edges whose triangles' normals differ by more than
// the angle, and non-manifold edges (no single dihedral angle: drawn), chained.
std::vector<std::vector<StrokeVertex>> meshCreases(const MeshData& m, double angleDegrees,
                                                   std::span<const float> vertexImportance = {});

}  // namespace silimp
