#include "io/cad/cad_styles.hpp"

#include <Quantity_Color.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <vector>

namespace silimp::occt {
namespace {

using StyleMap = NCollection_DataMap<TopoDS_Shape, FaceStyle, TopTools_ShapeMapHasher>;

struct Collector {
  Handle(XCAFDoc_ColorTool) colors;
  StyleMap& out;

  FaceStyle own(const TDF_Label& label) const {
    FaceStyle s;
    Handle(TDataStd_Name) name;
    if (label.FindAttribute(TDataStd_Name::GetID(), name)) s.name = TCollection_AsciiString(name->Get()).ToCString();
    Quantity_Color c;
    if (colors->GetColor(label, XCAFDoc_ColorSurf, c) || colors->GetColor(label, XCAFDoc_ColorGen, c)) {
      double r, g, b;
      c.Values(r, g, b, Quantity_TOC_sRGB);
      s.color = Vec3(r, g, b);
    }
    return s;
  }

  static void fill(FaceStyle& s, const FaceStyle& from) {
    if (s.name.empty()) s.name = from.name;
    if (!s.color) s.color = from.color;
  }

  // `outer`: styles of the enclosing instances and assemblies, most
  // specific first (each instance before the assembly holding it).
  void visit(const TDF_Label& label, const TopLoc_Location& loc, const std::vector<FaceStyle>& outer) {
    const FaceStyle mine = own(label);
    if (XCAFDoc_ShapeTool::IsAssembly(label)) {
      TDF_LabelSequence comps;
      XCAFDoc_ShapeTool::GetComponents(label, comps, Standard_False);
      for (int i = 1; i <= comps.Length(); ++i) {
        TDF_Label ref;
        if (!XCAFDoc_ShapeTool::GetReferredShape(comps(i), ref)) continue;
        std::vector<FaceStyle> chain{own(comps(i)), mine};
        chain.insert(chain.end(), outer.begin(), outer.end());
        visit(ref, loc * XCAFDoc_ShapeTool::GetLocation(comps(i)), chain);
      }
      return;
    }
    const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(label);
    if (shape.IsNull()) return;
    // Sub-shape labels: faces, and containers (shells, solids) by the
    // faces they hold.
    StyleMap faceOwn;
    std::vector<std::pair<TopTools_IndexedMapOfShape, FaceStyle>> containers;
    TDF_LabelSequence subs;
    XCAFDoc_ShapeTool::GetSubShapes(label, subs);
    for (int i = 1; i <= subs.Length(); ++i) {
      const FaceStyle s = own(subs(i));
      if (s.empty()) continue;
      const TopoDS_Shape sub = XCAFDoc_ShapeTool::GetShape(subs(i));
      if (sub.IsNull()) continue;
      if (sub.ShapeType() == TopAbs_FACE) {
        faceOwn.Bind(sub, s);
      } else {
        containers.emplace_back();
        TopExp::MapShapes(sub, TopAbs_FACE, containers.back().first);
        containers.back().second = s;
      }
    }
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    for (int i = 1; i <= faces.Extent(); ++i) {
      const TopoDS_Shape& f = faces(i);
      FaceStyle s;
      if (const FaceStyle* fo = faceOwn.Seek(f)) s = *fo;
      for (const auto& [members, cs] : containers)
        if (members.Contains(f)) fill(s, cs);
      if (!outer.empty()) fill(s, outer.front());  // the instance
      fill(s, mine);
      for (std::size_t k = 1; k < outer.size(); ++k) fill(s, outer[k]);
      // A face met again (in another group) keeps what it got first.
      const TopoDS_Shape key = f.Moved(loc);
      if (!s.empty() && !out.IsBound(key)) out.Bind(key, s);
    }
  }
};

}  // namespace

FaceStyles FaceStyles::collect(const Handle(TDocStd_Document)& doc) {
  FaceStyles styles;
  const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  Collector c{XCAFDoc_DocumentTool::ColorTool(doc->Main()), styles.map_};
  TDF_LabelSequence free;
  shapes->GetFreeShapes(free);
  for (int i = 1; i <= free.Length(); ++i) c.visit(free(i), TopLoc_Location(), {});
  return styles;
}

}  // namespace silimp::occt
