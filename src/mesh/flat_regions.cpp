#include "mesh/flat_regions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace silimp {

std::vector<FlatRegion> flatRegions(const MeshData& m, double degrees) {
  const TriMesh& mesh = *m.mesh;
  const MeshTopology& topo = *m.topology;
  const std::vector<Vec3>& n = m.faces->normals;
  const double c = std::cos(degrees * std::numbers::pi / 180.0);
  std::vector<int> region(mesh.triangleCount(), -1);
  std::vector<FlatRegion> out;
  std::vector<int> stack;
  int grown = 0;
  for (int seed = 0; seed < mesh.triangleCount(); ++seed) {
    if (region[seed] >= 0 || n[seed].squaredNorm() == 0.0) continue;
    FlatRegion r;
    r.normal = n[seed];
    stack.assign(1, seed);
    region[seed] = grown;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      r.triangles.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const int j = topo.neighbors[t][k];
        if (j < 0 || region[j] >= 0 || !(n[j].dot(r.normal) >= c)) continue;
        region[j] = grown;
        stack.push_back(j);
      }
    }
    ++grown;
    // Flat, not merely a planar facet: some vertex has every triangle
    // around it in the region, so the vertex normals there are the
    // region's and the shading field is constant.
    bool interior = false;
    for (std::size_t i = 0; i < r.triangles.size() && !interior; ++i)
      for (int k = 0; k < 3 && !interior; ++k) {
        const auto around = topo.trianglesAround(mesh.triangles[r.triangles[i]][k]);
        interior = std::all_of(around.begin(), around.end(), [&](int j) { return region[j] == region[seed]; });
      }
    if (!interior) continue;
    std::sort(r.triangles.begin(), r.triangles.end());
    for (int t : r.triangles) r.area += m.faces->areas[t];
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace silimp
