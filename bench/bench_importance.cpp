// Silhouette importance at scale (paper §2.1, §2.2, §3), each beside a
// baseline from the same run (the machine is shared and noisy):
//  * Theorem 1 on a ~1.1M-triangle mesh, adjacency included (target <= 60 ms
//    on 2 threads), beside the same pass on 1 thread and a plain loop over the
//    triangle normals;
//  * the importance maps of a 40-surface scene at 256 x 256 per surface
//    (target <= 50 ms on 2 threads), beside 1 thread. --scene=FILE benchmarks a
//    scene file (e.g. scenes/dinner/dinner.json) instead of the synthetic one.
#include <benchmark/benchmark.h>

#include <cstring>

#include "bench_support.hpp"
#include "core/memory.hpp"
#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "importance/mesh_importance.hpp"
#include "importance/scene_importance.hpp"
#include "io/load.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/knots.hpp"

namespace silimp {
namespace {

std::string gScenePath;  // --scene=FILE

const TriMesh& bigMesh() {
  const TriMesh& m = bench::millionTriangleBunny();
  if (m.triangles.empty())
    throw std::runtime_error("bench_importance: ../shared/data/mesh/stanford-bunny.obj not found");
  return m;
}

// Theorem 1 from scratch: adjacency, face normals, alpha/pi per edge, with
// every array allocated in the loop (as meshImportance does).
void BM_MeshEdgeImportance(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const long faults = bench::minorFaults();
  for (auto _ : state) {
    const MeshTopology topo = buildTopology(m);
    const FaceGeometry faces = faceGeometry(m);  // as meshImportance computes them
    // The output on huge pages, as meshImportance allocates it.
    std::vector<float> edge;
    std::vector<std::uint8_t> info;
    resizeHuge(edge, topo.edgeCount());
    resizeHuge(info, topo.edgeCount());
    edgeImportance(m, topo, faces.normals, edge, info);
    benchmark::DoNotOptimize(edge.data());
  }
  state.counters["faults"] = bench::faultCounter(bench::minorFaults() - faults);
  state.counters["triangles"] = static_cast<double>(m.triangles.size());
}
BENCHMARK(BM_MeshEdgeImportance)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The parts: adjacency alone, and Theorem 1 alone on a built adjacency.
void BM_MeshTopologyOnly(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const long faults = bench::minorFaults();
  for (auto _ : state) benchmark::DoNotOptimize(buildTopology(m).edges.data());
  state.counters["faults"] = bench::faultCounter(bench::minorFaults() - faults);
}
BENCHMARK(BM_MeshTopologyOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_MeshEdgesOnly(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const MeshTopology topo = buildTopology(m);
  std::vector<float> edge(topo.edgeCount());
  std::vector<std::uint8_t> info(topo.edgeCount());
  const FaceGeometry faces = faceGeometry(m);
  const long faults = bench::minorFaults();
  for (auto _ : state) {
    edgeImportance(m, topo, faces.normals, edge, info);
    benchmark::DoNotOptimize(edge.data());
  }
  state.counters["faults"] = bench::faultCounter(bench::minorFaults() - faults);
}
BENCHMARK(BM_MeshEdgesOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// Baseline: one plain serial pass computing every triangle's unit normal.
void BM_BaselineTriangleNormals(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  std::vector<Vec3> n(m.triangles.size());
  for (auto _ : state) {
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const Eigen::Vector3i& f = m.triangles[t];
      n[t] = (m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]).normalized();
    }
    benchmark::DoNotOptimize(n.data());
  }
}
BENCHMARK(BM_BaselineTriangleNormals)->Unit(benchmark::kMillisecond)->UseRealTime();

// The synthetic scene: 40 faces, like the paper's dinner scene (Fig. 12,
// "mostly bi-cubic and bi-quadratic"): 10 spheres and tori and 10 vases
// (rational biquadratic surfaces of revolution), 20 bicubic B-spline
// patches of 8 x 8 poles, half of them trimmed by a 64-gon disc.
Scene syntheticScene() {
  Scene sc;
  SceneObject obj;
  obj.name = "synthetic";
  Rng rng(40);
  const auto add = [&](NurbsSurface s, std::shared_ptr<const Trim> trim = nullptr) {
    Face f;
    f.surface = std::make_shared<NurbsSurface>(std::move(s));
    f.trim = std::move(trim);
    f.sourceIndex = static_cast<int>(obj.faces.size());
    obj.faces.push_back(std::move(f));
  };
  for (int k = 0; k < 10; ++k) {
    const Vec3 c(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0, 2));
    if (k % 2)
      add(sphere(c, rng.uniform(0.5, 1.5)));
    else
      add(torus(c, rng.uniform(1.0, 1.5), rng.uniform(0.2, 0.5)));
  }
  for (int k = 0; k < 10; ++k) {  // vases: a quadratic profile of 6 poles, revolved
    std::vector<Vec3> prof;
    for (int j = 0; j < 6; ++j) prof.emplace_back(rng.uniform(0.3, 1.2), 0.0, 0.5 * j);
    const NurbsCurve3 profile(2, clampedUniformKnots(2, 6), prof);
    add(revolve(profile, Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), 0), Vec3::UnitZ()));
  }
  for (int k = 0; k < 20; ++k) {
    std::vector<Vec3> poles;
    const Vec3 o(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-1, 1));
    const double a = rng.uniform(2, 8), b = rng.uniform(2, 8);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        const double x = i / 7.0, y = j / 7.0;
        poles.push_back(o + Vec3(3 * x, 3 * y, 0.4 * std::sin(a * x) * std::cos(b * y)));
      }
    const std::vector<double> kn = clampedUniformKnots(3, 8);
    std::shared_ptr<const Trim> trim;
    if (k % 2) {
      std::vector<Vec2> disc;
      for (int i = 0; i < 64; ++i)
        disc.emplace_back(0.5 + 0.45 * std::cos(i * M_PI / 32), 0.5 + 0.45 * std::sin(i * M_PI / 32));
      std::vector<TrimLoop> loops{TrimLoop{{}, disc}};
      trim = std::make_shared<const Trim>(std::move(loops), 0.0);
    }
    add(NurbsSurface(3, 3, kn, kn, 8, 8, poles), trim);
  }
  sc.objects.push_back(std::move(obj));
  return sc;
}

// The paper's kind of scene: scenes/dinner/dinner.json (40 faces), or the
// file given with --scene; the synthetic scene when neither is there.
const Scene& fileScene() {
  static const Scene scene = [] {
    const std::string path = gScenePath.empty() ? bench::sceneFile("dinner") : gScenePath;
    return path.empty() ? syntheticScene() : loadScene(path);
  }();
  return scene;
}

const Scene& synthetic() {
  static const Scene scene = syntheticScene();
  return scene;
}

// Maps at 256 x 256 per face; range(0) threads, range(1) the method
// (0 paper, 1 exact, 2 intrinsic, 3 all three channels), range(2) the
// scene (0 synthetic, 1 dinner or --scene).
void BM_SceneMaps(benchmark::State& state) {
  const Scene& scene = state.range(2) ? fileScene() : synthetic();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  ImportanceOptions o;
  o.resolution = 256;
  const int m = static_cast<int>(state.range(1));
  o.method = m == 1 ? SurfaceMethod::Exact : m == 2 ? SurfaceMethod::Intrinsic : SurfaceMethod::Paper;
  o.allChannels = m == 3;
  for (auto _ : state) benchmark::DoNotOptimize(computeImportance(scene, o).surfaceNormalizer);
  state.counters["faces"] = scene.faceCount();
  state.SetLabel(std::string(state.range(2) ? (gScenePath.empty() ? "dinner " : "scene ") : "synthetic ") +
                 (m == 0   ? "paper"
                  : m == 1 ? "exact"
                  : m == 2 ? "intrinsic"
                           : "all channels"));
}
BENCHMARK(BM_SceneMaps)
    ->ArgsProduct({{1, 2}, {0}, {0, 1}})
    ->ArgsProduct({{2}, {1, 2, 3}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace silimp

int main(int argc, char** argv) {
  return silimp::bench::benchmarkMain(argc, argv, silimp::bench::sceneOption(silimp::gScenePath));
}
