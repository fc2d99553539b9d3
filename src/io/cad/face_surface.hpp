// The B-spline surface of an OCCT face with the parameters that
// BRepBuilderAPI_NurbsConvert gives it, obtained the cheapest exact way.
// Paper §2.2 input (the native evaluator's surfaces).
#pragma once

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Face.hxx>

#include <memory>
#include <optional>

#include "io/cad/param_map.hpp"
#include "nurbs/parametric.hpp"

namespace silimp::occt {

// How the B-spline was obtained.
enum class SurfaceRoute {
  BSpline,         // a B-spline or Bezier surface or a plane, taken as it is (pcurves unchanged)
  Reparametrized,  // converted as NurbsConvert does; pcurves carried through the ParamMap
  NurbsConvert,    // BRepBuilderAPI_NurbsConvert on the face (pcurves recomputed by OCCT)
};

struct FaceSurface {
  Handle(Geom_BSplineSurface) bspline;  // in the face's local frame
  TopLoc_Location location;             // local -> world
  SurfaceRoute route = SurfaceRoute::BSpline;
  // The face whose edges carry pcurves in the (u, v) of `bspline` (or, for
  // Reparametrized, in the (u, v) that `map` carries to it). FORWARD.
  TopoDS_Face pcurveFace;
  // pcurveFace's (u, v) box (BRepTools::UVBounds, which bounds every
  // pcurve: found once, it is not cheap).
  Domain uvBounds;
  std::optional<ParamMap> map;
  // NurbsConvert route: the conversion, to find the file's edge behind
  // each converted one.
  std::shared_ptr<BRepBuilderAPI_NurbsConvert> conversion;
};

// `face` must be oriented FORWARD. Throws Standard_Failure or InputError.
// BRepBuilderAPI_NurbsConvert reprojects every pcurve (~10-100 ms a face
// on analytic surfaces, several times the reading itself), so it is the
// last resort: B-splines and planes keep their parameters exactly, other
// surfaces are converted as it converts them and their pcurves mapped.
FaceSurface faceSurface(const TopoDS_Face& face, bool alwaysNurbsConvert = false);

// The surface BRepBuilderAPI_NurbsConvert gives a face whose surface is not
// a B-spline (BRepTools_NurbsConvertModification::NewSurface: restricted to
// the face's (u, v) bounds, GeomConvert, knots rescaled to those bounds).
// `uv`: BRepTools::UVBounds of the face.
Handle(Geom_BSplineSurface) nurbsConvertSurface(const TopoDS_Face& face, const Domain& uv);

}  // namespace silimp::occt
