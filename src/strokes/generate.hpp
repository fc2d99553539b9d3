// Algorithm 1 of the paper for a whole scene: seeds scattered by importance,
// strokes grown from them, plus the view-dependent lines (silhouettes) and
// the boundaries and creases, as 3-D polylines for the render stage.
#pragma once

#include <vector>

#include "importance/scene_importance.hpp"
#include "scene/scene.hpp"
#include "scene/view.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// Every stroke the style asks for: silhouettes, boundaries, creases,
// importance isoclines, shading orthoclines (lights from scene.lights),
// curvature and iso-parametric lines. Deterministic for scene.style.seed,
// whatever the thread count; strokes come sorted by (kind, object, face, seed).
std::vector<Stroke> generateStrokes(const Scene& scene, const SceneImportance& importance, const ViewSpec& view);

}  // namespace silimp
