// Inputs shared by the benchmark programs: where ../shared/data is, and a
// ~1M-triangle mesh made by 4:1 midpoint subdivision of the Stanford bunny
// (paper §2.1 scale tests). Plumbing; header-only so every bench can use it.
#pragma once

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <sys/resource.h>
#include <unistd.h>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/load.hpp"
#include "mesh/trimesh.hpp"

namespace silimp::bench {

// A file under the shared data folder: $SILIMP_SHARED_DATA, or ../shared/data
// beside the source tree (the build folder's grandparent), or beside the
// working folder. Empty when not found.
inline std::string sharedData(const std::string& relative) {
  namespace fs = std::filesystem;
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("SILIMP_SHARED_DATA")) roots.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back(exe.parent_path() / ".." / ".." / ".." / "shared" / "data");
  roots.emplace_back("../shared/data");
  roots.emplace_back("../../shared/data");
  for (const fs::path& r : roots)
    if (fs::is_regular_file(r / relative, ec)) return (r / relative).string();
  return {};
}

// scenes/NAME/NAME.json of the source tree (the build folder's parent), or
// under the working folder. Empty when not found.
inline std::string sceneFile(const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> roots;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back(exe.parent_path() / ".." / ".." / "scenes");
  roots.emplace_back("scenes");
  roots.emplace_back("../scenes");
  for (const fs::path& r : roots) {
    const fs::path p = r / name / (name + ".json");
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return {};
}

// Each triangle split into four at its edge midpoints (shared midpoints, so
// a closed mesh stays closed): 4x the triangles, ~4x the vertices.
inline TriMesh midpointSubdivide(const TriMesh& m) {
  TriMesh out;
  out.positions = m.positions;
  out.triangles.reserve(4 * m.triangles.size());
  std::unordered_map<std::uint64_t, int> mid;
  mid.reserve(3 * m.triangles.size() / 2);
  const auto midpoint = [&](int a, int b) {
    const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
    const auto [it, added] = mid.try_emplace(key, out.vertexCount());
    if (added) out.positions.push_back(0.5 * (m.positions[a] + m.positions[b]));
    return it->second;
  };
  for (const Eigen::Vector3i& t : m.triangles) {
    const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
    out.triangles.emplace_back(t[0], a, c);
    out.triangles.emplace_back(a, t[1], b);
    out.triangles.emplace_back(c, b, t[2]);
    out.triangles.emplace_back(a, b, c);
  }
  return out;
}

// Minor page faults of this process so far (first touches of fresh memory,
// ~7 us each on the shared VM). faultCounter turns a difference into a
// per-iteration counter, to see the allocator apart from the algorithm.
inline long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}
inline benchmark::Counter faultCounter(long faults) {
  return benchmark::Counter(static_cast<double>(faults), benchmark::Counter::kAvgIterations);
}

// The bunny (69,451 triangles) subdivided twice: 1,111,216 triangles.
// Empty when the shared data is missing.
inline const TriMesh& millionTriangleBunny() {
  static const TriMesh mesh = [] {
    const std::string path = sharedData("mesh/stanford-bunny.obj");
    if (path.empty()) return TriMesh{};
    const SceneObject obj = loadGeometry(path);
    return obj.mesh ? midpointSubdivide(midpointSubdivide(*obj.mesh)) : TriMesh{};
  }();
  return mesh;
}

// The `own` flag parser of the scene benchmarks: --scene=FILE sets `path`.
inline std::function<bool(const char*)> sceneOption(std::string& path) {
  return [&path](const char* arg) {
    if (std::strncmp(arg, "--scene=", 8) != 0) return false;
    path = arg + 8;
    return true;
  };
}

// A benchmark program's main: takes --keep-freed-memory (glibc keeps freed
// blocks for reuse instead of returning them, so build-and-free loops stop
// paying page faults each iteration; see bench_mesh.cpp) and the flags `own`
// accepts (it returns true for those), passes the rest to Google Benchmark,
// and turns exceptions into a message and status 1.
inline int benchmarkMain(int argc, char** argv, const std::function<bool(const char*)>& own = {}) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::strcmp(argv[i], "--keep-freed-memory") == 0) {
      mallopt(M_MMAP_THRESHOLD, 32 << 20);  // the largest glibc accepts
      mallopt(M_TRIM_THRESHOLD, 1 << 30);
    } else if (!(i > 0 && own && own(argv[i]))) {
      rest.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 1;
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}

}  // namespace silimp::bench
