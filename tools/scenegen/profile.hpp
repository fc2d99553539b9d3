// Profile curves for the generated scenes: composites of lines and circular
// arcs (exact rational quadratics) and smooth cubic B-splines through a
// designer's control polygon, all in the (r, z) half-plane of a revolution.
#pragma once

#include <vector>

#include "nurbs/curve.hpp"

namespace silimp::scenegen {

// Builds one degree-2 curve from segments joined end to end (C0 joints;
// tangent where the pieces are). Points are (r, z).
class Profile2 {
 public:
  explicit Profile2(Vec2 start) : last_(start) {}
  Profile2& lineTo(Vec2 p);
  // Circular arc from the current point to p sweeping `degrees` (0 < |d| <
  // 360), bulging to the right of the travel direction when positive.
  Profile2& arcTo(Vec2 p, double degrees);
  // The curve in the x-z plane (r along x), parameter = accumulated chord.
  NurbsCurve3 curve() const;
  // The same curve placed in the horizontal plane z = height (x, y).
  NurbsCurve3 curveXY(double height) const;

 private:
  struct Piece {
    Vec2 a, m, b;  // quadratic Bezier poles
    double wm;     // middle weight (1 for lines)
  };
  NurbsCurve3 build(bool xy, double height) const;
  std::vector<Piece> pieces_;
  Vec2 last_;
};

// A clamped uniform cubic B-spline with the given control polygon in the
// x-z plane (points are (r, z)).
NurbsCurve3 cubicProfile(const std::vector<Vec2>& polygon);

}  // namespace silimp::scenegen
