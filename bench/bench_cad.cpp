// STEP/IGES import (io/cad) against OpenCASCADE's own reading of the same
// files (paper §2.2 input; target: at most 25 % on top of OCCT's XDE read
// and transfer), and point-in-trim classification, Trim::inside against
// BRepTopAdaptor_FClass2d (target: at most 200 ns a query).
//
//   bench_cad --benchmark_filter=Import     import of each shared file (and
//                                           its two halves, ReadDocument and
//                                           ConvertFaces)
//   bench_cad --benchmark_filter=Classify   queries per second
//   bench_cad --benchmark_filter=Irit       IRIT's text (io/irit_reader) against
//                                           the same surfaces converted to STEP
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESData_IGESModel.hxx>
#include <Precision.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <StepData_StepModel.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XSControl_WorkSession.hxx>
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "bench_support.hpp"
#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "io/cad/cad_document.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/cad/occt_session.hpp"
#include "io/irit_reader.hpp"

namespace silimp {
namespace {

const char* const kFiles[] = {
    "cad/step/screw.step",         "cad/step/linkrods.step", "cad/step/trj2_io1-ca-214.stp",
    "cad/step/bug27693_cornetta-step.stp", "cad/iges/bearing.iges", "cad/iges/hammer.iges",
    "cad/iges/sunglasses_lens.igs", "cad/iges/ship_kcs.igs",  "cad/iges/marsCapsule.igs",
};

std::string baseName(const std::string& rel) { return rel.substr(rel.find_last_of('/') + 1); }

// What readCad asks of OCCT, and nothing more: the XDE reader with names
// and colours, the file's unit as the document's, ReadFile and Transfer.
void occtReadTransfer(const std::string& path, bool step) {
  occt::initSession();
  Handle(TDocStd_Document) doc;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
  if (step) {
    STEPCAFControl_Reader r;
    occt::configureReader(r, true);
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone) throw std::runtime_error(path + ": unreadable");
    const occt::LengthUnit u = occt::stepFileUnit(Handle(StepData_StepModel)::DownCast(r.Reader().WS()->Model()));
    XCAFDoc_DocumentTool::SetLengthUnit(doc, u.millimetres, UnitsMethods_LengthUnit_Millimeter);
    r.Transfer(doc);
  } else {
    IGESCAFControl_Reader r;
    occt::configureReader(r, true);
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone) throw std::runtime_error(path + ": unreadable");
    const occt::LengthUnit u = occt::igesFileUnit(Handle(IGESData_IGESModel)::DownCast(r.Model()));
    XCAFDoc_DocumentTool::SetLengthUnit(doc, u.millimetres, UnitsMethods_LengthUnit_Millimeter);
    r.Transfer(doc);
  }
  XCAFApp_Application::GetApplication()->Close(doc);
}

void BM_OcctReadTransfer(benchmark::State& state, const std::string& path) {
  const bool step = path.find("/step/") != std::string::npos;
  for (auto _ : state) occtReadTransfer(path, step);
}

// The whole of readCad: the same reading, then every face converted.
void BM_ReadCad(benchmark::State& state, const std::string& path) {
  ThreadLimit limit(static_cast<int>(state.range(0)));
  std::size_t faces = 0;
  for (auto _ : state) faces = occt::readCad(path).faces.size();
  state.counters["faces"] = static_cast<double>(faces);
}

// The IRIT reader on the whole file.
void BM_ReadIrit(benchmark::State& state, const std::string& path) {
  std::size_t faces = 0;
  for (auto _ : state) faces = readIrit(path).faces.size();
  state.counters["faces"] = static_cast<double>(faces);
}

// Its first half alone: OCCT's reading, the free shapes and the styles.
void BM_ReadDocument(benchmark::State& state, const std::string& path) {
  for (auto _ : state) benchmark::DoNotOptimize(occt::readDocument(path).styles.size());
}

// Its second half alone.
void BM_ConvertFaces(benchmark::State& state, const std::string& path) {
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const occt::CadDocument doc = occt::readDocument(path);
  for (auto _ : state) benchmark::DoNotOptimize(occt::convertDocument(path, doc).faces.size());
}

// Random (u, v) over each face's trim extent, the same for both classifiers.
struct Queries {
  CadModel model;
  std::vector<TopoDS_Face> converted;  // BRepBuilderAPI_NurbsConvert's faces: (u, v) shared with ours
  std::vector<std::vector<Vec2>> points;
};

const Queries& queries(const std::string& path) {
  static std::map<std::string, std::unique_ptr<Queries>> cache;
  auto& q = cache[path];
  if (q) return *q;
  q = std::make_unique<Queries>();
  const occt::CadDocument doc = occt::readDocument(path);
  q->model = occt::convertDocument(path, doc);
  std::vector<TopoDS_Face> all;
  for (TopExp_Explorer ex(doc.shape, TopAbs_FACE); ex.More(); ex.Next()) all.push_back(TopoDS::Face(ex.Current()));
  Rng rng(11);
  for (const Face& f : q->model.faces) {
    BRepBuilderAPI_NurbsConvert conv(all[f.sourceIndex].Oriented(TopAbs_FORWARD), Standard_True);
    q->converted.push_back(TopoDS::Face(conv.Shape().Oriented(TopAbs_FORWARD)));
    const Domain e = f.trim->extent();
    std::vector<Vec2> pts(1000);
    for (Vec2& p : pts) p = Vec2(rng.uniform(e.u0, e.u1), rng.uniform(e.v0, e.v1));
    q->points.push_back(std::move(pts));
  }
  return *q;
}

void BM_ClassifyTrimInside(benchmark::State& state, const std::string& path) {
  const Queries& q = queries(path);
  std::size_t n = 0, in = 0;
  for (auto _ : state) {
    for (std::size_t f = 0; f < q.model.faces.size(); ++f) {
      const Trim& t = *q.model.faces[f].trim;
      for (const Vec2& p : q.points[f]) in += t.inside(p.x(), p.y());
      n += q.points[f].size();
    }
  }
  benchmark::DoNotOptimize(in);
  state.SetItemsProcessed(static_cast<int64_t>(n));
}

void BM_ClassifyOcctFClass2d(benchmark::State& state, const std::string& path) {
  const Queries& q = queries(path);
  std::vector<std::unique_ptr<BRepTopAdaptor_FClass2d>> cls;  // built once per face, as cached in use
  for (const TopoDS_Face& f : q.converted) cls.push_back(std::make_unique<BRepTopAdaptor_FClass2d>(f, Precision::PConfusion()));
  std::size_t n = 0, in = 0;
  for (auto _ : state) {
    for (std::size_t f = 0; f < cls.size(); ++f) {
      for (const Vec2& p : q.points[f]) in += cls[f]->Perform(gp_Pnt2d(p.x(), p.y())) == TopAbs_IN;
      n += q.points[f].size();
    }
  }
  benchmark::DoNotOptimize(in);
  state.SetItemsProcessed(static_cast<int64_t>(n));
}

}  // namespace
}  // namespace silimp

int main(int argc, char** argv) {
  using namespace silimp;
  for (const char* rel : kFiles) {
    const std::string path = bench::sharedData(rel);
    if (path.empty()) continue;
    const std::string name = baseName(rel);
    benchmark::RegisterBenchmark(("Import/OcctReadTransfer/" + name).c_str(), BM_OcctReadTransfer, path)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("Import/ReadCad/" + name).c_str(), BM_ReadCad, path)
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("Import/ReadDocument/" + name).c_str(), BM_ReadDocument, path)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("Import/ConvertFaces/" + name).c_str(), BM_ConvertFaces, path)
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("Classify/TrimInside/" + name).c_str(), BM_ClassifyTrimInside, path);
    benchmark::RegisterBenchmark(("Classify/OcctFClass2d/" + name).c_str(), BM_ClassifyOcctFClass2d, path);
  }
  // The B-58 as IRIT wrote it, and as OCCT converted it to STEP.
  const std::string itd = bench::sharedData("cad/irit/ai_b58.itd"), step = bench::sharedData("cad/irit/ai_b58.step");
  if (!itd.empty())
    benchmark::RegisterBenchmark("Irit/ReadIrit/ai_b58.itd", BM_ReadIrit, itd)->Unit(benchmark::kMillisecond)->UseRealTime();
  if (!step.empty())
    benchmark::RegisterBenchmark("Irit/ReadCad/ai_b58.step", BM_ReadCad, step)
        ->Arg(1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  return bench::benchmarkMain(argc, argv);
}
