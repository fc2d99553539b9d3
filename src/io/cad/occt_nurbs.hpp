// Exact conversion between OCCT's B-splines (distinct knots with
// multiplicities, 1-based poles) and the native NURBS types (flat knots).
// Paper §2.2 input; plumbing.
#pragma once

#include <Geom2d_BSplineCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>

#include "nurbs/curve.hpp"
#include "nurbs/surface.hpp"

namespace silimp::occt {

// The same surface with the same (u, v). A periodic B-spline is converted
// on a copy (SetUNotPeriodic/SetVNotPeriodic keep the parametrisation over
// one period) and marked periodic. Throws InputError on what the native
// type cannot hold (degree > 15).
NurbsSurface toNative(const Handle(Geom_BSplineSurface)& s);
NurbsCurve2 toNative(const Handle(Geom2d_BSplineCurve)& c);
NurbsCurve3 toNative(const Handle(Geom_BSplineCurve)& c);

Handle(Geom_BSplineSurface) toOcct(const NurbsSurface& s);
Handle(Geom2d_BSplineCurve) toOcct(const NurbsCurve2& c);

}  // namespace silimp::occt
