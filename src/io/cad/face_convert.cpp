#include "io/cad/face_convert.hpp"

#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2dConvert.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Line.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_DataMapOfShapeShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "io/cad/occt_nurbs.hpp"
#include "io/cad/periodic_domain.hpp"

namespace silimp::occt {
namespace {

// Edges of a wire head to tail, or in stored order when the explorer
// cannot follow the wire (broken files): the loop polygon then closes the
// gaps, and the even-odd rule still gives a usable region.
std::vector<TopoDS_Edge> wireEdges(const TopoDS_Wire& w, const TopoDS_Face& f) {
  std::vector<TopoDS_Edge> ordered, stored;
  for (TopoDS_Iterator it(w); it.More(); it.Next())
    if (it.Value().ShapeType() == TopAbs_EDGE) stored.push_back(TopoDS::Edge(it.Value()));
  for (BRepTools_WireExplorer ex(w, f); ex.More(); ex.Next()) ordered.push_back(ex.Current());
  return ordered.size() == stored.size() ? ordered : stored;
}

NurbsCurve2 constantCurve(const Vec2& p) { return NurbsCurve2(1, {0.0, 0.0, 1.0, 1.0}, {p, p}); }

Vec2 vec(const gp_Pnt2d& p) { return {p.X(), p.Y()}; }

bool emptyRange(double f, double l) { return !(l - f > 1e-12 * (1.0 + std::abs(f) + std::abs(l))); }

// The pcurve over [f, l] as a B-spline with the same parameter
// (Geom2dConvert: lines exactly, conics as rational arcs, B-splines cut).
NurbsCurve2 pcurveBSpline(const Handle(Geom2d_Curve)& c, double f, double l) {
  if (emptyRange(f, l)) return constantCurve(vec(c->Value(f)));
  Handle(Geom2d_BSplineCurve) b = Geom2dConvert::CurveToBSplineCurve(new Geom2d_TrimmedCurve(c, f, l));
  return toNative(b);
}

// Parameters to start sampling from: a B-spline pcurve's knots inside
// (f, l), else 8 equal pieces; each piece split in 4.
std::vector<double> startParameters(const Handle(Geom2d_Curve)& c, double f, double l) {
  std::vector<double> breaks{f};
  Handle(Geom2d_Curve) b = c;
  while (auto t = Handle(Geom2d_TrimmedCurve)::DownCast(b)) b = t->BasisCurve();
  if (auto bs = Handle(Geom2d_BSplineCurve)::DownCast(b)) {
    for (int i = 1; i <= bs->NbKnots(); ++i)
      if (bs->Knot(i) > f && bs->Knot(i) < l) breaks.push_back(bs->Knot(i));
  } else {
    for (int i = 1; i < 8; ++i) breaks.push_back(f + (l - f) * i / 8);
  }
  breaks.push_back(l);
  // Strictly increasing: they become the knots of a degree-1 curve, where
  // a repeated value would be a break in the curve (a knot a few ulps
  // inside (f, l) gives repeats when split).
  std::vector<double> ts{f};
  for (std::size_t k = 1; k < breaks.size(); ++k)
    for (int q = 1; q <= 4; ++q) {
      const double t = k + 1 == breaks.size() && q == 4 ? l : breaks[k - 1] + (breaks[k] - breaks[k - 1]) * q / 4;
      if (t > ts.back()) ts.push_back(t);
    }
  return ts;
}

// A pcurve given in the surface's own (u, v), carried through the
// parameter map: a polyline (degree 1, parameter = the edge's) whose
// distance from the carried curve is below tol3d on the surface.
struct MappedSampler {
  const Handle(Geom2d_Curve)& c;
  const ParamMap& map;
  const NurbsSurface& s;
  double tol3d, tolUV;
  std::vector<double> ts;
  std::vector<Vec2> ps;

  Vec2 at(double t) const { return vec(map(c->Value(t))); }

  void refine(double t0, const Vec2& p0, double t1, const Vec2& p1, int depth) {
    const double tm = 0.5 * (t0 + t1);
    const Vec2 pm = at(tm);
    const Vec2 ab = p1 - p0;
    const double L2 = ab.squaredNorm();
    const Vec2 foot = p0 + (L2 > 0.0 ? std::clamp((pm - p0).dot(ab) / L2, 0.0, 1.0) : 0.0) * ab;
    const Vec2 d = pm - foot;
    const SurfaceDerivs sd = s.derivs(pm.x(), pm.y(), 1);
    const double off3d = (sd.su * d.x() + sd.sv * d.y()).norm();
    // (tm strictly between t0 and t1: parameters stay distinct.)
    if (depth < 10 && tm > t0 && tm < t1 && (off3d > 0.5 * tol3d || d.norm() > tolUV)) {
      refine(t0, p0, tm, pm, depth + 1);
      refine(tm, pm, t1, p1, depth + 1);
    } else {
      ts.push_back(t1);
      ps.push_back(p1);
    }
  }

  NurbsCurve2 run(double f, double l) {
    if (emptyRange(f, l)) return constantCurve(at(f));
    // An isoline stays one (the map acts on u and v apart): its ends
    // give it exactly.
    Handle(Geom2d_Curve) b = c;
    while (auto t = Handle(Geom2d_TrimmedCurve)::DownCast(b)) b = t->BasisCurve();
    if (auto line = Handle(Geom2d_Line)::DownCast(b)) {
      const gp_Dir2d dir = line->Direction();
      if (std::abs(dir.X()) < 1e-14 || std::abs(dir.Y()) < 1e-14)
        return NurbsCurve2(1, {f, f, l, l}, {at(f), at(l)});
    }
    const std::vector<double> start = startParameters(c, f, l);
    ts.push_back(start[0]);
    ps.push_back(at(start[0]));
    for (std::size_t k = 1; k < start.size(); ++k) {
      const Vec2 p0 = ps.back();
      refine(start[k - 1], p0, start[k], at(start[k]), 0);
    }
    std::vector<double> knots;
    knots.reserve(ts.size() + 2);
    knots.push_back(ts.front());
    knots.insert(knots.end(), ts.begin(), ts.end());
    knots.push_back(ts.back());
    return NurbsCurve2(1, std::move(knots), ps);
  }
};

// Reverses a loop's direction (curves, their order and their edges).
void flip(TrimLoop& loop, std::vector<TopoDS_Edge>& edges) {
  std::reverse(loop.curves.begin(), loop.curves.end());
  for (TrimCurve& tc : loop.curves) tc.curve = tc.curve.reversed();
  std::reverse(edges.begin(), edges.end());
  // The polygon starts where the first curve starts: keep point 0.
  if (loop.polyline.size() > 2) std::reverse(loop.polyline.begin() + 1, loop.polyline.end());
}

// A face's size: the surface sampled over the box of its trim.
double boxDiagonal(const NurbsSurface& s, double u0, double u1, double v0, double v1) {
  const Domain d = s.domain();
  u0 = std::clamp(u0, d.u0, d.u1);
  u1 = std::clamp(u1, d.u0, d.u1);
  v0 = std::clamp(v0, d.v0, d.v1);
  v1 = std::clamp(v1, d.v0, d.v1);
  Box3 box;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) box.add(s.point(u0 + (u1 - u0) * i / 8, v0 + (v1 - v0) * j / 8));
  return box.diagonal();
}

ConvertedFace convertWith(const TopoDS_Face& face, const FaceSurface& fs, const ConvertOptions& o) {
  Handle(Geom_BSplineSurface) world = fs.bspline;
  if (!fs.location.IsIdentity())
    world = Handle(Geom_BSplineSurface)::DownCast(fs.bspline->Transformed(fs.location.Transformation()));
  auto native = std::make_shared<NurbsSurface>(toNative(world));

  // NurbsConvert made new edges: find the file's edge behind each.
  TopTools_DataMapOfShapeShape fileEdge;
  if (fs.conversion)
    for (TopExp_Explorer e(TopoDS::Face(face.Oriented(TopAbs_FORWARD)), TopAbs_EDGE); e.More(); e.Next())
      fileEdge.Bind(fs.conversion->ModifiedShape(e.Current()), e.Current());

  // Tolerances from the face's size (its trim's (u, v) box on the surface).
  double u0 = fs.uvBounds.u0, u1 = fs.uvBounds.u1, v0 = fs.uvBounds.v0, v1 = fs.uvBounds.v1;
  if (fs.map) {
    u0 = fs.map->mapU(u0);
    u1 = fs.map->mapU(u1);
    v0 = fs.map->mapV(v0);
    v1 = fs.map->mapV(v1);
  }
  const double diag = boxDiagonal(*native, u0, u1, v0, v1);
  const double tol3d = std::max(o.relativeTolerance * diag, 1e-12);
  const Domain dom = native->domain();
  const double tolUV = 1e-5 * std::hypot(dom.width(), dom.height());

  const TopoDS_Wire outer = BRepTools::OuterWire(fs.pcurveFace);
  std::vector<TrimLoop> loops;
  std::vector<std::vector<TopoDS_Edge>> loopEdges;
  for (TopoDS_Iterator it(fs.pcurveFace); it.More(); it.Next()) {
    if (it.Value().ShapeType() != TopAbs_WIRE) continue;
    const TopoDS_Wire w = TopoDS::Wire(it.Value());
    TrimLoop loop;
    std::vector<TopoDS_Edge> edges;
    for (const TopoDS_Edge& e : wireEdges(w, fs.pcurveFace)) {
      double f, l;
      const Handle(Geom2d_Curve) c = BRep_Tool::CurveOnSurface(e, fs.pcurveFace, f, l);
      if (c.IsNull()) throw InputError("an edge has no curve on the face's surface");
      if (l < f) throw InputError("an edge has a reversed parameter range");
      TrimCurve tc;
      if (fs.map)
        tc.curve = MappedSampler{c, *fs.map, *native, tol3d, tolUV, {}, {}}.run(f, l);
      else
        tc.curve = pcurveBSpline(c, f, l);
      if (e.Orientation() == TopAbs_REVERSED) tc.curve = tc.curve.reversed();
      tc.seam = BRep_Tool::IsClosed(e, fs.pcurveFace);
      tc.degenerate = BRep_Tool::Degenerated(e);
      loop.curves.push_back(std::move(tc));
      edges.push_back(fs.conversion ? TopoDS::Edge(fileEdge.Find(e)) : e);
    }
    if (loop.curves.empty()) continue;
    joinAcrossSeams(loop.curves, *native);
    loop.polyline = loopPolyline(loop.curves, *native, tol3d);
    // Outer loop counter-clockwise, holes clockwise; the outer one first.
    const bool isOuter = w.IsSame(outer);
    const double area = signedArea(loop.polyline);
    if ((isOuter && area < 0.0) || (!isOuter && area > 0.0)) flip(loop, edges);
    if (isOuter) {
      loops.insert(loops.begin(), std::move(loop));
      loopEdges.insert(loopEdges.begin(), std::move(edges));
    } else {
      loops.push_back(std::move(loop));
      loopEdges.push_back(std::move(edges));
    }
  }

  ConvertedFace out;
  out.route = fs.route;
  switch (fitToDomain(loops, *native)) {
    case PeriodicFit::Inside: break;
    case PeriodicFit::Moved:  // the polygons follow the new domain's surface
      for (TrimLoop& l : loops) l.polyline = loopPolyline(l.curves, *native, tol3d);
      break;
    case PeriodicFit::TooWide: out.warning = "its trim spans more than one period of its surface"; break;
  }
  for (auto& edges : loopEdges) out.edges.insert(out.edges.end(), edges.begin(), edges.end());
  out.face.surface = native;
  if (!loops.empty()) {
    out.trim = std::make_shared<Trim>(std::move(loops), tol3d);
    out.face.trim = out.trim;
  }
  out.face.reversed = face.Orientation() == TopAbs_REVERSED;
  return out;
}

}  // namespace

ConvertedFace convertFace(const TopoDS_Face& face, const ConvertOptions& options) {
  const TopoDS_Face fwd = TopoDS::Face(face.Oriented(TopAbs_FORWARD));
  try {
    return convertWith(face, faceSurface(fwd, options.alwaysNurbsConvert), options);
  } catch (const ParamMapFailure&) {
    // A pcurve left the range the parameter map was checked on.
    return convertWith(face, faceSurface(fwd, true), options);
  }
}

}  // namespace silimp::occt
