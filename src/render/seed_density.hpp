// Seed counts that follow the picture (Style::kFollowTone): each object gets
// the importance seeds whose strokes, with its outlines, ink Style::tone of
// the area it covers on screen. So the same scene drawn at 256 or 4096
// pixels has the same tone, only finer, and a thin part, much of whose area
// its outlines already ink, gets fewer seeds than a broad one.
#pragma once

#include "render/render_scene.hpp"
#include "strokes/generate.hpp"

namespace silimp {

// For each object:
// - P: half the projected area of all its triangles (its outline's area when
//   it is closed, since seeds on the far side are hidden; its own when it is
//   a sheet), in pixels;
// - L: a seeded stroke's length in pixels, at each triangle's depth;
// - f: the share of its visible area (depth buffer) that its outlines ink:
//   the length of the buffer's edges between it and what lies behind it
//   (another object or nothing), times the silhouette width;
// - w: the line width (both widths as drawn, style.hpp's pictureWidthScale).
// It gets kSeedsPerInk * max(0, tone - f) * P / (L * w) seeds, and its flat
// faces hatching lines w pixels wide, w / max(0, tone - f) pixels apart at
// full shade (at its mean pixel size).
ToneSeeds toneSeeds(const PreparedScene& scene, const SceneView& view);

// Seeded strokes shorten at trims, thresholds and (on meshes, more) where
// their field turns, and foreshorten on screen: the seeds per unit of ink
// asked, measured on the shared files (a stroke inks about 1 / kSeedsPerInk
// of L * w on surfaces).
inline constexpr double kSeedsPerInk = 3.8, kSeedsPerInkOnMeshes = 8.0;

}  // namespace silimp
