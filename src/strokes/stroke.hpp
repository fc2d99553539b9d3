// What the stroke stage hands to rendering: 3-D polylines on the geometry with
// per-vertex surface data, and per stroke its kind (paper §3, Algorithm 1).
#pragma once

#include <string_view>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

enum class StrokeKind { Silhouette, Boundary, Crease, Isocline, Orthocline, Curvature, Isoparametric };
constexpr int kStrokeKindCount = 7;

// "silhouette", "boundary", "crease", "isocline", "orthocline", "curvature", "isoparametric".
std::string_view strokeKindName(StrokeKind k);

struct StrokeVertex {
  Vec3 p = Vec3::Zero();   // position in the scene
  Vec3 n = Vec3::UnitZ();  // outward unit normal there
  Vec2 uv = Vec2::Zero();  // surfaces: (u, v); meshes: barycentric (b1, b2) in `triangle`
  int triangle = -1;       // meshes: the triangle holding the vertex; -1 on surfaces
  float importance = 0.0f; // normalised silhouette importance in [0, 1]
  float tone = 0.0f;       // shading tone 1 - max(0, N.L) in [0, 1]
};

struct Stroke {
  StrokeKind kind = StrokeKind::Isocline;
  int object = -1;  // index into Scene::objects
  int face = -1;    // index into that object's faces; -1 on meshes
  std::vector<StrokeVertex> points;
};

}  // namespace silimp
