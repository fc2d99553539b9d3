// Silhouette importance of a whole scene, computed once and then read-only:
// per-face importance maps over parameter space (paper §2.2, §3) and per-mesh
// edge/triangle/vertex values (Theorem 1). Seeding and styling read it.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "mesh/mesh_normals.hpp"
#include "mesh/mesh_topology.hpp"
#include "nurbs/parametric.hpp"
#include "scene/scene.hpp"

namespace silimp {

enum class SurfaceMethod { Paper, Exact, Intrinsic };  // Eq. 3, hull perimeter / 2pi, sigma
enum class TriangleRule { Average, Maximum };          // paper §3 uses the average

struct ImportanceOptions {
  SurfaceMethod method = SurfaceMethod::Paper;
  TriangleRule rule = TriangleRule::Average;
  int resolution = 0;        // texels per side of each face's map; 0: automatic
  int maxResolution = 512;
  // Automatic resolution: at least this many texels per side.
  int minResolution = 8;
  // Normalisation: raw values are divided by this area-weighted quantile of
  // the scene's values (surfaces and meshes separately; importance_map.hpp,
  // docs/importance.md); 1 is the maximum.
  double normalizePercentile = 0.99;
  // Sub-rows per texel row used to measure how much of a texel is inside the trim.
  int trimSamples = 4;
  // Also fill FaceImportance::paper/exact/intrinsic (all three methods), for
  // map files and comparisons; otherwise only `value` (the chosen method).
  bool allChannels = false;
  // Meshes: the face normals are filtered at this scale (mean edge lengths;
  // 0: as they are) before their dihedral angles are read, and strokes
  // follow the filtered field (mesh/normal_filter.hpp). Theorem 1 holds for
  // the mesh as it is, so the library's default is 0; the render pipeline
  // sets it from Style::normalSmoothing.
  double normalSmoothing = 0.0;
};

// The blocks that maps' channels view (importance_map.cpp).
struct TexelStorage;

// A face's map: width x height texels over its domain, row r at
// v = v0 + (r + 0.5) * dv, column c at u = u0 + (c + 0.5) * du.
// The channels are views (width x height floats, or empty when not
// computed) into `storage`, which every copy of the map shares; they are
// written once, by the code that makes the map, and read-only afterwards.
struct FaceImportance {
  int width = 0, height = 0;
  Domain domain;                  // the surface's domain, narrowed to the trim's extent
  bool periodicU = false, periodicV = false;  // sample() wraps across these seams
  std::span<float> value;       // the chosen method's raw value per texel (0 outside the trim)
  std::span<float> normalized;  // value / the scene's normaliser, clamped to [0, 1]
  std::span<float> seedWeight;  // normalized x the texel's 3-D area, 0 outside the trim
  std::span<float> coverage;    // fraction of the texel inside the trim, in [0, 1] (the "mask" channel)
  std::span<float> area;        // |S_u x S_v| du dv at the texel's centre (whole texel, before coverage)
  // All three methods (filled when ImportanceOptions::allChannels is set;
  // the chosen method's channel always equals `value`).
  std::span<float> paper, exact, intrinsic;
  // Texels whose corner normals do not lie in an open hemisphere (the exact
  // method then gives 1: the map is too coarse there).
  int wideTexels = 0;
  // Owns the texels (shared by the maps of one computeImportance).
  std::shared_ptr<TexelStorage> storage;
  double du() const { return domain.width() / width; }
  double dv() const { return domain.height() / height; }
  // Bilinear interpolation of `normalized` at (u, v) between texel centres,
  // over the texels inside the trim only (so values do not fade at trim edges).
  float sample(double u, double v) const;
};

struct MeshImportance {
  // The adjacency the edge indices refer to (shared, read-only).
  std::shared_ptr<const MeshTopology> topology;
  // Unit face normals and areas (shared, read-only; MeshData uses them too).
  std::shared_ptr<const FaceGeometry> faces;
  std::vector<float> edge;        // alpha / pi per edge of the mesh's topology (0 on boundary edges)
  std::vector<float> triangle;    // per triangle (average or maximum of its edges)
  std::vector<float> vertex;      // edge-length-weighted
  std::vector<float> edgeNormalized;                        // in [0, 1], same normaliser
  std::vector<float> triangleNormalized, vertexNormalized;  // in [0, 1]
  std::vector<float> seedWeight;  // triangleNormalized x triangle area
  // Edges with fewer than two non-degenerate faces carry no dihedral angle:
  // they are left out of the triangle and vertex values (docs/importance.md).
  std::vector<std::uint8_t> informative;
};

struct ObjectImportance {
  std::vector<FaceImportance> faces;  // one per SceneObject::faces entry
  std::optional<MeshImportance> mesh;
};

struct SceneImportance {
  ImportanceOptions options;
  std::vector<ObjectImportance> objects;  // one per Scene::objects entry (empty for importance: false)
  // The raw values that map to normalised 1 (0: nothing of that kind).
  double surfaceNormalizer = 0.0, meshNormalizer = 0.0;
};

SceneImportance computeImportance(const Scene& scene, const ImportanceOptions& options = {});

}  // namespace silimp
