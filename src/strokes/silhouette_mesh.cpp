#include "strokes/silhouette_mesh.hpp"

#include "strokes/chain.hpp"
#include "strokes/mesh_zero_set.hpp"

namespace silimp {

std::vector<std::vector<StrokeVertex>> meshSilhouetteEdges(const MeshData& m, const ViewSpec& view,
                                                           std::span<const float> vertexImportance) {
  const TriMesh& mesh = *m.mesh;
  const MeshTopology& topo = *m.topology;
  // +1 front, -1 back, 0 degenerate.
  std::vector<signed char> facing(mesh.triangleCount(), 0);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Vec3& n = m.faces->normals[t];
    if (n.squaredNorm() == 0.0) continue;
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Vec3 c = (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3.0;
    const double s = n.dot(view.toViewer(c));
    facing[t] = s > 0.0 ? 1 : (s < 0.0 ? -1 : 0);
  }
  std::vector<std::pair<int, int>> segs;
  for (int e = 0; e < topo.edgeCount(); ++e) {
    const auto faces = topo.facesOf(e);
    if (faces.size() != 2) continue;
    if (facing[faces[0]] * facing[faces[1]] < 0) segs.emplace_back(topo.edges[e][0], topo.edges[e][1]);
  }
  std::vector<std::vector<StrokeVertex>> out;
  for (const Chain& c : chainSegments(mesh.vertexCount(), segs)) {
    std::vector<StrokeVertex> line;
    for (int v : c) line.push_back(meshCornerVertex(m, v, vertexImportance));
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<std::vector<StrokeVertex>> meshSmoothSilhouettes(const MeshData& m, const ViewSpec& view,
                                                             std::span<const float> vertexImportance) {
  const TriMesh& mesh = *m.mesh;
  std::vector<double> g(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v) g[v] = m.vertexNormals[v].dot(view.toViewer(mesh.positions[v]));
  return meshZeroSet(m, g, {}, vertexImportance);
}

}  // namespace silimp
