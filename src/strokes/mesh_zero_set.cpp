#include "strokes/mesh_zero_set.hpp"

#include "core/parallel.hpp"
#include "strokes/chain.hpp"

namespace silimp {

std::vector<std::vector<StrokeVertex>> meshZeroSet(const MeshData& m, std::span<const double> g,
                                                   std::span<const char> kept,
                                                   std::span<const float> vertexImportance) {
  const TriMesh& mesh = *m.mesh;
  const MeshTopology& topo = *m.topology;
  auto crosses = [&](int e) { return (g[topo.edges[e][0]] >= 0.0) != (g[topo.edges[e][1]] >= 0.0); };
  // Each triangle's segment (or none) in parallel, then gathered in order.
  std::vector<std::pair<int, int>> per(mesh.triangleCount(), {-1, -1});
  parallelFor(per.size(), 8192, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t t = lo; t < hi; ++t) {
      if (!kept.empty() && !kept[t]) continue;
      int p[3], k = 0;
      for (int j = 0; j < 3; ++j)
        if (crosses(topo.triangleEdges[t][j])) p[k++] = topo.triangleEdges[t][j];
      if (k == 2) per[t] = {p[0], p[1]};
    }
  });
  std::vector<std::pair<int, int>> segs;
  for (const auto& s : per)
    if (s.first >= 0) segs.push_back(s);
  std::vector<std::vector<StrokeVertex>> out;
  for (const Chain& c : chainSegments(topo.edgeCount(), segs)) {
    std::vector<StrokeVertex> line;
    for (int e : c) {
      const int a = topo.edges[e][0], b = topo.edges[e][1];
      const double s = g[a] / (g[a] - g[b]);
      line.push_back(meshEdgeVertex(m, topo.facesOf(e)[0], a, b, s, vertexImportance));
    }
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace silimp
