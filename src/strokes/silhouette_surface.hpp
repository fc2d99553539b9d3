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

namespace silimp {

// The normalised silhouette function: N.d (orthographic, d the view
// direction) or N.(S - C)/|S - C| (perspective): the cosine between the
// normal and the line of sight, zero on the silhouette.
double silhouetteFunction(const ViewSpec& view, const SurfacePoint& p);
// The same as the equation of the view's silhouettes.
StrokeLevel silhouetteLevel(const ViewSpec& view);

struct SilhouetteOptions {
  double chordTol = 1e-4;  // 3-D: chords of the polylines stay this close to the curve
  int cells = 0;           // grid cells per Bézier patch side; 0: from the patch's normal cone (3..24)
};

// Silhouette polylines of the face (p, outward n, uv per vertex; closed loops
// repeat their first vertex). Method: a grid over the domain whose lines
// include every break of the surface (knots, patch joints); `patches` (the
// surface's ParametricSurface::patches(), which a prepared scene keeps)
// whose normal cone cannot hold a silhouette from the view
// (NormalCone::maySilhouette; in perspective the cone is widened by the
// angle the patch's box subtends from the eye) are skipped, and the others
// searched as finely as their cone asks (without patches: a 16 x 16 grid). Marching squares on the signs of the function at grid nodes
// (saddle cells decided by the centre value); each crossing solved on its
// grid edge by safeguarded Newton to |function| <= 1e-12; crossings chained
// across cells, patches and periodic seams; chords refined by inserting
// midpoints pulled onto the curve (Newton along the surface gradient) until
// they are within chordTol; finally cut at the trim, keeping the inside
// parts, each cut point on the trim and on the curve.
std::vector<std::vector<StrokeVertex>> surfaceSilhouettes(const Face& face, std::span<const PatchBounds> patches,
                                                          const ViewSpec& view, const SilhouetteOptions& options = {});
// The same with the surface's own patches, computed here.
std::vector<std::vector<StrokeVertex>> surfaceSilhouettes(const Face& face, const ViewSpec& view,
                                                          const SilhouetteOptions& options = {});

}  // namespace silimp
