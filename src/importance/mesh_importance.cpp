#include "importance/mesh_importance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/memory.hpp"
#include "core/parallel.hpp"
#include "importance/spherical.hpp"
#include "mesh/normal_filter.hpp"

namespace silimp {
namespace {

constexpr std::size_t kGrain = std::size_t(1) << 14;

// Scratch for the faces around one edge: on the stack up to 16 of them.
template <class T>
class FanScratch {
 public:
  explicit FanScratch(std::size_t n) {
    if (n > small_.size()) large_.resize(n);
  }
  T* data() { return large_.empty() ? small_.data() : large_.data(); }

 private:
  std::array<T, 16> small_;
  std::vector<T> large_;
};

}  // namespace

double fanProbability(std::span<const Vec3> normals, const Vec3& edgeDirection) {
  const Vec3 e = edgeDirection.normalized();
  const Vec3 e1 = anyOrthogonal(e), e2 = e.cross(e1);
  FanScratch<double> scratch(normals.size());
  double* theta = scratch.data();
  std::size_t k = 0;
  for (const Vec3& n : normals)
    if (n.squaredNorm() > 0.0) theta[k++] = std::atan2(n.dot(e2), n.dot(e1));
  if (k < 2) return 0.0;
  std::sort(theta, theta + k);
  // The smallest arc holding every angle is the circle minus its largest gap.
  double gap = theta[0] + 2.0 * M_PI - theta[k - 1];
  for (std::size_t i = 1; i < k; ++i) gap = std::max(gap, theta[i] - theta[i - 1]);
  const double arc = 2.0 * M_PI - gap;
  return arc >= M_PI ? 1.0 : arc / M_PI;
}

void edgeImportance(const TriMesh& mesh, const MeshTopology& topo, std::span<const Vec3> fn, std::span<float> out,
                    std::span<std::uint8_t> informative) {
  // Manifold edges from the triangles' side: triangle t handles its edges
  // towards higher-numbered neighbours, so each edge is written once, and
  // consecutive triangles (near each other in most meshes) read nearby
  // normals instead of the scattered pairs an edge-order loop would gather.
  const std::size_t nt = mesh.triangles.size();
  constexpr std::size_t kAhead = 16;  // triangles: prefetch the scattered reads and writes to come
  parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      if (t + kAhead < t1) {
        const Eigen::Vector3i& na = topo.neighbors[t + kAhead];
        const Eigen::Vector3i& ea = topo.triangleEdges[t + kAhead];
        for (int k = 0; k < 3; ++k) {
          if (na[k] > static_cast<int>(t + kAhead)) {
            __builtin_prefetch(fn.data() + na[k]);
            __builtin_prefetch(out.data() + ea[k], 1);
            __builtin_prefetch(informative.data() + ea[k], 1);
          }
        }
      }
      const Vec3& a = fn[t];
      const bool aValid = a.squaredNorm() > 0.0;
      for (int k = 0; k < 3; ++k) {
        const int n = topo.neighbors[t][k];
        if (n < static_cast<int>(t)) continue;  // boundary, non-manifold (-1) or the neighbour's job
        const Vec3& b = fn[n];
        const bool valid = aValid && b.squaredNorm() > 0.0;
        const int e = topo.triangleEdges[t][k];
        out[e] = valid ? static_cast<float>(dihedralProbability(a, b)) : 0.0f;
        informative[e] = valid;
      }
    }
  });
  // The rest: boundary edges (nothing to measure) and non-manifold fans.
  const Vec3* P = mesh.positions.data();
  parallelFor(static_cast<std::size_t>(topo.edgeCount()), 4 * kGrain, [&](std::size_t e0, std::size_t e1) {
    for (std::size_t e = e0; e < e1; ++e) {
      if (topo.edgeKind[e] == EdgeKind::Manifold) continue;
      out[e] = 0.0f;
      informative[e] = 0;
      if (topo.edgeKind[e] != EdgeKind::NonManifold) continue;
      const std::span<const int> f = topo.facesOf(static_cast<int>(e));
      FanScratch<Vec3> scratch(f.size());
      Vec3* n = scratch.data();
      int valid = 0;
      for (std::size_t i = 0; i < f.size(); ++i) {
        n[i] = fn[f[i]];
        valid += n[i].squaredNorm() > 0.0;
      }
      if (valid >= 2) {
        const Eigen::Vector2i& ab = topo.edges[e];
        out[e] = static_cast<float>(fanProbability({n, f.size()}, P[ab[1]] - P[ab[0]]));
        informative[e] = 1;
      }
    }
  });
}

MeshImportance meshImportance(const TriMesh& mesh, std::shared_ptr<const MeshTopology> topo, TriangleRule rule,
                              double normalSmoothing) {
  MeshImportance m;
  const std::size_t nt = mesh.triangles.size(), ne = static_cast<std::size_t>(topo->edgeCount());
  m.faces = std::make_shared<const FaceGeometry>(smoothedFaceGeometry(mesh, *topo, normalSmoothing));
  resizeHuge(m.edge, ne);
  resizeHuge(m.informative, ne);
  edgeImportance(mesh, *topo, m.faces->normals, m.edge, m.informative);

  resizeHuge(m.triangle, nt);
  parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      float sum = 0.0f, best = 0.0f;
      int count = 0;
      for (int k = 0; k < 3; ++k) {
        const int e = topo->triangleEdges[t][k];
        if (!m.informative[e]) continue;
        sum += m.edge[e];
        best = std::max(best, m.edge[e]);
        ++count;
      }
      m.triangle[t] = rule == TriangleRule::Maximum ? best : (count ? sum / static_cast<float>(count) : 0.0f);
    }
  });

  // Vertices: edge-length-weighted average of the informative incident edges
  // (one serial scatter, so the sums do not depend on the thread count).
  const std::size_t nv = mesh.positions.size();
  std::vector<double> num(nv, 0.0), den(nv, 0.0);
  for (std::size_t e = 0; e < ne; ++e) {
    if (!m.informative[e]) continue;
    const Eigen::Vector2i& ab = topo->edges[e];
    const double len = (mesh.positions[ab[1]] - mesh.positions[ab[0]]).norm();
    num[ab[0]] += len * m.edge[e];
    num[ab[1]] += len * m.edge[e];
    den[ab[0]] += len;
    den[ab[1]] += len;
  }
  m.vertex.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) m.vertex[v] = den[v] > 0.0 ? static_cast<float>(num[v] / den[v]) : 0.0f;
  m.topology = std::move(topo);
  return m;
}

MeshImportance meshImportance(const TriMesh& mesh, TriangleRule rule, double normalSmoothing) {
  return meshImportance(mesh, std::make_shared<const MeshTopology>(buildTopology(mesh)), rule, normalSmoothing);
}

void normalizeMesh(MeshImportance& m, double normalizer) {
  const float inv = normalizer > 0.0 ? static_cast<float>(1.0 / normalizer) : 0.0f;
  const auto scaled = [inv](const std::vector<float>& raw, std::vector<float>& out) {
    out.resize(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) out[i] = std::clamp(raw[i] * inv, 0.0f, 1.0f);
  };
  scaled(m.edge, m.edgeNormalized);
  scaled(m.triangle, m.triangleNormalized);
  scaled(m.vertex, m.vertexNormalized);
  const std::size_t nt = m.triangle.size();
  m.seedWeight.resize(nt);
  parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      m.seedWeight[t] = static_cast<float>(m.triangleNormalized[t] * m.faces->areas[t]);
    }
  });
}

}  // namespace silimp
