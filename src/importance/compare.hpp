// Analytic against tessellated importance: Theorem 1 (paper §2.1) on uniform
// grid tessellations of a surface against the surface's analytic normal
// field (§2.2), level by level, with Monte Carlo z-scores of Theorems 1 and 2.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nurbs/parametric.hpp"

namespace silimp {

// The analytic value given to a mesh edge between triangles T1 and T2
// (docs/importance.md, "compare"):
//  Across: |N_u du* + N_v dv*| / pi with (du*, dv*) the step from T1's grid
//          cell centre to T2's (0 for the diagonal inside a cell), at the
//          midpoint between the two centres: the normal's turn *across* the
//          edge, which is what the dihedral angle alpha measures.
//  Along:  |N_u du + N_v dv| / pi with (du, dv) the edge's own parameter
//          vector at its midpoint: the normal's turn *along* the edge (the
//          chance that the silhouette crosses the edge). It does not
//          converge to Theorem 1 (about 50% off on a cylinder, at every N);
//          kept to show that.
enum class CompareReference { Across, Along };

struct CompareOptions {
  std::vector<int> levels = {8, 16, 32, 64, 128, 256, 512};  // N: N x N cells
  CompareReference reference = CompareReference::Across;
  int monteCarlo = 0;  // K random view directions per level; 0: no Monte Carlo
  std::uint64_t seed = 1;
};

struct MonteCarloStats {
  std::size_t tested = 0;          // edges or cells with 0 < p < 1
  double maxZ = 0.0, meanZ = 0.0;  // of |z|
};

struct CompareLevel {
  int n = 0;
  std::size_t triangles = 0;
  double meanError = 0.0, maxError = 0.0;  // per triangle, relative to the mean analytic triangle value
  bool flat = false;                       // mean analytic value below 1e-9: a plane; errors are reported as 0
  std::optional<double> order;             // log(previous mean / mean) / log(n / previous n)
  double ms = 0.0;                         // tessellation, Theorem 1 and the analytic side
  // Share of the mesh's total Theorem 1 value carried by the diagonals
  // inside cells. Near 0 when the grid follows conjugate directions
  // (S_uv . N = 0: surfaces of revolution, the saddle); large otherwise, and
  // then Theorem 1 on this triangulation does not converge to the surface's
  // importance (the diagonal's direction biases it, docs/importance.md).
  double diagonalShare = 0.0;
  std::optional<MonteCarloStats> edges;  // Theorem 1 on the mesh's edges (flat normals, alpha / pi)
  std::optional<MonteCarloStats> cells;  // Theorem 2 on the grid's cells (corner normals, hull perimeter / 2 pi)
};

struct CompareResult {
  std::string name;
  std::vector<CompareLevel> levels;
};

CompareResult compareSurface(const std::string& name, const ParametricSurface& s, const CompareOptions& options);

// The analytic families compare runs on: "sphere" (r = 1), "torus" (R = 1,
// r = 0.4), "cylinder" (r = 1, height 2), "cone" (radius 1 to an apex, height
// 1.5) and "saddle" (z = u^2 - v^2 over [-1,1]^2), as exact NURBS
// (nurbs/construct.hpp).
const std::vector<std::string>& builtinSurfaceNames();
// Null for an unknown name.
std::shared_ptr<const ParametricSurface> builtinSurface(const std::string& name);

}  // namespace silimp
