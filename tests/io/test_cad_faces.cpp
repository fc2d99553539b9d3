// Faces whose trims cross their surface's periodic seam (analytic surfaces
// over ranges such as [-30°, 60°] or [300°, 420°], a sphere cap, periodic
// B-splines), built in OCCT, converted as they are and after a round trip
// through OCCT's STEP and IGES writers and silimp's reader: nothing is
// skipped, and the faces agree with OpenCASCADE's own (points and
// derivatives at the same (u, v), BRepTopAdaptor_FClass2d inside and
// outside, BRepGProp's area).
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Circle.hxx>
#include <Geom2d_Line.hxx>
#include <GeomConvert.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Precision.hxx>
#include <STEPControl_Writer.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <mutex>

#include "cad_checks.hpp"
#include "io/cad/cad_document.hpp"
#include "io/cad/occt_session.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

constexpr double kDeg = M_PI / 180.0;

const gp_Ax3 kAxes(gp_Pnt(0.3, -0.2, 0.1), gp_Dir(0.2, 0.1, 1.0), gp_Dir(1.0, 0.0, -0.2));

TopoDS_Shape faceOn(const Handle(Geom_Surface)& s, double u0, double u1, double v0, double v1) {
  BRepBuilderAPI_MakeFace mf(s, u0, u1, v0, v1, Precision::Confusion());
  EXPECT_TRUE(mf.IsDone());
  return mf.Face();
}

// The meridian of the surface of revolution: a cubic Bézier arc.
Handle(Geom_Curve) profile() {
  TColgp_Array1OfPnt poles(1, 4);
  const double xz[4][2] = {{1.0, 0.0}, {2.0, 1.0}, {0.8, 2.0}, {1.5, 3.0}};
  for (int i = 0; i < 4; ++i) poles(i + 1) = gp_Pnt(xz[i][0], 0.0, xz[i][1]);
  return new Geom_BezierCurve(poles);
}

// A periodic B-spline surface (a rational cylinder or torus converted by
// GeomConvert) and its period start and length in u and v.
struct PeriodicBSpline {
  Handle(Geom_BSplineSurface) s;
  double u0, pu, v0, pv;
};

PeriodicBSpline periodicBSpline(bool torus) {
  Handle(Geom_Surface) base;
  if (torus)
    base = new Geom_ToroidalSurface(kAxes, 3.0, 1.0);
  else
    base = new Geom_RectangularTrimmedSurface(new Geom_CylindricalSurface(kAxes, 1.5), 0.0, 2.0, Standard_False);
  PeriodicBSpline p;
  p.s = GeomConvert::SurfaceToBSplineSurface(base);
  if (!p.s->IsUPeriodic()) p.s->SetUPeriodic();
  if (torus && !p.s->IsVPeriodic()) p.s->SetVPeriodic();
  double u1, v1;
  p.s->Bounds(p.u0, u1, p.v0, v1);
  p.pu = u1 - p.u0;
  p.pv = v1 - p.v0;
  return p;
}

TopoDS_Shape periodicBSplineFace(double a, double b) {
  const PeriodicBSpline p = periodicBSpline(false);
  return faceOn(p.s, p.u0 + a * p.pu, p.u0 + b * p.pu, p.v0, p.v0 + p.pv);
}

TopoDS_Shape periodicBSplineTorusFace() {
  const PeriodicBSpline p = periodicBSpline(true);
  return faceOn(p.s, p.u0 - 0.2 * p.pu, p.u0 + 0.3 * p.pu, p.v0 - 0.25 * p.pv, p.v0 + 0.2 * p.pv);
}

// The cylinder face over [-0.2, 0.3] periods with a round hole on the
// surface's seam (its pcurve a circle crossing u0).
TopoDS_Shape periodicBSplineFaceWithHole() {
  const PeriodicBSpline p = periodicBSpline(false);
  const TopoDS_Face outer = TopoDS::Face(faceOn(p.s, p.u0 - 0.2 * p.pu, p.u0 + 0.3 * p.pu, p.v0, p.v0 + p.pv));
  // MakeFace may move the range by a period: the seam inside it.
  double a0, a1, b0, b1;
  BRepTools::UVBounds(outer, a0, a1, b0, b1);
  const double seam = p.u0 + std::ceil((a0 - p.u0) / p.pu) * p.pu;
  EXPECT_LT(seam, a1);
  const Handle(Geom2d_Circle) c =
      new Geom2d_Circle(gp_Ax2d(gp_Pnt2d(seam, p.v0 + 0.5 * p.pv), gp_Dir2d(1, 0)), 0.1 * p.pu);
  TopoDS_Edge e = BRepBuilderAPI_MakeEdge(c, p.s, 0.0, 2 * M_PI).Edge();
  BRepLib::BuildCurves3d(e);
  TopoDS_Wire w = BRepBuilderAPI_MakeWire(e).Wire();
  w.Reverse();  // clockwise: a hole
  BRepBuilderAPI_MakeFace mf(outer, w);
  EXPECT_TRUE(mf.IsDone());
  return mf.Face();
}

// A cylinder face whose bottom edge's pcurve is a degree-1 B-spline with
// two knots two ulps apart (at the edge's start, or inside): its sampled
// trim curve must not repeat a parameter (which made it a curve with a
// knot of multiplicity 2 > degree 1, and the face was skipped).
TopoDS_Shape cylinderWithTightKnot(bool inside) {
  const Handle(Geom_Surface) cyl = new Geom_CylindricalSurface(kAxes, 1.5);
  const double k = inside ? 1.5 : 1.0, k2 = std::nextafter(std::nextafter(k, 2.0), 2.0);
  TColgp_Array1OfPnt2d poles(1, 4);
  poles(1) = gp_Pnt2d(-0.5, 0.0);
  poles(2) = gp_Pnt2d(-0.5 + 1.5 * (k - 1.0), 0.0);
  poles(3) = gp_Pnt2d(-0.5 + 1.5 * (k2 - 1.0), 0.0);
  poles(4) = gp_Pnt2d(1.0, 0.0);
  TColStd_Array1OfReal knots(1, inside ? 4 : 3);
  TColStd_Array1OfInteger mults(1, inside ? 4 : 3);
  mults.Init(1);
  knots(1) = 1.0;
  mults(1) = 2;
  if (inside) {
    knots(2) = k;
    knots(3) = k2;
  } else {
    knots(2) = k2;
    poles(3) = poles(4);
  }
  knots(knots.Upper()) = 2.0;
  mults(mults.Upper()) = 2;
  TColgp_Array1OfPnt2d used(1, inside ? 4 : 3);
  for (int i = 1; i <= used.Upper(); ++i) used(i) = poles(i);
  const Handle(Geom2d_Curve) bottom = new Geom2d_BSplineCurve(used, knots, mults, 1);
  const auto line = [](double u, double v, double du, double dv) {
    return Handle(Geom2d_Curve)(new Geom2d_Line(gp_Pnt2d(u, v), gp_Dir2d(du, dv)));
  };
  BRepBuilderAPI_MakeWire mw;
  mw.Add(BRepBuilderAPI_MakeEdge(bottom, cyl, 1.0, 2.0).Edge());
  mw.Add(BRepBuilderAPI_MakeEdge(line(1.0, 0.0, 0, 1), cyl, 0.0, 2.0).Edge());
  mw.Add(BRepBuilderAPI_MakeEdge(line(1.0, 2.0, -1, 0), cyl, 0.0, 1.5).Edge());
  mw.Add(BRepBuilderAPI_MakeEdge(line(-0.5, 2.0, 0, -1), cyl, 0.0, 2.0).Edge());
  EXPECT_TRUE(mw.IsDone());
  BRepBuilderAPI_MakeFace mf(cyl, mw.Wire());
  EXPECT_TRUE(mf.IsDone());
  TopoDS_Face f = mf.Face();
  BRepLib::BuildCurves3d(f);
  return f;
}

struct Shape {
  const char* name;
  std::function<TopoDS_Shape()> make;
  // The area in closed form where BRepGProp is off (0: BRepGProp's).
  double area = 0.0;
};

const Shape kShapes[] = {
    {"cylinder_m30_60", [] { return faceOn(new Geom_CylindricalSurface(kAxes, 1.5), -30 * kDeg, 60 * kDeg, 0, 2); }},
    {"cylinder_300_420", [] { return faceOn(new Geom_CylindricalSurface(kAxes, 1.5), 300 * kDeg, 420 * kDeg, 0, 2); }},
    {"cylinder_full_from_m30",
     [] { return faceOn(new Geom_CylindricalSurface(kAxes, 1.5), -30 * kDeg, 330 * kDeg, -1, 2); }},
    {"cone_300_420", [] { return faceOn(new Geom_ConicalSurface(kAxes, 0.3, 1.0), 300 * kDeg, 420 * kDeg, 0, 2); }},
    {"sphere_cap_on_seam",
     [] { return faceOn(new Geom_SphericalSurface(kAxes, 2.0), -50 * kDeg, 40 * kDeg, 20 * kDeg, 90 * kDeg); }},
    {"sphere_band_from_m30",
     [] { return faceOn(new Geom_SphericalSurface(kAxes, 2.0), -30 * kDeg, 330 * kDeg, -40 * kDeg, 30 * kDeg); }},
    {"torus_on_both_seams",
     [] { return faceOn(new Geom_ToroidalSurface(kAxes, 3.0, 1.0), -30 * kDeg, 60 * kDeg, 300 * kDeg, 420 * kDeg); }},
    {"revolution_m30_60",
     [] { return faceOn(new Geom_SurfaceOfRevolution(profile(), gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1))),
                        -30 * kDeg, 60 * kDeg, 0, 1); }},
    {"periodic_bspline_on_seam", [] { return periodicBSplineFace(-0.2, 0.3); }},
    // BRepGProp finds 18.9756 (0.7 % too much) on this face; the closed
    // form is that of the cylinder of radius 1.5 and height 2.
    {"periodic_bspline_full_from_m02", [] { return periodicBSplineFace(-0.2, 0.8); }, 6.0 * M_PI},
    {"periodic_bspline_torus_on_both_seams", periodicBSplineTorusFace},
    {"periodic_bspline_hole_on_seam", periodicBSplineFaceWithHole},
    {"cylinder_tight_pcurve_knot_at_start", [] { return cylinderWithTightKnot(false); }},
    {"cylinder_tight_pcurve_knots_inside", [] { return cylinderWithTightKnot(true); }},
};

enum class Route { Direct, Step, Iges };

struct Case {
  Shape shape;
  Route route;
};

std::string caseName(const Case& c) {
  const char* r = c.route == Route::Direct ? "direct" : c.route == Route::Step ? "step" : "iges";
  return std::string(c.shape.name) + "_" + r;
}

void writeStep(const TopoDS_Shape& s, const std::string& path) {
  occt::initSession();
  std::lock_guard lock(occt::exchangeMutex());
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  STEPControl_Writer w;
  ASSERT_EQ(w.Transfer(s, STEPControl_AsIs), IFSelect_RetDone);
  ASSERT_EQ(w.Write(path.c_str()), IFSelect_RetDone);
}

void writeIges(const TopoDS_Shape& s, const std::string& path) {
  occt::initSession();
  std::lock_guard lock(occt::exchangeMutex());
  Interface_Static::SetCVal("write.iges.brep.mode", "Faces");
  IGESControl_Writer w("MM", 0);
  ASSERT_TRUE(w.AddShape(s));
  w.ComputeModel();
  ASSERT_TRUE(w.Write(path.c_str()));
}

// The document silimp reads: the shape itself, or OCCT's reading of the
// file its writer made.
occt::CadDocument document(const Case& c, const test::TempDir& dir) {
  occt::CadDocument doc;
  const TopoDS_Shape shape = c.shape.make();
  if (c.route == Route::Direct) {
    doc.shape = shape;
    return doc;
  }
  const std::string path = dir.file(std::string(c.shape.name) + (c.route == Route::Step ? ".step" : ".igs"));
  if (c.route == Route::Step)
    writeStep(shape, path);
  else
    writeIges(shape, path);
  return occt::readDocument(path);
}

// (u, v) of the converted OCCT face carried into a native face's domain:
// the same parameters, less whole periods in periodic directions.
Vec2 withinDomain(const Face& f, double u, double v) {
  const Domain d = f.surface->domain();
  const auto wrap = [](double x, double lo, double hi) {
    const double p = hi - lo, slack = 1e-12 * p;
    if (x < lo - slack || x > hi + slack) x -= std::floor((x - lo) / p) * p;
    return x;
  };
  return {f.surface->periodicU() ? wrap(u, d.u0, d.u1) : u, f.surface->periodicV() ? wrap(v, d.v0, d.v1) : v};
}

void PrintTo(const Case& c, std::ostream* os) { *os << caseName(c); }

class CadFaces : public ::testing::TestWithParam<Case> {};

TEST_P(CadFaces, NothingSkippedAndAgreesWithOcct) {
  const test::TempDir dir;
  const occt::CadDocument doc = document(GetParam(), dir);
  // Fine polylines, so that the area is checked to 1e-6 on curved trims too.
  occt::ConvertOptions options;
  options.relativeTolerance = 1e-8;
  const CadModel m = occt::convertDocument(caseName(GetParam()), doc, options);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();

  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer ex(doc.shape, TopAbs_FACE); ex.More(); ex.Next()) faces.push_back(TopoDS::Face(ex.Current()));
  ASSERT_FALSE(faces.empty());
  ASSERT_EQ(m.faces.size(), faces.size());

  for (const Face& f : m.faces) {
    SCOPED_TRACE("face " + std::to_string(f.sourceIndex));
    ASSERT_TRUE(f.trim);
    if (getenv("DBG")) { const Domain dd = f.surface->domain(); fprintf(stderr, "domain %.6f %.6f %.6f %.6f per %d %d\n", dd.u0, dd.u1, dd.v0, dd.v1, f.surface->periodicU(), f.surface->periodicV());
      for (const auto& l : f.trim->loops()) { Domain e{1e9,-1e9,1e9,-1e9}; for (auto& p : l.polyline) { e.u0=std::min(e.u0,p.x()); e.u1=std::max(e.u1,p.x()); e.v0=std::min(e.v0,p.y()); e.v1=std::max(e.v1,p.y()); } fprintf(stderr, " loop %zu pts area %.6f [%.6f %.6f]x[%.6f %.6f]\n", l.polyline.size(), signedArea(l.polyline), e.u0,e.u1,e.v0,e.v1); } }
    // Trims within the surface's domain.
    const Domain d = f.surface->domain(), x = f.trim->extent();
    const double su = 1e-7 * d.width(), sv = 1e-7 * d.height();
    EXPECT_TRUE(x.u0 >= d.u0 - su && x.u1 <= d.u1 + su && x.v0 >= d.v0 - sv && x.v1 <= d.v1 + sv)
        << "trim [" << x.u0 << ", " << x.u1 << "] x [" << x.v0 << ", " << x.v1 << "], domain [" << d.u0 << ", "
        << d.u1 << "] x [" << d.v0 << ", " << d.v1 << "]";

    // A grid over OCCT's face, classified by OCCT: the face itself when its
    // surface is a B-spline, else NurbsConvert's (the parameters the native
    // face shares). (NurbsConvert may move a hole of a face on a periodic
    // B-spline a period away from its outer loop.)
    const TopoDS_Face& own = faces[f.sourceIndex];
    const bool bspline = !Handle(Geom_BSplineSurface)::DownCast(BRep_Tool::Surface(own)).IsNull();
    const TopoDS_Face conv = bspline ? TopoDS::Face(own.Oriented(TopAbs_FORWARD)) : test::occtConverted(own);
    const Handle(Geom_Surface) s = BRep_Tool::Surface(conv);
    BRepTopAdaptor_FClass2d classifier(conv, Precision::PConfusion());
    double u0, u1, v0, v1;
    BRepTools::UVBounds(conv, u0, u1, v0, v1);
    const double scale = test::faceDiagonal(f);
    const double band = 4.0 * f.trim->tolerance() + 2.0 * BRep_Tool::MaxTolerance(conv, TopAbs_EDGE);
    int inside = 0, outside = 0, worstAt = -1;
    double worst = 0.0, worstD = 0.0;
    constexpr int n = 41;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        // The box and a little around it.
        double u = u0 + (u1 - u0) * (-0.05 + 1.1 * i / n), v = v0 + (v1 - v0) * (-0.05 + 1.1 * j / n);
        const Vec2 q = withinDomain(f, u, v);
        const bool inDomain = d.contains(q.x(), q.y());
        // OCCT's state of the surface point: (u, v) or, in periodic
        // directions, the same point a period away.
        TopAbs_State st = TopAbs_OUT;
        for (int ku = -1; ku <= 1 && st != TopAbs_IN; ++ku)
          for (int kv = -1; kv <= 1 && st != TopAbs_IN; ++kv) {
            if ((ku != 0 && !f.surface->periodicU()) || (kv != 0 && !f.surface->periodicV())) continue;
            const gp_Pnt2d at(u + ku * d.width(), v + kv * d.height());
            // Outside the box of its pcurves a point is outside the face
            // (OCCT's classifiers may wrap such points back).
            if (at.X() < u0 - 1e-9 || at.X() > u1 + 1e-9 || at.Y() < v0 - 1e-9 || at.Y() > v1 + 1e-9) continue;
            TopAbs_State s1 = classifier.Perform(at);
            // FClass2d classifies against polygons of the edges: where it
            // and the native trim disagree, OCCT's exact classifier decides.
            if (s1 != TopAbs_ON && (s1 == TopAbs_IN) != (inDomain && f.inside(q.x(), q.y())))
              s1 = BRepClass_FaceClassifier(conv, at, Precision::PConfusion()).State();
            if (s1 == TopAbs_IN) {
              u = at.X();
              v = at.Y();
            }
            if (s1 != TopAbs_OUT) st = s1;
          }
        if (st == TopAbs_ON) continue;
        if (inDomain) {
          const SurfaceDerivs sd = f.surface->derivs(q.x(), q.y(), 1);
          const double sigma = std::min(sd.su.norm(), sd.sv.norm());
          if (!(f.trim->distanceToBoundary(q) * sigma > band)) continue;  // too near the boundary to tell
        }
        if (st == TopAbs_IN) {
          ASSERT_TRUE(inDomain) << "(" << u << ", " << v << ") is inside OCCT's face, outside the native domain";
          EXPECT_TRUE(f.inside(q.x(), q.y())) << "(" << u << ", " << v << ") -> (" << q.x() << ", " << q.y() << ")";
          ++inside;
          gp_Pnt p;
          gp_Vec du, dv;
          s->D1(u, v, p, du, dv);
          const SurfaceDerivs sd = f.surface->derivs(q.x(), q.y(), 1);
          const double e = (sd.p - Vec3(p.X(), p.Y(), p.Z())).norm() / scale;
          const double ed = std::max((sd.su - Vec3(du.X(), du.Y(), du.Z())).norm(),
                                     (sd.sv - Vec3(dv.X(), dv.Y(), dv.Z())).norm()) /
                            std::max(du.Magnitude(), dv.Magnitude());
          if (e > worst) worstAt = i * 1000 + j;
          worst = std::max(worst, e);
          worstD = std::max(worstD, ed);
        } else {
          EXPECT_FALSE(inDomain && f.inside(q.x(), q.y())) << "(" << u << ", " << v << ") is outside OCCT's face";
          ++outside;
        }
      }
    EXPECT_LE(worst, 1e-9) << "at grid point " << worstAt;
    EXPECT_LE(worstD, 1e-9);
    EXPECT_GT(inside, 200);
    EXPECT_GT(outside + inside, 400);
  }

  GProp_GProps props;
  BRepGProp::SurfaceProperties(doc.shape, props, 1e-10);
  const double area = GetParam().shape.area > 0.0 ? GetParam().shape.area : props.Mass();
  EXPECT_NEAR(test::integrate(m.faces, 320).area, area, 1e-6 * area);
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const Shape& s : kShapes)
    for (Route r : {Route::Direct, Route::Step, Route::Iges}) out.push_back({s, r});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Seams, CadFaces, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return caseName(info.param); });

// A face the native evaluator cannot hold (degree 16) is skipped and named,
// and keeps its number: the face after it is still face 1. A face met twice
// is drawn once, and its warning is not a skipped face's.
TEST(CadFacesSkipped, KeepTheirNumbersAndAreNamed) {
  TColgp_Array2OfPnt poles(1, 17, 1, 2);
  for (int i = 1; i <= 17; ++i)
    for (int j = 1; j <= 2; ++j) poles(i, j) = gp_Pnt(i, j, std::sin(0.4 * i));
  const TopoDS_Face high = BRepBuilderAPI_MakeFace(new Geom_BezierSurface(poles), Precision::Confusion()).Face();
  const TopoDS_Shape cyl = faceOn(new Geom_CylindricalSurface(kAxes, 1.5), -30 * kDeg, 60 * kDeg, 0, 2);
  TopoDS_Compound c;
  BRep_Builder b;
  b.MakeCompound(c);
  b.Add(c, high);
  b.Add(c, cyl);
  b.Add(c, cyl);
  occt::CadDocument doc;
  doc.shape = c;
  const CadModel m = occt::convertDocument("skips", doc);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].sourceIndex, 1);
  EXPECT_EQ(m.sourceFaceCount, 3);
  ASSERT_EQ(m.warnings.size(), 2u);
  EXPECT_EQ(m.warnings[0].rfind("face 0: skipped (", 0), 0u) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find("degree 16"), std::string::npos) << m.warnings[0];
  EXPECT_TRUE(isSkippedFaceWarning(m.warnings[0]));
  EXPECT_EQ(m.warnings[1], "face 2: the same face as face 1 (drawn once)");
  EXPECT_FALSE(isSkippedFaceWarning(m.warnings[1]));
}

}  // namespace
}  // namespace silimp
