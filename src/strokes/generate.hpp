// Algorithm 1 of the paper for a whole prepared scene: seeds scattered by
// importance, strokes grown from them, plus the view-dependent lines
// (silhouettes) and the boundaries and creases, as 3-D polylines for the
// render stage. What does not depend on the view is made once (FixedStrokes)
// and shared by every view.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "prepared/prepared_scene.hpp"
#include "scene/view.hpp"
#include "strokes/seeding.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// The view-independent half of Algorithm 1: boundaries, creases, shading
// strokes (the lights are fixed in the scene), lines of curvature and
// iso-parametric lines, finished (tone set), sorted by (kind, part, seed);
// and the seeds of the importance strokes, which follow isoclines of the
// view direction and so are traced per view (unless the style fixes their
// direction, Style::isoclineDirection: then they are fixed strokes too).
// Seed streams, one per stroke family (Rng streams, and Stroke::SeedTag).
enum SeedStream : std::uint32_t { kIsoclineSeeds = 1, kShadingSeeds = 2, kCurvatureSeeds = 3, kIsoparametricSeeds = 4 };

struct FixedStrokes {
  std::vector<Stroke> strokes;
  std::vector<Seed> isoclineSeeds;
  int isoclines = 0, orthoclines = 0;  // seeds placed for the importance and the shading strokes
  // Made for a ToneSeeds: the object of each seed placed for the families
  // whose count follows the tone, [0] the importance and [1] the shading
  // strokes' (empty for a family whose count is given).
  std::array<std::vector<int>, 2> tonedSeeds;
};

// What the families whose count follows the tone (Style::kFollowTone) get,
// per object of the scene (render/seed_density.hpp works it out for a
// view): the importance seeds that ink the style's tone on its picture, and
// its 3-D area. Its shading strokes get as many at full tone, and fewer in
// proportion to its mean tone.
struct ToneSeeds {
  std::vector<double> seeds, area;
  // The 3-D spacing of hatching lines (strokes/hatching.hpp) that inks the
  // tone on its flat faces at full shade; infinite: none.
  std::vector<double> hatchSpacing;
  // The ink, in output pixels, that the tone leaves its seeded strokes:
  // the tone less its outlines' share, over its visible area
  // (render/seed_density.hpp's thinToTone holds the strokes to it).
  std::vector<double> ink;
};

// Without `tone`, counts that follow the tone are Style::kNominalSeeds, and
// hatching is spaced for a 1024 px picture of the scene. Shading strokes on
// flat faces are hatching lines.
FixedStrokes fixedStrokes(const PreparedScene& scene, const ToneSeeds* tone = nullptr);

// The 3-D length of a seeded stroke (Style::strokeLength, of the diagonal
// unless absolute).
double seededStrokeLength(const PreparedScene& scene);

// Every stroke the style asks for from a view: the silhouettes and the
// importance isoclines traced for it, and the fixed strokes. Deterministic
// for scene.style.seed, whatever the thread count; sorted by (kind, part,
// seed), a view's own strokes before fixed ones of the same kind and part.
std::vector<Stroke> generateStrokes(const PreparedScene& scene, const FixedStrokes& fixed, const ViewSpec& view);
// The same, taking the fixed strokes (made for this view alone).
std::vector<Stroke> generateStrokes(const PreparedScene& scene, FixedStrokes&& fixed, const ViewSpec& view);
// Both halves at once.
std::vector<Stroke> generateStrokes(const PreparedScene& scene, const ViewSpec& view);

}  // namespace silimp
