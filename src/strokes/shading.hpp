// Cosine shading strokes (paper §3, Figs. 6c, 8b): the tone 1 - max(0, N.L)
// per point and the seed densities tone x area (or (1 - tone) x area for
// inverse shading) that place shading strokes in the dark parts.
#pragma once

#include <span>
#include <vector>

#include "nurbs/face.hpp"
#include "scene/scene.hpp"

namespace silimp {

// tone = 1 - min(1, sum_k I_k max(0, N.L_k)) for the outward unit normal N,
// in [0, 1] (a single unit light gives 1 - max(0, N.L)). No lights: 1.
float shadingTone(const Vec3& outwardNormal, std::span<const Light> lights);

// The light shading strokes follow (orthoclines of N.L): the most intense,
// the first of equals; null without lights.
const Light* mainLight(std::span<const Light> lights);

// Shading seed weights over a face's domain on a width x height texel grid
// (laid out as FaceImportance): density = tone (or 1 - tone) at the texel
// centre, weight = density x the texel's 3-D area |S_u x S_v| du dv there;
// texels whose centre is outside the trim get 0.
struct ShadingGrid {
  int width = 0, height = 0;
  Domain domain;
  std::vector<float> weight, density;
};
ShadingGrid shadingGrid(const Face& face, std::span<const Light> lights, bool inverse, int width, int height);

}  // namespace silimp
