// Silhouette importance of a whole scene, computed once and then read-only:
// per-face importance maps over parameter space (paper §2.2, §3) and per-mesh
// edge/triangle/vertex values (Theorem 1). Seeding and styling read it.
#pragma once

#include <optional>
#include <vector>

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
};

// A face's map: width x height texels over its domain, row r at
// v = v0 + (r + 0.5) * dv, column c at u = u0 + (c + 0.5) * du.
struct FaceImportance {
  int width = 0, height = 0;
  Domain domain;
  std::vector<float> value;       // the chosen method's raw value per texel (0 outside the trim)
  std::vector<float> normalized;  // value / the scene's normaliser, clamped to [0, 1]
  std::vector<float> seedWeight;  // normalized x the texel's 3-D area, 0 outside the trim
  // Bilinear interpolation of `normalized` at (u, v).
  float sample(double u, double v) const;
};

struct MeshImportance {
  std::vector<float> edge;        // alpha / pi per edge of the mesh's topology
  std::vector<float> triangle;    // per triangle (average or maximum of its edges)
  std::vector<float> vertex;      // edge-length-weighted
  std::vector<float> triangleNormalized, vertexNormalized;  // in [0, 1]
  std::vector<float> seedWeight;  // triangleNormalized x triangle area
};

struct ObjectImportance {
  std::vector<FaceImportance> faces;  // one per SceneObject::faces entry
  std::optional<MeshImportance> mesh;
};

struct SceneImportance {
  ImportanceOptions options;
  std::vector<ObjectImportance> objects;  // one per Scene::objects entry (empty for importance: false)
};

SceneImportance computeImportance(const Scene& scene, const ImportanceOptions& options = {});

}  // namespace silimp
