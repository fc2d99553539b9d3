// Algorithm 1 of the paper for a whole prepared scene: seeds scattered by
// importance, strokes grown from them, plus the view-dependent lines
// (silhouettes) and the boundaries and creases, as 3-D polylines for the
// render stage. What does not depend on the view is made once (FixedStrokes)
// and shared by every view.
#pragma once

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
// view direction and so are traced per view.
struct FixedStrokes {
  std::vector<Stroke> strokes;
  std::vector<Seed> isoclineSeeds;
};

FixedStrokes fixedStrokes(const PreparedScene& scene);

// Every stroke the style asks for from a view: the silhouettes and the
// importance isoclines traced for it, and the fixed strokes. Deterministic
// for scene.style.seed, whatever the thread count; sorted by (kind, part,
// seed), a view's own strokes before fixed ones of the same kind and part.
std::vector<Stroke> generateStrokes(const PreparedScene& scene, const FixedStrokes& fixed, const ViewSpec& view);
// Both halves at once.
std::vector<Stroke> generateStrokes(const PreparedScene& scene, const ViewSpec& view);

}  // namespace silimp
