// Silhouette curves of a smooth face from a view (paper §1 Eq. 1, §3;
// docs/strokes.md): the zero set of N.d (orthographic) or n.(S - C)
// (perspective, eye C) in parameter space, found on a grid guided by the
// normal cones of the surface's patches.
#pragma once

#include <span>
#include <vector>

#include "nurbs/face.hpp"
#include "scene/view.hpp"
#include "strokes/stroke.hpp"
#include "strokes/zero_set.hpp"

namespace silimp {

// The normalised silhouette function: N.d (orthographic, d the view
// direction) or N.(S - C)/|S - C| (perspective): the cosine between the
// normal and the line of sight, zero on the silhouette.
double silhouetteFunction(const ViewSpec& view, const SurfacePoint& p);
// The same as the equation of the view's silhouettes.
StrokeLevel silhouetteLevel(const ViewSpec& view);

using SilhouetteOptions = ZeroSetOptions;

// Silhouette polylines of the face (p, outward n, uv per vertex; closed loops
// repeat their first vertex): the zero set (strokes/zero_set.hpp) of the
// silhouette function, to |function| <= 1e-12. Patches whose normal cone
// cannot hold a silhouette from the view (NormalCone::maySilhouette; in
// perspective the cone is widened by the angle the patch's box subtends
// from the eye) are skipped, and the others searched as finely as their
// cone asks.
std::vector<std::vector<StrokeVertex>> surfaceSilhouettes(const Face& face, std::span<const PatchBounds> patches,
                                                          const ViewSpec& view, const SilhouetteOptions& options = {});
// The same with the surface's own patches, computed here.
std::vector<std::vector<StrokeVertex>> surfaceSilhouettes(const Face& face, const ViewSpec& view,
                                                          const SilhouetteOptions& options = {});

}  // namespace silimp
