// Feature lines of a smooth face beyond its silhouettes (docs/feature-lines.md):
// suggestive contours (DeCarlo et al. 2003), which depend on the view, and
// ridges and valleys, which do not. All are zero sets (strokes/zero_set.hpp)
// of fields made exactly from the surface's third derivatives
// (nurbs/curvature_derivatives.hpp). Curvatures here are signed against the
// face's outward normal: convex regions have negative curvature.
#pragma once

#include <span>
#include <vector>

#include "mesh/mesh_data.hpp"
#include "nurbs/face.hpp"
#include "scene/view.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

struct FeatureOptions {
  double chordTol = 1e-4;  // 3-D: chords stay this close to the curve
  double size = 1.0;       // the scene's diagonal: tolerances are relative to it
  // Suggestive contours are drawn where D_w k_r / |w| (the radial
  // curvature's growth away from the viewer's contour, in 1/length^2) is at
  // least this, and where the angle between the outward normal and the line
  // of sight is at least suggestiveAngleDegrees (nearer to facing the viewer
  // the radial direction is ill defined).
  double suggestiveThreshold = 0.0;
  double suggestiveAngleDegrees = 10.0;
  // Ridges and valleys are drawn where the dominant curvature's magnitude
  // (1/length) is at least this.
  double ridgeThreshold = 0.0;
};

// Suggestive contours: where the radial curvature k_r is zero and grows
// towards the silhouette, D_w k_r > 0 in DeCarlo's sign (convex positive),
// on the front-facing side.
std::vector<std::vector<StrokeVertex>> surfaceSuggestiveContours(const Face& face, std::span<const PatchBounds> patches,
                                                                 const ViewSpec& view, const FeatureOptions& options);

// The same on a mesh, from its per-vertex curvature tensors (MeshData::
// curvature, Rusinkiewicz 2004; none without them): k_r per vertex by
// Euler's formula, its zero set (strokes/mesh_zero_set.hpp) kept in the
// triangles that pass the filters, D_w k_r taken from k_r's gradient in
// each triangle and w averaged over its corners.
std::vector<std::vector<StrokeVertex>> meshSuggestiveContours(const MeshData& m, const ViewSpec& view,
                                                              const FeatureOptions& options,
                                                              std::span<const float> vertexImportance = {});

// Ridges (kind StrokeKind::Ridge): where the curvature of larger magnitude
// is convex (negative) and has a minimum along its own line of curvature.
// Valleys (StrokeKind::Valley): concave, a maximum.
std::vector<std::vector<StrokeVertex>> surfaceRidges(const Face& face, std::span<const PatchBounds> patches,
                                                     const FeatureOptions& options, StrokeKind kind);

// The thresholds a style that gives none gets, for a scene of this diagonal.
struct FeatureDefaults {
  double suggestiveThreshold, ridgeThreshold;
};
FeatureDefaults featureDefaults(double diagonal);

}  // namespace silimp
