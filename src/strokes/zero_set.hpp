// Zero sets of scalar fields on a face, found in parameter space: the one
// curve finder behind silhouettes (paper Eq. 1) and the feature lines
// (suggestive contours, ridges and valleys; docs/feature-lines.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "nurbs/face.hpp"
#include "strokes/fields.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// A field's value at a point.
struct FieldValue {
  double f = 0.0;
  // Fields defined up to sign (a ridge function changes sign with the
  // principal direction it is taken along, which has none): the direction
  // whose flip flips f. Zero for fields with a sign of their own.
  Vec3 orient = Vec3::Zero();
  bool valid = true;  // false: undefined here (an umbilic, a pole); cells touching it are skipped
  // The field's filter (FaceField::keep) may pass points near here, by a
  // cheap test with some slack: cells with no such corner are skipped.
  bool mayKeep = true;
};

// f aligned with a reference direction: flipped when its orientation opposes it.
inline double alignedValue(const FieldValue& v, const Vec3& reference) {
  return v.orient.dot(reference) < 0.0 ? -v.f : v.f;
}

class FaceField {
 public:
  virtual ~FaceField() = default;
  // The value at uv, where the surface evaluates to sp.
  virtual FieldValue at(const Vec2& uv, const SurfacePoint& sp) const = 0;
  // Values at the grid nodes (us[a], v); the default evaluates each point.
  virtual void row(const ParametricSurface& s, std::span<const double> us, double v, std::span<FieldValue> out) const;
  // f aligned with `reference` and its parameter partials, for Newton
  // steps. The default differentiates numerically.
  virtual Inclination partials(const ParametricSurface& s, const Vec2& uv, const SurfacePoint& sp,
                               const Vec3& reference) const;
  // Whether the patch may hold zeros, and grid cells per side there
  // (0: the finder's default).
  virtual bool mayHold(const PatchBounds&) const { return true; }
  virtual int cells(const PatchBounds&) const { return 0; }
  // |f| below this counts as on the curve (in the field's own units).
  virtual double tolerance() const { return 1e-12; }
  // Whether a point of the zero set is drawn: the curves are cut where this
  // changes, like at the trim. Only asked when filters() is true.
  virtual bool filters() const { return false; }
  virtual bool keep(const Vec2& /*uv*/, const SurfacePoint& /*sp*/) const { return true; }
};

// Grid cells per side for a patch, as finely as its normal cone turns (about
// a cell per 0.1 rad, 3 to 24; 16 when the cone says nothing): fields made
// of the normal and its derivatives vary about that fast.
inline int cellsByTurning(const PatchBounds& pb) {
  return pb.cone.halfAngle >= 0.5 * M_PI ? 16 : std::clamp(int(std::ceil(2.0 * pb.cone.halfAngle / 0.2)), 3, 24);
}

struct ZeroSetOptions {
  double chordTol = 1e-4;  // 3-D: chords of the polylines stay this close to the curve
  int cells = 0;           // grid cells per Bézier patch side; 0: the field's choice, else 16
};

// Polylines of the zero set inside the face (p, outward n, uv per vertex;
// closed loops repeat their first vertex). Method: a grid over the domain
// whose lines include every break of the surface (knots, patch joints);
// `patches` (ParametricSurface::patches(), which a prepared scene keeps)
// that cannot hold zeros (FaceField::mayHold) are skipped, the others
// searched as finely as the field asks (without patches: 16 x 16).
// Marching squares on the signs at the nodes, aligned per cell for fields
// without a sign of their own (saddle cells decided by the centre value);
// each crossing solved on its grid edge by safeguarded Newton; crossings
// chained across cells, patches and periodic seams; chords refined by
// inserting midpoints pulled onto the curve (Newton along the surface
// gradient) until they are within chordTol; finally cut at the trim and
// where the field stops keeping points, each cut point on the curve.
std::vector<std::vector<StrokeVertex>> zeroSet(const Face& face, std::span<const PatchBounds> patches,
                                               const FaceField& field, const ZeroSetOptions& options = {});

}  // namespace silimp
