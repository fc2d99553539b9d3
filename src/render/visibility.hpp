// Hidden-line removal: strokes sampled densely on screen, each sample tested
// against the depth buffer, strokes split where visibility changes (paper §4:
// strokes drawn through a Z-buffer; glassware hides nothing, Fig. 12).
#pragma once

#include <vector>

#include "prepared/prepared_scene.hpp"
#include "render/depth_buffer.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

struct VisibilityOptions {
  double spacing = 0.5;        // sample spacing along strokes, in buffer pixels
  bool keepHidden = false;     // also return the hidden pieces (for the dashed style)
  int minRunSamples = 2;       // shorter interior runs of one state are taken as noise and flipped
  int refineSteps = 4;         // bisection steps locating each change of visibility
};

// A maximal part of one stroke with one visibility state.
struct StrokePiece {
  int stroke = -1;  // index into the input strokes
  bool visible = true;
  std::vector<StrokeVertex> points;
  std::vector<ScreenPoint> screen;  // output pixels and depth, per point
  std::vector<double> arc;          // position along the stroke's whole line by 3-D length, in [0, 1]
};

// A point of a stroke to test: position, outward normal, the stroke's kind
// and the part it lies on. Mesh silhouettes also give `ownReach`: the depth
// gap up to which their own mesh does not hide them (MeshReach::of the
// point's triangle), 0 elsewhere.
struct StrokeSample {
  Vec3 p = Vec3::Zero(), n = Vec3::UnitZ();
  StrokeKind kind = StrokeKind::Isocline;
  PartId part;
  PartKind partKind = PartKind::Surface;
  double ownReach = 0.0;
  // Mesh points off silhouettes: their mesh and the triangle they lie on,
  // whose facing (as the buffer rasterised it) is theirs. Unset: no facing
  // rule (silhouettes, points on no triangle).
  const TriMesh* mesh = nullptr;
  int meshTriangle = -1;
};

// Whether a stroke point is seen. The depth of whatever the buffer holds at
// the point's pixel is taken at the point's exact sub-pixel position (the
// primitive's plane). The point is hidden when that is nearer and the point
// does not lie on that plane (distance over the tessellation tolerance:
// this holds where the surface is grazing too), or when the primitive is
// of the point's own surface but faces the other way (the point is on the
// far sheet behind a fold). The tessellation tolerance is the primitive's
// part's (DepthBuffer::partTolerance). Silhouettes are also tried 0.75 and 1.5
// buffer pixels outward across the outline (along the normal's image),
// boundaries and creases at the 8 neighbouring pixels: those lines lie where
// the buffer's own surface is grazing or ends, so a point is seen if the
// buffer just beside it shows nothing nearer. A back-facing point near a
// fold of its own surface is hidden when 1 or 2 buffer pixels inward (where
// the fold's front sheet lies) show that surface facing the viewer. A mesh
// silhouette is not hidden by its own mesh less than ownReach nearer (on a
// coarse mesh the smooth outline runs inside the polygonal one, behind the
// own facets there), only by other objects and the own mesh farther in
// front. Points behind a perspective camera's near depth are hidden; points
// off the picture are visible (the writers clip).
bool sampleVisible(const DepthBuffer& buffer, const StrokeSample& sample);

// The sample a fraction t in [0, 1] along a stroke's segment from a to b
// (position and normal blended; a's or b's own at the ends), for a stroke of
// `kind` on `part`. `reach`: a mesh silhouette's mesh reach, taken as the
// larger of the two vertices' triangles'; null elsewhere.
StrokeSample segmentSample(const StrokeVertex& a, const StrokeVertex& b, double t, StrokeKind kind, PartId part,
                           PartKind partKind, const MeshReach* reach);

// Splits every stroke into visible (and, with keepHidden, hidden) pieces.
// Parallel over strokes; the order of the result (by stroke, then along it)
// does not depend on the thread count. `scene` gives the parts: the faces'
// domains (interpolating (u,v) across periodic seams) and the meshes' reach
// (of their silhouettes).
std::vector<StrokePiece> splitByVisibility(const std::vector<Stroke>& strokes, const PreparedScene& scene,
                                           const DepthBuffer& buffer, const VisibilityOptions& options);

}  // namespace silimp
