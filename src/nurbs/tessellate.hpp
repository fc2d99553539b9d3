// Triangles of a trimmed face within a 3-D chord tolerance, with (u,v) per
// vertex: what hidden-line removal rasterises (paper §4, Fig. 12). Plumbing.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "nurbs/face.hpp"

namespace silimp {

struct TessellationOptions {
  // Bound on the distance between a triangle's point at interpolated (u,v)
  // and S(u,v) (which bounds the distance to the surface).
  double tolerance = 1e-3;
  int maxCellsPerSide = 1024;
  // Trimmed faces get at least this many cells across the trim's extent, so
  // that only a thin band of cells along the loops needs per-point trim tests.
  int minTrimCells = 32;
};

// A tensor grid of (u,v) cells, each split into two triangles along its
// shorter 3-D diagonal. Cells that a trim loop crosses are kept whole and
// flagged: a rasteriser tests Face::inside at each pixel's interpolated
// (u,v) there (exact trim edges at any resolution); cells wholly outside are
// dropped.
struct FaceTessellation {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // outward unit normals (Face::outward)
  std::vector<Vec2> uv;
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise in (u,v)
  std::vector<std::uint8_t> crossesTrim;   // per triangle: 1 when a loop passes through it
  int cellsU = 0, cellsV = 0;              // grid size before trimming

  int vertexCount() const { return static_cast<int>(positions.size()); }
  int triangleCount() const { return static_cast<int>(triangles.size()); }
};

// Grid lines follow the surface's breaks (knots, patch joints); each span is split so that the interpolation
// error bound (h^2 |S_uu| + 2 h k |S_uv| + k^2 |S_vv|) / 8, with the second
// derivatives' maxima sampled densely over the span's band (plus a safety
// factor), stays under the tolerance. Throws InputError for a non-positive
// tolerance or a face without a surface.
FaceTessellation tessellateFace(const Face& face, const TessellationOptions& options);

// The face's outward normal where every vertex normal of its tessellation
// is within `degrees` of it (a planar face); none otherwise.
std::optional<Vec3> flatNormal(const FaceTessellation& tessellation, double degrees = 0.5);

}  // namespace silimp
