// Derivatives of curvature on a surface, exact from its third derivatives:
// what ridges and valleys (extrema of a principal curvature along its own
// line of curvature) and suggestive contours (zeros of the radial curvature
// where it grows towards the viewer; DeCarlo et al. 2003) are made of
// (docs/feature-lines.md).
#pragma once

#include <optional>

#include "nurbs/differential.hpp"

namespace silimp {

// Principal curvatures k1 >= k2 with respect to N = S_u x S_v / |.| (as
// curvature()), their parameter gradients (d/du, d/dv), and each one's
// derivative along its own principal direction at unit 3-D speed,
// D_t1 k1 = grad k1 . dir1 (the sign follows dir1's, which has none).
struct CurvatureDerivatives {
  Curvature c;
  Vec2 gradK1 = Vec2::Zero(), gradK2 = Vec2::Zero();
  double dk1 = 0.0, dk2 = 0.0;
  // false at umbilics (the principal curvatures are not differentiable
  // there) and where N is undefined.
  bool valid = false;
};
CurvatureDerivatives curvatureDerivatives(const SurfaceJet3& j);

// The radial curvature k_r = II(w, w) / I(w, w) along w, the unit vector
// towards the viewer projected into the tangent plane, and its derivative
// along w, D_w k_r (w unnormalised: |w| = sin of the angle between N and the
// line of sight). In perspective the line of sight turns as the point moves,
// and D_w k_r includes that. Signs are with respect to N.
struct RadialCurvature {
  double kr = 0.0, dwkr = 0.0;
  Vec2 gradKr = Vec2::Zero();  // (d/du, d/dv) of k_r; it and dwkr need the third derivatives, kr does not
  double wNorm = 0.0;          // |w|
  double nDotV = 0.0;          // N . (unit vector towards the viewer)
  Vec2 w = Vec2::Zero();       // w in parameters: w = S_u w.x + S_v w.y
  bool valid = false;          // false where N is undefined or the view is along N (|w| ~ 0)
};
// towardsViewer: for orthographic views the unit vector towards the viewer
// (minus the view direction); with an eye, ignored, and the unit vector is
// (eye - S) / |eye - S|.
RadialCurvature radialCurvature(const SurfaceJet3& j, const Vec3& towardsViewer, const std::optional<Vec3>& eye);

}  // namespace silimp
