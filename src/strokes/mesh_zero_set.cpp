#include "strokes/mesh_zero_set.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "strokes/chain.hpp"

namespace silimp {

std::vector<std::vector<StrokeVertex>> meshZeroSet(const MeshData& m, std::span<const double> g,
                                                   std::span<const char> kept,
                                                   std::span<const float> vertexImportance) {
  const TriMesh& mesh = *m.mesh;
  const MeshTopology& topo = *m.topology;
  auto crosses = [&](int e) { return (g[topo.edges[e][0]] >= 0.0) != (g[topo.edges[e][1]] >= 0.0); };
  // The segments of fixed blocks of triangles in parallel, gathered in
  // block order (so the same whatever the thread count). Chained over the
  // crossed edges only, numbered compactly: a large mesh has few of them.
  constexpr std::size_t kBlock = 16384;
  const std::size_t nt = static_cast<std::size_t>(mesh.triangleCount()), blocks = (nt + kBlock - 1) / kBlock;
  std::vector<std::vector<std::pair<int, int>>> found(blocks);
  parallelFor(blocks, 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t blk = b0; blk < b1; ++blk)
      for (std::size_t t = blk * kBlock; t < std::min(nt, (blk + 1) * kBlock); ++t) {
        if (!kept.empty() && !kept[t]) continue;
        int p[3], k = 0;
        for (int j = 0; j < 3; ++j)
          if (crosses(topo.triangleEdges[t][j])) p[k++] = topo.triangleEdges[t][j];
        if (k == 2) found[blk].emplace_back(p[0], p[1]);
      }
  });
  std::vector<int> idOf(topo.edgeCount(), -1), edgeOf;
  std::vector<std::pair<int, int>> segs;
  const auto id = [&](int e) {
    if (idOf[e] < 0) idOf[e] = static_cast<int>(edgeOf.size()), edgeOf.push_back(e);
    return idOf[e];
  };
  for (const auto& block : found)
    for (const auto& sg : block) segs.emplace_back(id(sg.first), id(sg.second));
  std::vector<std::vector<StrokeVertex>> out;
  for (const Chain& c : chainSegments(static_cast<int>(edgeOf.size()), segs)) {
    std::vector<StrokeVertex> line;
    for (int i : c) {
      const int e = edgeOf[i];
      const int a = topo.edges[e][0], b = topo.edges[e][1];
      const double s = g[a] / (g[a] - g[b]);
      line.push_back(meshEdgeVertex(m, topo.facesOf(e)[0], a, b, s, vertexImportance));
    }
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace silimp
