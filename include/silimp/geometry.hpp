// The evaluator's differential data at a point of a face (paper §2.2, as
// `silimp probe` prints), and the analytic against tessellated importance
// of the builtin surfaces (§2.1, Theorem 1; as `silimp compare` prints).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "silimp/export.hpp"
#include "silimp/scene.hpp"

namespace silimp::api {

struct SurfaceSample {
  Vec3 p, su, sv, suu, suv, svv;
  Vec3 n, nu, nv;           // the unit normal and its partials
  double k1 = 0, k2 = 0;    // principal curvatures
  bool degenerate = false;  // no tangent plane there (a pole, a collapsed edge)
};

// A face's parameter domain: {u0, u1, v0, v1}.
SILIMP_API std::array<double, 4> faceDomain(const Scene& scene, int object, int face);
// At (u, v) of an object's face (its number among the object's faces);
// Error (status 2) outside the domain or for no such face.
SILIMP_API SurfaceSample probe(const Scene& scene, int object, int face, double u, double v);

struct CompareLevel {
  int n = 0;  // an n x n grid of cells
  std::size_t triangles = 0;
  double meanError = 0, maxError = 0;  // relative to the mean analytic value
  std::optional<double> order;         // of convergence since the previous level
  // Theorem 1 on the mesh's edges against K random views (monteCarlo > 0).
  std::optional<double> edgeMaxZ, edgeMeanZ;
};

// The builtin surfaces: sphere, torus, cylinder, cone, saddle.
SILIMP_API std::vector<std::string> builtinSurfaces();
SILIMP_API std::vector<CompareLevel> compare(const std::string& surface, const std::vector<int>& levels,
                                             int monteCarlo = 0, std::uint64_t seed = 1);

}  // namespace silimp::api
