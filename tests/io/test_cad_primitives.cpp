// Faces on analytic surfaces (spheres with poles, cones with apexes, tori,
// revolutions, extrusions, boolean results, moved shapes): converted like
// BRepBuilderAPI_NurbsConvert converts them but without its reprojection
// of every pcurve, and checked against it, BRepTopAdaptor_FClass2d and
// BRepGProp.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <Geom2d_Curve.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Precision.hxx>
#include <Geom_Ellipse.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
#include <gtest/gtest.h>

#include <functional>

#include "cad_checks.hpp"
#include "io/cad/cad_document.hpp"

namespace silimp {
namespace {

struct Primitive {
  const char* name;
  std::function<TopoDS_Shape()> make;
  bool solid;  // closed: the enclosed volume is checked too
  // The same geometry for BRepGProp when `make`'s is hard on it.
  std::function<TopoDS_Shape()> reference = {};
};

TopoDS_Shape revolvedBSpline() {
  TColgp_Array1OfPnt poles(1, 4);
  poles(1) = gp_Pnt(1, 0, 0);
  poles(2) = gp_Pnt(2, 0, 1);
  poles(3) = gp_Pnt(0.5, 0, 2);
  poles(4) = gp_Pnt(1.5, 0, 3);
  TColStd_Array1OfReal knots(1, 2);
  knots(1) = 0;
  knots(2) = 1;
  TColStd_Array1OfInteger mults(1, 2);
  mults.Init(4);
  const TopoDS_Edge e = BRepBuilderAPI_MakeEdge(new Geom_BSplineCurve(poles, knots, mults, 3)).Edge();
  return BRepPrimAPI_MakeRevol(e, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 1.5 * M_PI).Shape();
}

TopoDS_Shape extrudedEllipse() {
  const TopoDS_Edge e = BRepBuilderAPI_MakeEdge(new Geom_Ellipse(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0, 1.0),
                                                0.3, 2.5).Edge();
  return BRepPrimAPI_MakePrism(e, gp_Vec(0.2, 0.1, 3.0)).Shape();
}

TopoDS_Shape drilledBlock() {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(4.0, 3.0, 2.0).Shape();
  const TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(2, 1.5, -1), gp_Dir(0, 0, 1)), 0.8, 4.0).Shape();
  return BRepAlgoAPI_Cut(box, hole).Shape();
}

TopoDS_Shape movedSphere() {
  gp_Trsf t;
  t.SetRotation(gp_Ax1(gp_Pnt(1, 2, 3), gp_Dir(1, 1, 0)), 0.7);
  gp_Trsf m;
  m.SetTranslation(gp_Vec(5, -2, 1));
  return BRepPrimAPI_MakeSphere(1.5, -0.5, 1.2, 5.0).Shape().Moved(TopLoc_Location(m * t));
}

// A periodic B-spline cylinder face, with its pcurves one period past the
// surface's own parameter range when `shifted` (files do this): the trim is
// brought back. (BRepGProp's area of the shifted face is 0.2 % off: the
// unshifted face is the reference.)
TopoDS_Shape periodicFace(bool shifted) {
  const Handle(Geom_Surface) cyl = new Geom_RectangularTrimmedSurface(
      new Geom_CylindricalSurface(gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 1.5), 0.0, 2.0, Standard_False);
  const Handle(Geom_BSplineSurface) bs = GeomConvert::SurfaceToBSplineSurface(cyl);
  if (!bs->IsUPeriodic()) bs->SetUPeriodic();
  double u0, u1, v0, v1;
  bs->Bounds(u0, u1, v0, v1);
  const double period = u1 - u0;
  const TopoDS_Face f =
      BRepBuilderAPI_MakeFace(bs, u0 + 0.3 * period, u0 + 0.8 * period, v0, v1, Precision::Confusion()).Face();
  if (!shifted) return f;
  // MakeFace keeps the pcurves within one period: move them a period on.
  BRep_Builder b;
  for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    double first, last;
    const Handle(Geom2d_Curve) c = BRep_Tool::CurveOnSurface(e, f, first, last);
    b.UpdateEdge(e, Handle(Geom2d_Curve)::DownCast(c->Translated(gp_Vec2d(period, 0.0))), f, BRep_Tool::Tolerance(e));
  }
  double a0, a1, c0, c1;
  BRepTools::UVBounds(f, a0, a1, c0, c1);
  EXPECT_GT(a0, u1);
  return f;
}

const Primitive kPrimitives[] = {
    {"shifted_periodic_bspline", [] { return periodicFace(true); }, false, [] { return periodicFace(false); }},
    {"sphere", [] { return BRepPrimAPI_MakeSphere(2.0).Shape(); }, true},
    {"sphere_part", [] { return BRepPrimAPI_MakeSphere(1.0, -M_PI / 4, M_PI / 3, 1.5 * M_PI).Shape(); }, true},
    {"cone_apex", [] { return BRepPrimAPI_MakeCone(1.0, 0.0, 2.0).Shape(); }, true},
    {"cone_part", [] { return BRepPrimAPI_MakeCone(1.5, 0.5, 2.0, 2.0).Shape(); }, true},
    {"cylinder_half", [] { return BRepPrimAPI_MakeCylinder(1.0, 3.0, M_PI).Shape(); }, true},
    {"torus", [] { return BRepPrimAPI_MakeTorus(3.0, 1.0).Shape(); }, true},
    {"torus_part", [] { return BRepPrimAPI_MakeTorus(3.0, 1.0, 2.0).Shape(); }, true},
    {"revolved_bspline", revolvedBSpline, false},
    {"extruded_ellipse", extrudedEllipse, false},
    {"drilled_block", drilledBlock, true},
    {"moved_sphere_part", movedSphere, true},
};

class CadPrimitive : public ::testing::TestWithParam<Primitive> {};

void checkShape(const TopoDS_Shape& shape, const CadModel& m, const Primitive& prim, const std::string& what) {
  const bool solid = prim.solid;
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) faces.push_back(TopoDS::Face(ex.Current()));
  ASSERT_EQ(m.faces.size(), faces.size()) << what;
  for (const Face& f : m.faces) {
    // Trims within the surface's domain (periodic ones brought into it).
    const Domain d = f.surface->domain(), x = f.trim->extent();
    const double su = 1e-7 * d.width(), sv = 1e-7 * d.height();
    EXPECT_TRUE(x.u0 >= d.u0 - su && x.u1 <= d.u1 + su && x.v0 >= d.v0 - sv && x.v1 <= d.v1 + sv)
        << what << " face " << f.sourceIndex;
    const TopoDS_Face conv = test::occtConverted(faces[f.sourceIndex]);
    const test::EvalError e = test::compareEvaluation(conv, f, test::faceDiagonal(f), 9);
    EXPECT_LE(e.point, 1e-9) << what << " face " << f.sourceIndex;
    EXPECT_LE(e.derivative, 1e-9) << what << " face " << f.sourceIndex;
    EXPECT_LE(e.normal, 1e-7) << what << " face " << f.sourceIndex;
    const double band = 2.0 * f.trim->tolerance() + 2.0 * BRep_Tool::MaxTolerance(conv, TopAbs_EDGE);
    const test::ClassifyResult r = test::compareClassification(conv, f, band, 1000, 7 + f.sourceIndex);
    EXPECT_EQ(r.disagree, 0) << what << " face " << f.sourceIndex << ": " << r.first;
    EXPECT_GT(r.checked, 300) << what << " face " << f.sourceIndex;
  }
  GProp_GProps area;
  BRepGProp::SurfaceProperties(prim.reference ? prim.reference() : shape, area, 1e-7);
  const test::Integrals ours = test::integrate(m.faces);
  EXPECT_NEAR(ours.area, area.Mass(), 1e-3 * area.Mass()) << what;
  if (solid) {
    GProp_GProps vol;
    BRepGProp::VolumeProperties(shape, vol, 1e-7);
    EXPECT_NEAR(ours.volume, vol.Mass(), 1e-3 * vol.Mass()) << what;
  }
}

TEST_P(CadPrimitive, ConvertsWithoutNurbsConvert) {
  occt::CadDocument doc;
  doc.shape = GetParam().make();
  for (TopExp_Explorer ex(doc.shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const occt::ConvertedFace c = occt::convertFace(TopoDS::Face(ex.Current()));
    EXPECT_NE(c.route, occt::SurfaceRoute::NurbsConvert) << GetParam().name;
    EXPECT_TRUE(c.warning.empty()) << c.warning;
  }
  checkShape(doc.shape, occt::convertDocument(GetParam().name, doc), GetParam(), "mapped");
}

TEST_P(CadPrimitive, NurbsConvertRouteAgrees) {
  occt::CadDocument doc;
  doc.shape = GetParam().make();
  occt::ConvertOptions o;
  o.alwaysNurbsConvert = true;
  checkShape(doc.shape, occt::convertDocument(GetParam().name, doc, o), GetParam(), "NurbsConvert");
}

TEST_P(CadPrimitive, SeamsAndPolesAreMarked) {
  occt::CadDocument doc;
  doc.shape = GetParam().make();
  const CadModel m = occt::convertDocument(GetParam().name, doc);
  int seams = 0, poles = 0;
  for (const Face& f : m.faces)
    for (int c = 0; c < f.trim->curveCount(); ++c) {
      const TrimCurve& tc = f.trim->curveAt(c);
      seams += tc.seam;
      poles += tc.degenerate;
      if (tc.degenerate) {  // one point in 3-D
        const auto [a, b] = tc.curve.domain();
        const Vec2 p = tc.curve.point(a), q = tc.curve.point(b);
        EXPECT_LE((f.surface->point(p.x(), p.y()) - f.surface->point(q.x(), q.y())).norm(), 1e-7);
      }
      if (tc.seam) {
        EXPECT_EQ(tc.neighborFace, &f - m.faces.data());
      }
    }
  const std::string n = GetParam().name;
  if (n == "sphere" || n == "torus" || n == "cone_apex") {
    EXPECT_GT(seams, 0);
  }
  if (n == "sphere") {
    EXPECT_EQ(poles, 2);
  }
  if (n == "cone_apex") {
    EXPECT_EQ(poles, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, CadPrimitive, ::testing::ValuesIn(kPrimitives),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace silimp
