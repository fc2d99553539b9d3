#include <BRep_Builder.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <IGESData_IGESEntity.hxx>
#include <StepData_StepModel.hxx>
#include <StepShape_Face.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_MapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <XSControl_WorkSession.hxx>

#include <algorithm>
#include <optional>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/cad/cad_document.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/cad/occt_session.hpp"
#include "io/cad/declared_counts.hpp"

namespace silimp::occt {
namespace {

FileFormat detectFormat(const std::string& path) {
  const FileFormat f = cadFormat(path, fileHead(path));
  if (f == FileFormat::Unknown) throw InputError(path + ": not a STEP or IGES file");
  return f;
}

// An XDE document, closed when done.
struct Document {
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  Document() { app->NewDocument("MDTV-XCAF", doc); }
  ~Document() {
    if (!doc.IsNull() && doc->IsOpened()) app->Close(doc);
  }
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;
};

const char* statusText(IFSelect_ReturnStatus s) {
  switch (s) {
    case IFSelect_RetVoid: return "nothing to read";
    case IFSelect_RetError: return "cannot be read (not a file of this format?)";
    case IFSelect_RetFail: return "is not a readable file of this format (syntax errors)";
    case IFSelect_RetStop: return "reading stopped";
    default: return "cannot be read";
  }
}

// What the file says it holds, for the check that it all came through:
// its faces (STEP faces; IGES bounded and trimmed surfaces and faces, or
// its surfaces where it has none of those) and the entities that failed
// OCCT's checks made while reading (the syntactic ones: the semantic pass
// over the whole model costs about a tenth of a load, and bad types, missing
// parameters and dangling references are all caught while reading). Counted
// before the reader is gone.
bool isIgesFace(int type) { return type == 143 || type == 144 || type == 510; }
bool isIgesSurface(int type) {
  return type == 108 || type == 114 || type == 118 || type == 120 || type == 122 || type == 128 || type == 140 ||
         (type >= 190 && type <= 198);
}

void countDeclared(XSControl_Reader& r, CadDocument& out) {
  const Handle(Interface_InterfaceModel) model = r.WS()->Model();
  if (model.IsNull()) return;
  out.entities = model->NbEntities();
  int faces = 0, surfaces = 0;
  for (int i = 1; i <= out.entities; ++i) {
    const Handle(Standard_Transient) e = model->Value(i);
    if (out.format == FileFormat::Step) {
      faces += e->IsKind(STANDARD_TYPE(StepShape_Face));
    } else if (const Handle(IGESData_IGESEntity) g = Handle(IGESData_IGESEntity)::DownCast(e); !g.IsNull()) {
      faces += isIgesFace(g->TypeNumber());
      // Independent ones only: not the support of a trimmed surface.
      surfaces += isIgesSurface(g->TypeNumber()) && g->SubordinateStatus() == 0;
    }
  }
  out.declaredFaces = faces > 0 ? faces : surfaces;
  Interface_CheckIterator checks = r.WS()->ModelCheckList(Standard_False);
  for (checks.Start(); checks.More(); checks.Next()) out.faultyEntities += checks.Value()->HasFailed();
}

void readStep(const std::string& path, Document& d, CadDocument& out, bool attributes) {
  STEPCAFControl_Reader r;
  configureReader(r, attributes);
  const IFSelect_ReturnStatus st = r.ReadFile(path.c_str());
  if (st != IFSelect_RetDone) throw InputError(std::string("STEP file ") + statusText(st));
  if (r.NbRootsForTransfer() == 0) throw InputError("no shapes in the STEP file");
  out.unit = stepFileUnit(Handle(StepData_StepModel)::DownCast(r.Reader().WS()->Model()));
  // The document's unit is the unit the transfer produces: the file's own.
  XCAFDoc_DocumentTool::SetLengthUnit(d.doc, out.unit.millimetres, UnitsMethods_LengthUnit_Millimeter);
  if (!r.Transfer(d.doc)) throw InputError("no shapes could be transferred from the STEP file");
  countDeclared(r.ChangeReader(), out);
}

void readIges(const std::string& path, Document& d, CadDocument& out, bool attributes) {
  IGESCAFControl_Reader r;
  configureReader(r, attributes);
  const IFSelect_ReturnStatus st = r.ReadFile(path.c_str());
  if (st != IFSelect_RetDone) throw InputError(std::string("IGES file ") + statusText(st));
  const Handle(IGESData_IGESModel) model = Handle(IGESData_IGESModel)::DownCast(r.Model());
  if (model.IsNull() || r.NbRootsForTransfer() == 0) throw InputError("no shapes in the IGES file");
  out.unit = igesFileUnit(model);
  XCAFDoc_DocumentTool::SetLengthUnit(d.doc, out.unit.millimetres, UnitsMethods_LengthUnit_Millimeter);
  if (!r.Transfer(d.doc)) throw InputError("no shapes could be transferred from the IGES file");
  countDeclared(r, out);
}

// Which other trim curve each trim curve meets across its edge: the faces
// that share a file edge (TopTools_ShapeMapHasher: same edge, same
// location) in the order we converted them.
// `trims[f]`: face f's trim (null: none).
void linkNeighbours(const std::vector<Trim*>& trims, const std::vector<std::vector<TopoDS_Edge>>& edges) {
  TopTools_IndexedMapOfShape ids;
  std::vector<std::vector<std::pair<int, int>>> uses;
  for (int f = 0; f < static_cast<int>(trims.size()); ++f)
    for (int c = 0; c < static_cast<int>(edges[f].size()); ++c) {
      const int id = ids.Add(edges[f][c]);
      if (id > static_cast<int>(uses.size())) uses.resize(id);
      uses[id - 1].emplace_back(f, c);
    }
  for (int f = 0; f < static_cast<int>(trims.size()); ++f) {
    if (!trims[f]) continue;
    Trim& trim = *trims[f];
    for (int c = 0; c < static_cast<int>(edges[f].size()); ++c) {
      const auto& u = uses[ids.FindIndex(edges[f][c]) - 1];
      TrimCurve& tc = trim.curveAt(c);
      for (const auto& [g, d] : u)
        if (g != f) {  // another face: the first one (non-manifold edges have more)
          tc.neighborFace = g;
          tc.neighborCurve = d;
          break;
        }
      if (tc.neighborFace < 0)
        for (const auto& [g, d] : u)
          if (g == f && d != c) {  // a seam: the same face across it
            tc.neighborFace = g;
            tc.neighborCurve = d;
            break;
          }
    }
  }
}

}  // namespace

void configureReader(STEPCAFControl_Reader& r, bool attributes) {
  r.SetColorMode(attributes);
  r.SetNameMode(attributes);
  r.SetLayerMode(false);
  r.SetPropsMode(false);
  r.SetSHUOMode(false);
  r.SetGDTMode(false);
  r.SetMatMode(false);
  r.SetViewMode(false);
}

void configureReader(IGESCAFControl_Reader& r, bool attributes) {
  r.SetColorMode(attributes);
  r.SetNameMode(attributes);
  r.SetLayerMode(false);
}

namespace {

// One attempt at reading the file into `out`.
void readInto(const std::string& path, CadDocument& out, bool attributes) {
  Interface_Static::SetIVal("read.stepcaf.subshapes.name", attributes ? 1 : 0);
  Document d;
  if (out.format == FileFormat::Step)
    readStep(path, d, out, attributes);
  else
    readIges(path, d, out, attributes);
  const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(d.doc->Main());
  TDF_LabelSequence free;
  shapes->GetFreeShapes(free);
  if (free.Length() == 1) {
    out.shape = XCAFDoc_ShapeTool::GetShape(free(1));
  } else {
    TopoDS_Compound c;
    BRep_Builder b;
    b.MakeCompound(c);
    for (int i = 1; i <= free.Length(); ++i) {
      const TopoDS_Shape s = XCAFDoc_ShapeTool::GetShape(free(i));
      if (!s.IsNull()) b.Add(c, s);
    }
    out.shape = c;
  }
  if (attributes) out.styles = FaceStyles::collect(d.doc);
}

}  // namespace

CadDocument readDocument(const std::string& path) {
  initSession();
  CadDocument out;
  out.format = detectFormat(path);
  std::uint64_t declared = 0;
  bool ended = false;
  if (out.format == FileFormat::Step) {
    const StepInstances instances = scanStepInstances(path);
    if (instances.repeated)
      throw InputError(path + ": entity #" + std::to_string(instances.repeated) +
                       " is defined more than once (a STEP file's instance names must be unique)");
    declared = instances.count;
    ended = instances.ended;
  } else {
    declared = igesDeclaredEntities(path);
    ended = declared > 0;
  }
  std::lock_guard lock(exchangeMutex());
  std::string failure;
  for (const bool attributes : {true, false}) {
    try {
      catchingSignals([&] { readInto(path, out, attributes); });
      if (!attributes) out.warnings.push_back("names and colours not read (OCCT failed on them: " + failure + ")");
      break;
    } catch (const InputError& e) {
      Interface_Static::SetIVal("read.stepcaf.subshapes.name", 1);
      rethrowWithFile(path, e);
    } catch (...) {
      failure = describeCurrentException();
      if (!attributes) {
        Interface_Static::SetIVal("read.stepcaf.subshapes.name", 1);
        throw InputError(path + ": reading failed (" + failure + ")");
      }
      const FileFormat format = out.format;
      out = CadDocument();
      out.format = format;
    }
  }
  Interface_Static::SetIVal("read.stepcaf.subshapes.name", 1);
  out.declaredEntities = static_cast<int>(std::min<std::uint64_t>(declared, 1u << 30));
  out.cutShort = !ended;
  return out;
}

CadModel convertDocument(const std::string& path, const CadDocument& doc, const ConvertOptions& options) {
  CadModel model;
  model.format = doc.format;
  model.warnings = doc.warnings;
  model.unit = doc.unit.name;
  model.metersPerUnit = doc.unit.millimetres * 1e-3;

  std::vector<TopoDS_Face> all;
  guarded(path, "exploring faces", [&] {
    for (TopExp_Explorer ex(doc.shape, TopAbs_FACE); ex.More(); ex.Next()) all.push_back(TopoDS::Face(ex.Current()));
  });
  model.sourceFaceCount = static_cast<int>(all.size());
  {
    std::vector<std::string> lost;
    const auto count = [](int n, int of, const char* what) {
      return std::to_string(n) + " of " + std::to_string(of) + " " + what;
    };
    if (doc.cutShort) lost.push_back(doc.format == FileFormat::Step ? "the file ends early (no END-ISO-10303-21;)"
                                                                     : "the file ends early (no terminate section)");
    if (doc.declaredEntities > doc.entities)
      lost.push_back(count(doc.declaredEntities - doc.entities, doc.declaredEntities, "entities could not be parsed"));
    if (doc.declaredFaces > model.sourceFaceCount)
      lost.push_back(count(doc.declaredFaces - model.sourceFaceCount, doc.declaredFaces, "faces could not be read"));
    if (doc.faultyEntities > 0) lost.push_back(count(doc.faultyEntities, doc.entities, "entities failed OCCT's checks"));
    std::string w(kPartialReadPrefix);
    for (std::size_t i = 0; i < lost.size(); ++i) w += (i ? "; " : "") + lost[i];
    if (!lost.empty()) model.warnings.push_back(w);
  }
  if (all.empty()) throw InputError(path + ": no faces");

  // A face met again (same face, same location) is one surface drawn once.
  std::vector<int> first(all.size(), -1);
  {
    TopTools_IndexedMapOfShape seen;
    std::vector<int> at;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const int n = seen.Extent();
      const int id = seen.Add(all[i]);
      if (id > n) at.push_back(static_cast<int>(i));
      else first[i] = at[id - 1];
    }
  }

  struct Result {
    std::optional<ConvertedFace> face;
    std::string error;
  };
  std::vector<Result> results(all.size());
  parallelFor(all.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if (first[i] >= 0) continue;
      try {
        catchingSignals([&] { results[i].face = convertFace(all[i], options); });
      } catch (...) {
        results[i].error = describeCurrentException();
      }
    }
  });

  std::vector<std::vector<TopoDS_Edge>> edges;
  std::vector<Trim*> trims;  // the faces' trims, ours alone until returned
  for (std::size_t i = 0; i < all.size(); ++i) {
    const FaceStyle* style = doc.styles.find(all[i]);
    std::string label = "face " + std::to_string(i);
    if (style && !style->name.empty()) label += " ('" + style->name + "')";
    if (first[i] >= 0) {
      model.warnings.push_back(label + ": the same face as face " + std::to_string(first[i]) + " (drawn once)");
      continue;
    }
    Result& r = results[i];
    if (!r.face) {
      model.warnings.push_back(label + ": skipped (" + r.error + ")");
      continue;
    }
    if (!r.face->warning.empty()) model.warnings.push_back(label + ": " + r.face->warning);
    Face f = std::move(r.face->face);
    f.sourceIndex = static_cast<int>(i);
    if (style) {
      f.name = style->name;
      f.color = style->color;
    }
    model.faces.push_back(std::move(f));
    edges.push_back(std::move(r.face->edges));
    trims.push_back(r.face->trim.get());
  }
  if (model.faces.empty()) throw InputError(path + ": no faces could be converted (" + model.warnings.back() + ")");
  guarded(path, "linking faces", [&] { linkNeighbours(trims, edges); });
  return model;
}

CadModel readCad(const std::string& path) { return convertDocument(path, readDocument(path)); }

}  // namespace silimp::occt
