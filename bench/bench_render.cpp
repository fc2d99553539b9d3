// Render speed (paper §3 Algorithm 1 and §4, Fig. 12): the dinner scene to a
// 1024 x 1024 SVG (target: at most 500 ms wall for the whole `silimp render`
// on 2 threads), stage by stage, against OpenCASCADE's hidden-line removal of
// the same STEP shape seen from the same camera in the same run: discrete
// (BRepMesh_IncrementalMesh + HLRBRep_PolyAlgo) and exact (HLRBRep_Algo).
//
//   bench_render [--scene=FILE] [--keep-freed-memory] [benchmark flags]
//
//   Render/...       in-process, from the loaded Scene (1 and 2 threads);
//                    Render/SecondView draws another view with a kept
//                    SceneRenderer (no importance, no fixed strokes again);
//                    Render/ToneSeeds what seed counts that follow the tone add;
//                    Render/FrontView the default view's choice of side
//   Load/...         loadScene (the STEP through the OCCT module)
//   Process/...      `silimp render FILE -o OUT.svg --quiet` as a child process
//   Occt/...         the baseline (silhouettes and sharp edges only)
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/wait.h>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <HLRAlgo_Projector.hxx>
#include <HLRBRep_Algo.hxx>
#include <HLRBRep_HLRToShape.hxx>
#include <HLRBRep_PolyAlgo.hxx>
#include <HLRBRep_PolyHLRToShape.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "bench_support.hpp"
#include "core/parallel.hpp"
#include "io/load.hpp"
#include "render/front_view.hpp"
#include "render/render_scene.hpp"
#include "render/seed_density.hpp"
#include "render/svg_writer.hpp"
#include "strokes/generate.hpp"

extern char** environ;

namespace silimp {
namespace {

std::string g_scenePath;

std::string scenePath() {
  static const std::string p = g_scenePath.empty() ? bench::sceneFile("dinner") : g_scenePath;
  if (p.empty()) throw std::runtime_error("bench_render: scenes/dinner/dinner.json not found (use --scene=FILE)");
  return p;
}

std::string svgOut() { return (std::filesystem::temp_directory_path() / "bench_render.svg").string(); }

// The loaded scene and each stage's input, made once.
struct Fixture {
  Scene scene;
  RenderOptions options;
  std::shared_ptr<const PreparedScene> prepared;
  FixedStrokes fixed;
  SceneView view;
  std::vector<Stroke> strokes;
  std::vector<StrokePiece> pieces;
};

ViewRequest sceneView(const Scene& s) { return ViewRequest{s.camera, s.width, s.height}; }

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.scene = loadScene(scenePath());
    PrepareOptions po;
    po.importance = x.options.importance;
    x.prepared = std::make_shared<const PreparedScene>(x.scene, po);
    x.fixed = fixedStrokes(*x.prepared);
    x.view = prepareView(*x.prepared, sceneView(x.scene), x.options);
    x.strokes = generateStrokes(*x.prepared, x.fixed, x.view.camera.view());
    VisibilityOptions vo;
    vo.spacing = x.options.sampleSpacing;
    vo.keepHidden = x.scene.style.hidden == HiddenStyle::Dashed;
    x.pieces = splitByVisibility(x.strokes, *x.prepared, *x.view.buffer, vo);
    std::cerr << "scene: " << scenePath() << ", " << x.scene.faceCount() << " faces, "
              << x.view.tessellation.triangleCount() << " triangles, " << x.strokes.size() << " strokes ("
              << x.fixed.strokes.size() << " view-independent)\n";
    return x;
  }();
  return f;
}

void BM_RenderToSvg(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const RenderResult r = renderScene(f.scene, f.options);
    writeSvg(r.drawing, svgOut());
  }
}

// A view of a kept SceneRenderer from another direction (the scene's own
// turned 40 degrees about the vertical): what each frame of an orbit or each
// view of a batch costs once the scene is prepared.
void BM_SecondView(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const SceneRenderer renderer(f.prepared, f.options);
  ViewRequest other = sceneView(f.scene);
  const Vec3 d = f.view.camera.forward();
  const Eigen::AngleAxisd turn(40.0 * M_PI / 180.0, f.view.camera.up());
  other.camera.direction = Vec3(turn * d);
  other.camera.eye.reset();
  other.camera.target.reset();
  for (auto _ : state) writeSvg(renderer.render(other).drawing, svgOut());
}

void BM_Prepare(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  PrepareOptions po;
  po.importance = f.options.importance;
  for (auto _ : state) benchmark::DoNotOptimize(PreparedScene(f.scene, po).partCount());
}

// The default view's choice of side (render/front_view.hpp), which a view
// with no direction set pays before framing: against Render/PrepareView.
void BM_FrontView(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(frontView(*f.prepared, Vec3::UnitZ(), defaultViewDirection()));
}

void BM_PrepareView(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  double tess = 0, depth = 0;
  for (auto _ : state) {
    const SceneView v = prepareView(*f.prepared, sceneView(f.scene), f.options);
    tess += v.msTessellate;
    depth += v.msDepth;
  }
  state.counters["tessellate_ms"] = tess / double(state.iterations());
  state.counters["depth_ms"] = depth / double(state.iterations());
}

// What seed counts that follow the tone add to a view (render/seed_density.hpp):
// the projected areas and the depth buffer's outline estimate.
void BM_ToneSeeds(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(toneSeeds(*f.prepared, f.view).seeds.data());
}

// The thinning of the seeded strokes to the tone after visibility
// (render/seed_density.hpp's thinToTone), on the view's own seeds with the
// headroom a render gives them: against Render/PrepareView and
// Render/ViewStrokes. Copying the strokes between runs is not timed. Needs a
// scene whose counts follow the tone (--scene=FILE of a shared file).
void BM_ThinToTone(benchmark::State& state) {
  const Fixture& f = fixture();
  if (!f.scene.style.followsTone()) {
    state.SkipWithError("the scene's seed counts are given: pass --scene=FILE of one that follows the tone");
    return;
  }
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const ToneSeeds tone = toneSeeds(*f.prepared, f.view, kToneHeadroom);
  FixedStrokes own = fixedStrokes(*f.prepared, &tone);
  const auto toned = own.tonedSeeds;
  const std::vector<Stroke> strokes = generateStrokes(*f.prepared, std::move(own), f.view.camera.view());
  VisibilityOptions vo;
  vo.spacing = f.options.sampleSpacing;
  const std::vector<StrokePiece> pieces = splitByVisibility(strokes, *f.prepared, *f.view.buffer, vo);
  const StrokeStyle drawn = strokeStyleFor(*f.prepared, f.view.camera.width(), f.view.camera.height());
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<Stroke> s = strokes;
    std::vector<StrokePiece> p = pieces;
    state.ResumeTiming();
    benchmark::DoNotOptimize(thinToTone(*f.prepared, tone, toned, drawn, s, p));
  }
  state.counters["strokes"] = double(strokes.size());
}

void BM_Importance(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(computeImportance(f.scene, f.options.importance).surfaceNormalizer);
}

void BM_Strokes(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(generateStrokes(*f.prepared, f.view.camera.view()).size());
}

void BM_ViewStrokes(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(generateStrokes(*f.prepared, f.fixed, f.view.camera.view()).size());
}

void BM_Visibility(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  VisibilityOptions vo;
  vo.spacing = f.options.sampleSpacing;
  vo.keepHidden = f.scene.style.hidden == HiddenStyle::Dashed;
  for (auto _ : state) benchmark::DoNotOptimize(splitByVisibility(f.strokes, *f.prepared, *f.view.buffer, vo).size());
}

void BM_StyleAndSvg(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const Drawing d = drawStrokes(f.pieces, f.strokes, strokeStyleFor(f.scene.style), f.scene.width, f.scene.height);
    writeSvg(d, svgOut());
  }
}

// After the first iteration the OCCT module is already open: this is the
// reading and conversion alone (Process/ includes the opening).
void BM_LoadScene(benchmark::State& state) {
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const std::string path = scenePath();
  for (auto _ : state) benchmark::DoNotOptimize(loadScene(path).faceCount());
}

void BM_LoadRenderWrite(benchmark::State& state) {
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const std::string path = scenePath();
  for (auto _ : state) {
    const Scene s = loadScene(path);
    writeSvg(renderScene(s).drawing, svgOut());
  }
}

// The whole command as a user runs it: exec, dynamic linking, opening the
// OCCT module, loading, rendering, writing, exit.
void BM_SilimpProcess(benchmark::State& state) {
  std::error_code ec;
  const std::string exe = (std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / "silimp").string();
  const std::string threads = std::to_string(state.range(0)), path = scenePath(), out = svgOut();
  std::vector<std::string> args{exe, "render", path, "-o", out, "--quiet", "--threads", threads};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (auto _ : state) {
    pid_t pid = 0;
    if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("cannot start " + exe);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(exe + " render failed");
  }
}

// ---- OpenCASCADE baseline --------------------------------------------------

// The scene's STEP file (the first object's), read with OCCT alone.
const TopoDS_Shape& occtShape() {
  static const TopoDS_Shape shape = [] {
    const std::filesystem::path step = std::filesystem::path(scenePath()).replace_extension(".step");
    STEPControl_Reader r;
    if (r.ReadFile(step.string().c_str()) != IFSelect_RetDone) throw std::runtime_error(step.string() + ": unreadable");
    r.TransferRoots();
    return r.OneShape();
  }();
  return shape;
}

// Our framed camera as an HLR projector: the projection plane through the
// target, its normal towards the eye, focus at the eye.
HLRAlgo_Projector occtProjector(const Camera& c) {
  const gp_Pnt o(c.target().x(), c.target().y(), c.target().z());
  const gp_Dir z(-c.forward().x(), -c.forward().y(), -c.forward().z());
  const gp_Dir x(c.right().x(), c.right().y(), c.right().z());
  const gp_Ax2 ax(o, z, x);
  if (c.projection() == Projection::Orthographic) return HLRAlgo_Projector(ax);
  return HLRAlgo_Projector(ax, (c.target() - c.eye()).norm());
}

// The meshing tolerance: ours (a quarter of an output pixel) at the
// target's depth.
double occtDeflection(const Camera& c) { return 0.25 * c.pixelSize(c.depthOf(c.target())); }

int edgeCount(const TopoDS_Shape& s) {
  int n = 0;
  if (s.IsNull()) return 0;
  for (TopExp_Explorer ex(s, TopAbs_EDGE); ex.More(); ex.Next()) ++n;
  return n;
}

void BM_OcctMeshPolyHlr(benchmark::State& state) {
  const Camera& cam = fixture().view.camera;
  TopoDS_Shape shape = occtShape();
  const bool parallel = state.range(0) > 1;
  int edges = 0, triangles = 0;
  for (auto _ : state) {
    BRepTools::Clean(shape);
    BRepMesh_IncrementalMesh mesh(shape, occtDeflection(cam), Standard_False, 0.5, parallel);
    Handle(HLRBRep_PolyAlgo) algo = new HLRBRep_PolyAlgo(shape);
    algo->Projector(occtProjector(cam));
    algo->Update();
    HLRBRep_PolyHLRToShape out;
    out.Update(algo);
    edges = edgeCount(out.VCompound()) + edgeCount(out.OutLineVCompound()) + edgeCount(out.Rg1LineVCompound());
  }
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(TopoDS::Face(ex.Current()), loc);
    if (!t.IsNull()) triangles += t->NbTriangles();
  }
  state.counters["visible_edges"] = edges;
  state.counters["triangles"] = triangles;
}

void BM_OcctMesh(benchmark::State& state) {
  const Camera& cam = fixture().view.camera;
  TopoDS_Shape shape = occtShape();
  const bool parallel = state.range(0) > 1;
  for (auto _ : state) {
    BRepTools::Clean(shape);
    BRepMesh_IncrementalMesh mesh(shape, occtDeflection(cam), Standard_False, 0.5, parallel);
  }
}

void BM_OcctExactHlr(benchmark::State& state) {
  const Camera& cam = fixture().view.camera;
  const TopoDS_Shape& shape = occtShape();
  int edges = 0;
  for (auto _ : state) {
    Handle(HLRBRep_Algo) algo = new HLRBRep_Algo();
    algo->Add(shape);
    algo->Projector(occtProjector(cam));
    algo->Update();
    algo->Hide();
    HLRBRep_HLRToShape out(algo);
    edges = edgeCount(out.VCompound()) + edgeCount(out.OutLineVCompound()) + edgeCount(out.Rg1LineVCompound());
  }
  state.counters["visible_edges"] = edges;
}

BENCHMARK(BM_RenderToSvg)->Name("Render/Full")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SecondView)->Name("Render/SecondView")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Prepare)->Name("Render/Prepare")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrontView)->Name("Render/FrontView")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PrepareView)->Name("Render/PrepareView")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ToneSeeds)->Name("Render/ToneSeeds")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ThinToTone)->Name("Render/ThinToTone")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Importance)->Name("Render/Importance")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Strokes)->Name("Render/Strokes")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ViewStrokes)->Name("Render/ViewStrokes")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Visibility)->Name("Render/Visibility")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StyleAndSvg)->Name("Render/StyleAndSvg")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LoadScene)->Name("Load/Scene")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LoadRenderWrite)->Name("Load/SceneRenderWrite")->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SilimpProcess)->Name("Process/SilimpRender")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OcctMesh)->Name("Occt/Mesh")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OcctMeshPolyHlr)->Name("Occt/MeshPolyHlr")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OcctExactHlr)->Name("Occt/ExactHlr")->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace silimp

int main(int argc, char** argv) {
  return silimp::bench::benchmarkMain(argc, argv, silimp::bench::sceneOption(silimp::g_scenePath));
}
