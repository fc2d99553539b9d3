#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <IGESCAFControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Precision.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <filesystem>
#include <functional>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/cad/occt_nurbs.hpp"
#include "io/cad/occt_session.hpp"
#include "io/cad/occt_units.hpp"

namespace silimp::occt {
namespace {

// A wire from a trimming loop: one edge per trim curve, its pcurve the
// curve itself; 3-D curves are built afterwards on the face.
TopoDS_Wire loopWire(const TrimLoop& loop, const Handle(Geom_Surface)& s) {
  BRepBuilderAPI_MakeWire mw;
  BRep_Builder b;
  for (const TrimCurve& tc : loop.curves) {
    const Handle(Geom2d_BSplineCurve) c = toOcct(tc.curve);
    BRepBuilderAPI_MakeEdge me(c, s, c->FirstParameter(), c->LastParameter());
    if (!me.IsDone()) throw InputError("a trim curve cannot be made an edge");
    TopoDS_Edge e = me.Edge();
    if (tc.degenerate) b.Degenerated(e, Standard_True);
    mw.Add(e);
    if (!mw.IsDone()) throw InputError("trim curves do not join head to tail");
  }
  return mw.Wire();
}

TopoDS_Face occtFace(const Face& f) {
  const NurbsSurface* ns = f.nurbs();
  if (!ns) throw InputError("not a NURBS surface");
  const Handle(Geom_BSplineSurface) s = toOcct(*ns);
  TopoDS_Face face;
  if (!f.trim || f.trim->empty()) {
    face = BRepBuilderAPI_MakeFace(s, Precision::Confusion()).Face();
  } else {
    const auto& loops = f.trim->loops();
    // The outer loop: the counter-clockwise one of largest area.
    std::size_t outer = 0;
    double best = -1.0;
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const double a = signedArea(loops[k].polyline);
      if (a > best) {
        best = a;
        outer = k;
      }
    }
    BRepBuilderAPI_MakeFace mf(s, loopWire(loops[outer], s), Standard_True);
    for (std::size_t k = 0; k < loops.size(); ++k)
      if (k != outer) mf.Add(loopWire(loops[k], s));
    if (!mf.IsDone()) throw InputError("its trim does not make a face");
    face = mf.Face();
    BRepLib::BuildCurves3d(face);
  }
  if (f.reversed) face.Reverse();
  return face;
}

void setStatic(const char* name, const std::string& value) {
  if (!Interface_Static::SetCVal(name, value.c_str()))
    throw InputError(std::string("OCCT refused ") + name + " = " + value);
}

// An XDE document holding the faces with their names and colours, in the
// given unit: as sub-shapes of one compound (STEP keeps sub-shape names),
// or as one top-level shape each (OCCT's IGES writer names only those).
struct WriteDocument {
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  WriteDocument(const std::string& path, const std::vector<Face>& faces, const LengthUnit& unit, bool topLevelFaces) {
    app->NewDocument("MDTV-XCAF", doc);
    XCAFDoc_DocumentTool::SetLengthUnit(doc, unit.millimetres, UnitsMethods_LengthUnit_Millimeter);
    std::vector<TopoDS_Face> made;
    TopoDS_Compound c;
    BRep_Builder b;
    b.MakeCompound(c);
    for (std::size_t i = 0; i < faces.size(); ++i) {
      try {
        made.push_back(occtFace(faces[i]));
      } catch (const InputError& e) {
        throw InputError("face " + std::to_string(i) + ": " + e.what());
      }
      b.Add(c, made.back());
    }
    const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    const Handle(XCAFDoc_ColorTool) colors = XCAFDoc_DocumentTool::ColorTool(doc->Main());
    TDF_Label top;
    if (!topLevelFaces) {
      top = shapes->AddShape(c, Standard_False);
      TDataStd_Name::Set(top, TCollection_ExtendedString(std::filesystem::path(path).stem().string().c_str(), true));
    }
    for (std::size_t i = 0; i < faces.size(); ++i) {
      if (!topLevelFaces && faces[i].name.empty() && !faces[i].color) continue;
      const TDF_Label l = topLevelFaces ? shapes->AddShape(made[i], Standard_False) : shapes->AddSubShape(top, made[i]);
      if (l.IsNull()) continue;
      if (!faces[i].name.empty()) TDataStd_Name::Set(l, TCollection_ExtendedString(faces[i].name.c_str(), true));
      if (faces[i].color) {
        const Vec3& rgb = *faces[i].color;
        colors->SetColor(l, Quantity_Color(rgb.x(), rgb.y(), rgb.z(), Quantity_TOC_sRGB), XCAFDoc_ColorSurf);
      }
    }
  }
  ~WriteDocument() {
    if (!doc.IsNull() && doc->IsOpened()) app->Close(doc);
  }
};

// Builds the document and writes it through `write(doc, unit, tmpPath)`,
// atomically, holding OCCT's exchange lock.
void writeFaces(const std::string& path, const std::vector<Face>& faces, const std::string& unit, const char* what,
                bool topLevelFaces,
                const std::function<void(const Handle(TDocStd_Document)&, const LengthUnit&, const std::string&)>& write) {
  initSession();
  const LengthUnit u = unitByName(unit);
  std::lock_guard lock(exchangeMutex());
  writeAtomically(path, [&](const std::string& tmp) {
    guarded(path, what, [&] {
      WriteDocument d(path, faces, u, topLevelFaces);
      write(d.doc, u, tmp);
    });
  });
}

void writeStepDocument(const Handle(TDocStd_Document)& doc, const LengthUnit& u, const std::string& tmp) {
  // Read when the writer is made: set first.
  setStatic("write.step.schema", "AP214IS");
  setStatic("write.step.unit", occtUnitName(u));
  STEPCAFControl_Writer w;
  w.SetColorMode(true);
  w.SetNameMode(true);
  w.SetLayerMode(false);
  w.SetPropsMode(false);
  if (!w.Transfer(doc, STEPControl_AsIs)) throw InputError("the faces could not be transferred to STEP");
  if (w.Write(tmp.c_str()) != IFSelect_RetDone) throw InputError("cannot write the file");
}

void writeIgesDocument(const Handle(TDocStd_Document)& doc, const LengthUnit& u, const std::string& tmp) {
  setStatic("write.iges.unit", occtUnitName(u));
  // Trimmed surfaces (entity 144), which every IGES reader takes. IGES
  // faces have no orientation flag: OCCT reverses the surface's u of a
  // reversed face instead (same outward normal, other parameters).
  setStatic("write.iges.brep.mode", "Faces");
  IGESCAFControl_Writer w;
  w.SetColorMode(true);
  w.SetNameMode(true);
  w.SetLayerMode(false);
  if (!w.Transfer(doc)) throw InputError("the faces could not be transferred to IGES");
  if (!w.Write(tmp.c_str())) throw InputError("cannot write the file");
}

}  // namespace

void writeCad(const std::string& path, const std::vector<Face>& faces, FileFormat format, const std::string& unit) {
  switch (format) {
    case FileFormat::Step: return writeFaces(path, faces, unit, "writing STEP", false, writeStepDocument);
    case FileFormat::Iges: return writeFaces(path, faces, unit, "writing IGES", true, writeIgesDocument);
    default: break;
  }
  throw std::invalid_argument(std::string("writeCad: cannot write ") + fileFormatName(format) + " files");
}

}  // namespace silimp::occt
