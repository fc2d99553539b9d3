#include "io/cad/occt_hlr.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <GCPnts_QuasiUniformDeflection.hxx>
#include <HLRAlgo_Projector.hxx>
#include <HLRBRep_Algo.hxx>
#include <HLRBRep_HLRToShape.hxx>
#include <HLRBRep_PolyAlgo.hxx>
#include <HLRBRep_PolyHLRToShape.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

#include <cmath>

#include "core/error.hpp"
#include "io/cad/cad_document.hpp"
#include "io/cad/occt_session.hpp"

namespace silimp::occt {
namespace {

gp_Dir dir(const Vec3& v) { return gp_Dir(v.x(), v.y(), v.z()); }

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
    if (options.smoothAngleDegrees > 0.0) BRepLib::EncodeRegularity(shape, options.smoothAngleDegrees * M_PI / 180.0);
    // The projector's z points towards the viewer.
    const gp_Ax2 axes(gp_Pnt(view.target.x(), view.target.y(), view.target.z()), dir(-view.forward), dir(view.right));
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
