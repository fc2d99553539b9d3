// The change of parameters between a surface and its B-spline conversion
// (GeomConvert turns circles into rational arcs whose parameter is not the
// angle), direction by direction, so that trimming curves given in the
// surface's (u, v) can be carried to the B-spline's. Paper §2.2 input.
#pragma once

#include <Geom_BSplineSurface.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <gp_Pnt2d.hxx>

#include <optional>
#include <stdexcept>
#include <vector>

#include "nurbs/curve.hpp"

namespace silimp::occt {

// Thrown when a parameter cannot be carried over (the caller then lets
// BRepBuilderAPI_NurbsConvert recompute the face's pcurves).
struct ParamMapFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// (u, v) -> (phi(u), psi(v)) with to(phi(u), psi(v)) = from(u, v), found by
// Newton's method on isolines through the middle of [u0,u1] x [v0,v1].
class ParamMap {
 public:
  // nullopt unless the change is separable and reproduces `from` to
  // 1e-9 of its size on a grid over the box.
  static std::optional<ParamMap> build(const Handle(Geom_Surface)& from, const Handle(Geom_BSplineSurface)& to,
                                       double u0, double u1, double v0, double v1);

  gp_Pnt2d operator()(const gp_Pnt2d& uv) const { return {mapU(uv.X()), mapV(uv.Y())}; }
  double mapU(double u) const;
  double mapV(double v) const;

 private:
  ParamMap() = default;
  double solve(bool alongU, double s, double guess) const;
  static double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x);

  Handle(Geom_Surface) from_;
  Handle(Geom_BSplineSurface) to_;
  // The isolines the 1-D solves run on (curves: cheaper than surfaces;
  // the B-spline's as native curves, cheaper than OCCT's to evaluate).
  Handle(Geom_Curve) fromU_, fromV_;
  NurbsCurve3 toU_, toV_;
  double uMid_ = 0, vMid_ = 0;    // the isolines of `from` used
  double uMidT_ = 0, vMidT_ = 0;  // their images
  double tol_ = 0;                // accepted 3-D residual
  std::vector<double> us_, usT_, vs_, vsT_;  // sampled maps: starting guesses
};

}  // namespace silimp::occt
