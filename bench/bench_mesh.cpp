// Mesh properties at scale (paper §2.1): adjacency of a ~1.1M-triangle mesh
// (the bunny split 1:4 twice), normals (and their bilateral filter) and curvature, and OpenSubdiv limit
// patches of the spot control mesh (§2.2 on subdivision surfaces).
//
// Page faults can dominate: at a few microseconds each, every fresh 100 MB
// costs on the order of 100 ms before any work is done. glibc gives large
// freed blocks back to the kernel,
// so each iteration of a build-and-free loop faults its ~150 MB in again.
// --keep-freed-memory sets M_MMAP_THRESHOLD and M_TRIM_THRESHOLD high first,
// so freed memory is reused, as in a long-running program: run both ways to
// see the algorithm and the allocator apart.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstring>
#include <iostream>

#include "bench_support.hpp"
#include "core/parallel.hpp"
#include "io/mesh_reader.hpp"
#include "mesh/mesh_curvature.hpp"
#include "mesh/mesh_data.hpp"
#include "mesh/mesh_topology.hpp"
#include "mesh/normal_filter.hpp"
#include "mesh/subdivision.hpp"
#include "strokes/feature_lines.hpp"

namespace silimp {
namespace {

const TriMesh& bigMesh() {
  const TriMesh& m = bench::millionTriangleBunny();
  if (m.triangles.empty()) throw std::runtime_error("bench_mesh: ../shared/data/mesh/stanford-bunny.obj not found");
  return m;
}

void BM_TopologyBuild(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const MeshTopology topo = buildTopology(m);
    benchmark::DoNotOptimize(topo.edges.data());
  }
  state.counters["triangles"] = static_cast<double>(m.triangles.size());
  state.counters["vertices"] = static_cast<double>(m.positions.size());
}
BENCHMARK(BM_TopologyBuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Only what Theorem 1 needs: the edge tables (no vertex -> triangles).
void BM_TopologyEdgesOnly(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  TopologyOptions options;
  options.vertexTriangles = false;
  for (auto _ : state) benchmark::DoNotOptimize(buildTopology(m, options).edges.data());
}
BENCHMARK(BM_TopologyEdgesOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same triangles with their vertices renumbered at random: no memory
// locality left (the worst case for the scattered writes).
void BM_TopologyBuildShuffled(benchmark::State& state) {
  static const TriMesh shuffled = [] {
    TriMesh m = bigMesh();
    std::vector<int> perm(m.positions.size());
    for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<int>(i);
    std::uint64_t x = 88172645463325252ull;
    for (std::size_t i = perm.size(); i > 1; --i) {  // Fisher-Yates with xorshift
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      std::swap(perm[i - 1], perm[x % i]);
    }
    for (auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) t[k] = perm[t[k]];
    return m;
  }();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(buildTopology(shuffled).edges.data());
}
BENCHMARK(BM_TopologyBuildShuffled)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FaceAndVertexNormals(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  const MeshTopology topo = buildTopology(m);
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const FaceGeometry g = faceGeometry(m);
    benchmark::DoNotOptimize(vertexNormals(m, topo, g).data());
  }
}
BENCHMARK(BM_FaceAndVertexNormals)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The bilateral filter (mesh/normal_filter.hpp): the cost of calm meshes,
// against the face and vertex normals above. Arguments: threads, then the
// scale (1: one pass; 3, the default: nine).
void BM_NormalFilter(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry g = faceGeometry(m);
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const double scale = static_cast<double>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(filteredFaceNormals(m, topo, g, scale).data());
}
BENCHMARK(BM_NormalFilter)->Args({2, 1})->Args({1, 3})->Args({2, 3})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Curvature(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry g = faceGeometry(m);
  const std::vector<Vec3> n = vertexNormals(m, topo, g);
  ThreadLimit limit(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(meshCurvature(m, topo, g, n).k1.data());
}
BENCHMARK(BM_Curvature)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Suggestive contours of the ~1.1M-triangle bunny per view (docs/feature-lines.md),
// the views cycling round it; BM_Curvature above is their view-free part.
void BM_MeshSuggestiveContours(benchmark::State& state) {
  const TriMesh& m = bigMesh();
  const MeshData md = prepareMesh(m, nullptr, nullptr, true);
  FeatureOptions o;
  o.size = m.bounds().diagonal();
  const FeatureDefaults d = featureDefaults(o.size);
  o.suggestiveThreshold = d.suggestiveThreshold;
  ThreadLimit limit(static_cast<int>(state.range(0)));
  std::size_t lines = 0, k = 0;
  for (auto _ : state) {
    ViewSpec view;
    const double a = 0.7 * double(k++);
    view.direction = Vec3(std::cos(a), -0.3, std::sin(a)).normalized();
    lines = meshSuggestiveContours(md, view, o).size();
  }
  state.counters["lines"] = double(lines);
}
BENCHMARK(BM_MeshSuggestiveContours)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

const PolygonMesh& spot() {
  static const PolygonMesh m = [] {
    const std::string path = bench::sharedData("mesh/spot/spot_control_mesh.obj");
    if (path.empty()) throw std::runtime_error("bench_mesh: ../shared/data/mesh/spot/spot_control_mesh.obj not found");
    return readPolygonMesh(path);
  }();
  return m;
}

void BM_SubdivisionBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(SubdivisionSurface(spot()).ptexFaceCount());
}
BENCHMARK(BM_SubdivisionBuild)->Unit(benchmark::kMillisecond);

// Position and first and second derivatives at one point of a ptex face.
void BM_SubdivisionDerivs(benchmark::State& state) {
  const SubdivisionSurface s(spot());
  int f = 0;
  double u = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.derivs(f, u, 0.37));
    f = (f + 7) % s.ptexFaceCount();
    u = u > 0.9 ? 0.05 : u + 0.0173;
  }
}
BENCHMARK(BM_SubdivisionDerivs);

}  // namespace
}  // namespace silimp

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--keep-freed-memory") == 0) {
      mallopt(M_MMAP_THRESHOLD, 32 << 20);  // the largest glibc accepts
      mallopt(M_TRIM_THRESHOLD, 1 << 30);
      continue;
    }
    args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
