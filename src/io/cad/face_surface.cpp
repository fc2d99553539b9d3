#include "io/cad/face_surface.hpp"

#include <BRepTools.hxx>
#include <BSplCLib.hxx>
#include <BRep_Tool.hxx>
#include <GeomConvert.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Precision.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopoDS.hxx>

#include <cmath>

#include "core/error.hpp"

namespace silimp::occt {
namespace {

// A B-spline with the surface's own parameters, when there is one without
// approximation or reparametrisation: B-spline and Bezier surfaces (also
// behind rectangular trimming, which keeps the basis' parameters) and
// planes over the face's (u, v) bounds (bilinear, as GeomConvert makes them).
// `uv`: the face's BRepTools::UVBounds.
Handle(Geom_BSplineSurface) sameParameterBSpline(const Handle(Geom_Surface)& s, const Domain& uv) {
  Handle(Geom_Surface) b = s;
  while (auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(b)) b = t->BasisSurface();
  if (auto bs = Handle(Geom_BSplineSurface)::DownCast(b)) return bs;
  if (auto bz = Handle(Geom_BezierSurface)::DownCast(b)) return GeomConvert::SurfaceToBSplineSurface(bz);
  if (auto pl = Handle(Geom_Plane)::DownCast(b)) {
    const double u0 = uv.u0, u1 = uv.u1, v0 = uv.v0, v1 = uv.v1;
    if (!(u1 > u0) || !(v1 > v0) || Precision::IsInfinite(u0) || Precision::IsInfinite(u1) ||
        Precision::IsInfinite(v0) || Precision::IsInfinite(v1))
      throw InputError("plane without finite (u, v) bounds");
    TColgp_Array2OfPnt poles(1, 2, 1, 2);
    poles(1, 1) = pl->Value(u0, v0);
    poles(2, 1) = pl->Value(u1, v0);
    poles(1, 2) = pl->Value(u0, v1);
    poles(2, 2) = pl->Value(u1, v1);
    TColStd_Array1OfReal ku(1, 2), kv(1, 2);
    TColStd_Array1OfInteger m(1, 2);
    ku(1) = u0;
    ku(2) = u1;
    kv(1) = v0;
    kv(2) = v1;
    m.Init(2);
    return new Geom_BSplineSurface(poles, ku, kv, m, m, 1, 1);
  }
  return {};
}

Domain uvBounds(const TopoDS_Face& face) {
  Domain d;
  BRepTools::UVBounds(face, d.u0, d.u1, d.v0, d.v1);
  return d;
}

}  // namespace

Handle(Geom_BSplineSurface) nurbsConvertSurface(const TopoDS_Face& face, const Domain& uv) {
  TopLoc_Location loc;
  Handle(Geom_Surface) s = BRep_Tool::Surface(face, loc);
  const double cu0 = uv.u0, cu1 = uv.u1, cv0 = uv.v0, cv1 = uv.v1;
  const double tol = BRep_Tool::Tolerance(face), tolPar = 0.1 * tol;
  double su0, su1, sv0, sv1;
  s->Bounds(su0, su1, sv0, sv1);
  double u0 = cu0, u1 = cu1, v0 = cv0, v1 = cv1;
  if (std::abs(u0 - su0) <= tolPar) u0 = su0;
  if (std::abs(u1 - su1) <= tolPar) u1 = su1;
  if (std::abs(v0 - sv0) <= tolPar) v0 = sv0;
  if (std::abs(v1 - sv1) <= tolPar) v1 = sv1;
  if (s->IsUPeriodic()) {
    if (u1 - u0 > s->UPeriod()) u1 = u0 + s->UPeriod();
  } else {
    u0 = std::max(su0, cu0);
    u1 = std::min(su1, cu1);
  }
  if (s->IsVPeriodic()) {
    if (v1 - v0 > s->VPeriod()) v1 = v0 + s->VPeriod();
  } else {
    v0 = std::max(sv0, cv0);
    v1 = std::min(sv1, cv1);
  }
  if (std::abs(su0 - u0) > tol || std::abs(su1 - u1) > tol || std::abs(sv0 - v0) > tol || std::abs(sv1 - v1) > tol)
    s = new Geom_RectangularTrimmedSurface(s, u0, u1, v0, v1);
  s->Bounds(su0, su1, sv0, sv1);
  Handle(Geom_BSplineSurface) bs = GeomConvert::SurfaceToBSplineSurface(s);
  double uTol, vTol;
  bs->Resolution(tol, uTol, vTol);
  // Knots rescaled so that the B-spline spans the face's own (u, v) range.
  if (std::abs(cu0 - su0) > uTol && !bs->IsUPeriodic()) {
    TColStd_Array1OfReal k(1, bs->NbUKnots());
    bs->UKnots(k);
    BSplCLib::Reparametrize(u0, u1, k);
    bs->SetUKnots(k);
  }
  if (std::abs(cv0 - sv0) > vTol && !bs->IsVPeriodic()) {
    TColStd_Array1OfReal k(1, bs->NbVKnots());
    bs->VKnots(k);
    BSplCLib::Reparametrize(v0, v1, k);
    bs->SetVKnots(k);
  }
  return bs;
}

FaceSurface faceSurface(const TopoDS_Face& face, bool alwaysNurbsConvert) {
  FaceSurface out;
  Handle(Geom_Surface) s = BRep_Tool::Surface(face, out.location);
  if (s.IsNull()) throw InputError("has no surface");
  if (!alwaysNurbsConvert) {
    out.pcurveFace = face;
    out.uvBounds = uvBounds(face);
    const Domain& uv = out.uvBounds;
    if (Handle(Geom_BSplineSurface) bs = sameParameterBSpline(s, uv)) {
      out.bspline = bs;
      out.route = SurfaceRoute::BSpline;
      return out;
    }
    Handle(Geom_BSplineSurface) bs = nurbsConvertSurface(face, uv);
    if (auto map = ParamMap::build(s, bs, uv.u0, uv.u1, uv.v0, uv.v1)) {
      out.bspline = bs;
      out.map = std::move(map);
      out.route = SurfaceRoute::Reparametrized;
      return out;
    }
  }
  out.conversion = std::make_shared<BRepBuilderAPI_NurbsConvert>(face, Standard_False);
  if (!out.conversion->IsDone()) throw InputError("BRepBuilderAPI_NurbsConvert did not finish");
  out.pcurveFace = TopoDS::Face(out.conversion->Shape().Oriented(TopAbs_FORWARD));
  out.uvBounds = uvBounds(out.pcurveFace);
  Handle(Geom_Surface) cs = BRep_Tool::Surface(out.pcurveFace, out.location);
  if (cs.IsNull()) throw InputError("has no surface after BRepBuilderAPI_NurbsConvert");
  out.bspline = sameParameterBSpline(cs, out.uvBounds);
  if (out.bspline.IsNull())
    throw InputError(std::string("no B-spline after BRepBuilderAPI_NurbsConvert (") + cs->DynamicType()->Name() + ")");
  out.route = SurfaceRoute::NurbsConvert;
  return out;
}

}  // namespace silimp::occt
