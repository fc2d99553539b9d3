// Seed points for strokes (paper §3, Algorithm 1): n seeds scattered over the
// scene with density proportional to a weight (silhouette importance, or
// shading tone) times area, deterministic for a seed value.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.hpp"
#include "mesh/trimesh.hpp"
#include "nurbs/face.hpp"
#include "strokes/stroke.hpp"
#include "scene/scene.hpp"

namespace silimp {

// Where seeds may go and how densely: one surface part's texel grid over its
// parameter domain, or one mesh part's triangles.
struct SeedTarget {
  PartId part;
  PartKind kind = PartKind::Surface;
  // The part's place in the scene (its object, and on surface parts its face
  // there): keys the part's random stream, so that its seeds stay put when
  // other parts come or go.
  int object = 0, face = 0;
  const Face* surface = nullptr;  // surface parts: trims and evaluation
  int width = 0, height = 0;      // surface parts: texel grid, laid out as FaceImportance
  Domain domain;
  const TriMesh* mesh = nullptr;  // mesh parts
  // Per texel (row-major, row r at v0 + (r + 0.5) dv) or per triangle:
  std::span<const float> weight;   // seed mass: density x 3-D area (0 outside the trim)
  std::span<const float> density;  // density per unit area, for the threshold (may be empty)
  float threshold = 0.0f;          // entries with density < threshold get no seeds
  double share = 1.0;              // multiplies the target's mass where n is split between targets
};

// A target's seed mass: its weights, less the entries below the threshold.
double targetMass(const SeedTarget& t);

struct Seed {
  PartId part;
  Vec2 uv = Vec2::Zero();  // surface parts: (u, v)
  MeshPoint mesh;          // mesh parts: triangle and barycentrics
  Vec3 p = Vec3::Zero();
};

// Splits n into counts proportional to weights with stochastic rounding that
// keeps the total exactly n (systematic sampling: one uniform offset, then
// count_i = floor(C_i + x) - floor(C_{i-1} + x) over the scaled cumulative
// sums C_i), so each count is the floor or the ceiling of its expectation.
// Negative and non-finite weights count as 0; all-zero weights give zeros.
std::vector<int> allocateSeeds(std::span<const double> weights, int n, std::uint64_t seed, std::uint64_t stream);

// Point i of the (0,2)-sequence (van der Corput, Sobol' dimension 2) with a
// random digital shift (XOR with `shift`): any 2^m consecutive points from
// index 0 put one point in every elementary interval of area 2^-m.
Vec2 shiftedSobol2(std::uint32_t i, std::uint32_t shiftX, std::uint32_t shiftY);

// n seeds over all targets: split by mass x share (allocateSeeds), then placed
// inside each target by `placement`: Random (i.i.d. from the density; on
// meshes the paper's P = V1 + a V12 + b V13, reflected when a + b > 1),
// Stratified (a shifted (0,2)-sequence warped through the density: no two
// seeds share a stratum), BlueNoise (weighted sample elimination, Yuksel
// 2015, from 4x candidates, in 3-D, with radii from the local expected
// seed density weight / area, so density steps are kept approximately).
// Surface seeds lie inside the trim. Deterministic for (seed, purpose):
// every target draws from its own stream keyed by (purpose, its object and
// face). The result is ordered by target, then by draw.
std::vector<Seed> placeSeeds(std::span<const SeedTarget> targets, int n, SeedPlacement placement,
                             std::uint64_t seed, std::uint64_t purpose);

}  // namespace silimp
