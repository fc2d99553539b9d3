// Seed counts that follow the picture (Style::kFollowTone): each object gets
// the importance seeds whose strokes, with its outlines, ink Style::tone of
// the area it covers on screen. So the same scene drawn at 256 or 4096
// pixels has the same tone, only finer, and a thin part, much of whose area
// its outlines already ink, gets fewer seeds than a broad one.
#pragma once

#include <array>
#include <vector>

#include "render/render_scene.hpp"
#include "render/style.hpp"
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
// `headroom` multiplies the counts: thinToTone then drops what proves too much.
ToneSeeds toneSeeds(const PreparedScene& scene, const SceneView& view, double headroom = 1.0);

// Seeded strokes shorten at trims, thresholds and (on meshes, more) where
// their field turns, and foreshorten on screen: the seeds per unit of ink
// asked, measured on the shared files (a stroke inks about 1 / kSeedsPerInk
// of L * w on surfaces).
inline constexpr double kSeedsPerInk = 3.8, kSeedsPerInkOnMeshes = 8.0;

// How much ink a seeded stroke lays down depends on more than the model
// above sees: how much of it visibility finds hidden, and that changes with
// the picture's size on thin parts. So a render seeds kToneHeadroom times
// the count, and once visibility has run, thinToTone measures the ink that
// each object's toned seeds lay down (their visible pieces' length in output
// pixels times their pen width) against what the tone leaves them
// (ToneSeeds::ink). Where it is more, the strokes of a random share of the
// seeds are dropped, each seed by a draw from its identity and the style's
// seed, so that the two agree; the strokes that continue a seed across
// smooth joins go with it. Returns, for the importance and the shading
// strokes, the seeds whose strokes are kept.
inline constexpr double kToneHeadroom = 1.3;
std::array<int, 2> thinToTone(const PreparedScene& scene, const ToneSeeds& tone,
                              const std::array<std::vector<int>, 2>& tonedSeeds, const StrokeStyle& drawn,
                              std::vector<Stroke>& strokes, std::vector<StrokePiece>& pieces);

}  // namespace silimp
