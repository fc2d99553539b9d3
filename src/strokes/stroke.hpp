// What the stroke stage hands to rendering: 3-D polylines on the geometry with
// per-vertex surface data, and per stroke its kind (paper §3, Algorithm 1).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/vec.hpp"
#include "prepared/part.hpp"
#include "scene/stroke_kind.hpp"

namespace silimp {

// A point of a triangle mesh: p = (1 - b1 - b2) V0 + b1 V1 + b2 V2 of the
// triangle's corners.
struct MeshPoint {
  int triangle = -1;  // -1: on no triangle (an isolated vertex)
  // (b1, b2), unaligned: a vertex is then 96 bytes, not 112, and strokes
  // are copied and merged by the hundred thousand.
  Eigen::Matrix<double, 2, 1, Eigen::DontAlign> bary = Vec2::Zero();
};

struct StrokeVertex {
  Vec3 p = Vec3::Zero();    // position in the scene
  Vec3 n = Vec3::UnitZ();   // outward unit normal there
  Vec2 uv = Vec2::Zero();   // on a surface part: (u, v) on its face
  MeshPoint mesh;           // on a mesh part: where on the mesh
  float importance = 0.0f;  // normalised silhouette importance in [0, 1]
  float tone = 0.0f;        // shading tone 1 - max(0, N.L) in [0, 1]
};

// The equation a stroke's points satisfy, where it has one (paper §3):
// N.d = f0 (isoclines of a fixed direction, orthographic silhouettes with
// f0 = 0), or, with an eye C, N.(S - C)/|S - C| = 0 (perspective
// silhouettes). N is the surface's own S_u x S_v normal, unflipped.
struct StrokeLevel {
  Vec3 d = Vec3::UnitZ();
  double f0 = 0.0;
  std::optional<Vec3> eye;
};

struct Stroke {
  StrokeKind kind = StrokeKind::Isocline;
  PartId part;  // the part it lies on (PreparedScene)
  std::vector<StrokeVertex> points;
  // Surface silhouettes and isoclines: their equation (points that visibility
  // cuts between vertices are put back on it).
  std::optional<StrokeLevel> level;
  // A line that runs on across parts (a stroke continued over a smooth
  // seam) is several strokes, one per part: `line` numbers it among the
  // strokes of its kind, and [arcBegin, arcEnd] is this stroke's share of
  // the line's 3-D length, so that its width and taper run on unbroken.
  std::optional<int> line;
  double arcBegin = 0.0, arcEnd = 1.0;
  // A seeded stroke's seed: its family's seed stream (strokes/generate.hpp's
  // SeedStream) and its number there. The strokes that continue it across
  // smooth joins share it; lines that grow from no seed (outlines, hatching)
  // have none.
  struct SeedTag {
    std::uint32_t stream = 0;
    std::int32_t index = -1;
  };
  std::optional<SeedTag> seed;
};

}  // namespace silimp
