#include "io/cad/occt_hlr.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <GCPnts_QuasiUniformDeflection.hxx>
#include <HLRAlgo_Projector.hxx>
#include <HLRBRep_Algo.hxx>
#include <HLRBRep_HLRToShape.hxx>
#include <HLRBRep_PolyAlgo.hxx>
#include <HLRBRep_PolyHLRToShape.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "io/cad/cad_document.hpp"
#include "io/cad/occt_session.hpp"

namespace silimp::occt {
namespace {

gp_Dir dir(const Vec3& v) { return gp_Dir(v.x(), v.y(), v.z()); }

// The outward normal of `face` at the point of `edge` with parameter t (null
// where the surface has none there, at a pole).
std::optional<gp_Vec> normalAlong(const TopoDS_Edge& edge, const TopoDS_Face& face, double t) {
  double f = 0.0, l = 0.0;
  const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(edge, face, f, l);
  if (pc.IsNull()) return std::nullopt;
  const gp_Pnt2d uv = pc->Value(t);
  BRepAdaptor_Surface s(face);
  gp_Pnt p;
  gp_Vec du, dv;
  s.D1(uv.X(), uv.Y(), p, du, dv);
  gp_Vec n = du.Crossed(dv);
  if (n.Magnitude() <= 1e-12 * (du.Magnitude() * dv.Magnitude() + 1e-300)) return std::nullopt;
  n.Normalize();
  return face.Orientation() == TopAbs_REVERSED ? n.Reversed() : n;
}

// Marks every edge between two faces whose outward normals stay within
// `angle` of each other along it (sampled at 9 points) as a smooth (G1)
// join, which hidden-line removal then reports apart from sharp edges.
// (BRepLib::EncodeRegularity misses joins whose pcurves only approximate
// each other, as untrimmed IGES patches have.)
void encodeSmoothJoins(const TopoDS_Shape& shape, double angle) {
  TopTools_IndexedDataMapOfShapeListOfShape facesOf;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, facesOf);
  BRep_Builder builder;
  const double cosLimit = std::cos(angle);
  for (int i = 1; i <= facesOf.Extent(); ++i) {
    const TopTools_ListOfShape& faces = facesOf(i);
    if (faces.Extent() != 2) continue;
    const TopoDS_Edge& edge = TopoDS::Edge(facesOf.FindKey(i));
    const TopoDS_Face f1 = TopoDS::Face(faces.First()), f2 = TopoDS::Face(faces.Last());
    double a = 0.0, b = 0.0;
    BRep_Tool::Range(edge, a, b);
    bool smooth = true;
    for (int k = 0; k <= 8 && smooth; ++k) {
      const double t = a + (b - a) * k / 8.0;
      const std::optional<gp_Vec> n1 = normalAlong(edge, f1, t), n2 = normalAlong(edge, f2, t);
      if (n1 && n2) smooth = n1->Dot(*n2) >= cosLimit;
    }
    if (smooth) builder.Continuity(edge, f1, f2, GeomAbs_G1);
  }
}

// The edges of a result compound as polylines in the scene's frame: the
// projector's plane coordinates (x, y) mapped back through its axes onto the
// plane through the axes' location (the projector measures (x, y) from the
// scene's origin, whatever the location).
void collect(const TopoDS_Shape& compound, const HLRAlgo_Projector& projector, const gp_Ax2& axes, double chord,
             std::vector<std::vector<Vec3>>& out) {
  if (compound.IsNull()) return;
  const gp_Dir X = axes.XDirection(), Y = axes.YDirection();
  double x0 = 0.0, y0 = 0.0, z0 = 0.0;
  projector.Project(axes.Location(), x0, y0, z0);
  const gp_Pnt o(axes.Location().X() - x0 * X.X() - y0 * Y.X(), axes.Location().Y() - x0 * X.Y() - y0 * Y.Y(),
                 axes.Location().Z() - x0 * X.Z() - y0 * Y.Z());
  for (TopExp_Explorer ex(compound, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(ex.Current());
    BRepAdaptor_Curve curve(edge);
    GCPnts_QuasiUniformDeflection sampler(curve, chord);
    if (!sampler.IsDone() || sampler.NbPoints() < 2) continue;
    std::vector<Vec3> line;
    for (int i = 1; i <= sampler.NbPoints(); ++i) {
      const gp_Pnt p = sampler.Value(i);
      line.emplace_back(o.X() + p.X() * X.X() + p.Y() * Y.X(), o.Y() + p.X() * X.Y() + p.Y() * Y.Y(),
                        o.Z() + p.X() * X.Z() + p.Y() * Y.Z());
    }
    out.push_back(std::move(line));
  }
}

}  // namespace

HlrLines hiddenLines(const std::string& path, const HlrView& view, const HlrOptions& options, double chord) {
  CadDocument doc = readDocument(path);
  HlrLines lines;
  guarded(path, "hidden-line removal", [&] {
    TopoDS_Shape shape = doc.shape;
    if (options.sewTolerance > 0.0) {
      BRepBuilderAPI_Sewing sewing(options.sewTolerance);
      sewing.Add(shape);
      sewing.Perform();
      if (!sewing.SewedShape().IsNull()) shape = sewing.SewedShape();
    }
    // Edges whose faces meet at less than the crease angle are smooth joins.
    if (options.smoothAngleDegrees > 0.0) encodeSmoothJoins(shape, options.smoothAngleDegrees * M_PI / 180.0);
    // The projector's z points towards the viewer. Its origin is the world's:
    // the exact algorithm's output leaves out the projector's translation
    // while the polygonal one applies it, and an orthographic view needs none.
    const gp_Ax2 axes(gp_Pnt(0.0, 0.0, 0.0), dir(-view.forward), dir(view.right));
    const HLRAlgo_Projector projector(axes);
    if (options.exact) {
      Handle(HLRBRep_Algo) algo = new HLRBRep_Algo();
      algo->Add(shape);
      algo->Projector(projector);
      algo->Update();
      algo->Hide();
      HLRBRep_HLRToShape out(algo);
      collect(out.VCompound(), projector, axes, chord, lines.sharp);
      collect(out.OutLineVCompound(), projector, axes, chord, lines.outlines);
      collect(out.Rg1LineVCompound(), projector, axes, chord, lines.smooth);
      collect(out.RgNLineVCompound(), projector, axes, chord, lines.smooth);
    } else {
      BRepTools::Clean(shape);
      BRepMesh_IncrementalMesh mesh(shape, options.deflection, Standard_False, 0.5, Standard_True);
      Handle(HLRBRep_PolyAlgo) algo = new HLRBRep_PolyAlgo(shape);
      algo->Projector(projector);
      algo->Update();
      HLRBRep_PolyHLRToShape out;
      out.Update(algo);
      collect(out.VCompound(), projector, axes, chord, lines.sharp);
      collect(out.OutLineVCompound(), projector, axes, chord, lines.outlines);
      collect(out.Rg1LineVCompound(), projector, axes, chord, lines.smooth);
      collect(out.RgNLineVCompound(), projector, axes, chord, lines.smooth);
    }
  });
  return lines;
}

}  // namespace silimp::occt
