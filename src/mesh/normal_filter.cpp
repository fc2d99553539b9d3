#include "mesh/normal_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/memory.hpp"
#include "core/parallel.hpp"

namespace silimp {
namespace {

constexpr std::size_t kGrain = 4096;

double meanEdgeLength(const TriMesh& mesh, const MeshTopology& topo) {
  double sum = 0.0;
  for (const Eigen::Vector2i& e : topo.edges) sum += (mesh.positions[e[1]] - mesh.positions[e[0]]).norm();
  return topo.edges.empty() ? 0.0 : sum / static_cast<double>(topo.edges.size());
}

}  // namespace

std::vector<Vec3> filteredFaceNormals(const TriMesh& mesh, const MeshTopology& topo, const FaceGeometry& faces,
                                      double scale) {
  const std::vector<Vec3>& given = faces.normals;
  const double edge = meanEdgeLength(mesh, topo);
  if (!(scale > 0.0) || !(edge > 0.0)) return given;
  const int passes = static_cast<int>(std::ceil(scale * scale));
  const std::size_t nt = mesh.triangles.size();
  // Scratch, not std::vector: on a large mesh, zeroing these fresh pages
  // before they are written cost more than the filter's passes.
  ScratchArray<Vec3> centroid(nt);
  parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      const Eigen::Vector3i& f = mesh.triangles[t];
      centroid[t] = (mesh.positions[f[0]] + mesh.positions[f[1]] + mesh.positions[f[2]]) / 3.0;
    }
  });
  // The neighbours of each face and their fixed weights A_j W_s, once:
  // faces at two or three corners are met more than once and kept once, at
  // their first corner.
  const double spatial = 1.0 / (2.0 * edge * edge), range = 1.0 / (2.0 * kNormalRange * kNormalRange);
  const auto eachNeighbour = [&](std::size_t t, auto&& take) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
      for (int j : topo.trianglesAround(f[k])) {
        if (j == static_cast<int>(t) || given[j].squaredNorm() == 0.0) continue;
        const Eigen::Vector3i& g = mesh.triangles[j];
        bool seen = false;
        for (int c = 0; c < k && !seen; ++c) seen = g[0] == f[c] || g[1] == f[c] || g[2] == f[c];
        if (!seen) take(j);
      }
  };
  std::vector<std::size_t> start(nt + 1, 0);
  parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) eachNeighbour(t, [&](int) { ++start[t + 1]; });
  });
  for (std::size_t t = 0; t < nt; ++t) start[t + 1] += start[t];
  ScratchArray<int> neighbour(start[nt]);
  ScratchArray<float> weight(start[nt]);  // relative precision 1e-7: below the table's 1e-5
  parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      std::size_t at = start[t];
      eachNeighbour(t, [&](int j) {
        neighbour[at] = j;
        weight[at++] =
            static_cast<float>(faces.areas[j] * std::exp(-spatial * (centroid[j] - centroid[t]).squaredNorm()));
      });
    }
  });

  // W_r from a table: exp() per neighbour and pass was most of the cost.
  // Linear interpolation over 512 steps of the exponent's [0, 4.5) is
  // within 1e-5 of it.
  const double cut = kNormalCut * kNormalCut;
  constexpr int kSteps = 512;
  const double toStep = kSteps / (range * cut);
  std::array<double, kSteps + 2> table;
  for (int i = 0; i <= kSteps + 1; ++i) table[i] = std::exp(-i / toStep);
  const auto rangeWeight = [&](double d2) {
    const double x = range * d2 * toStep;
    const int i = static_cast<int>(x);
    return table[i] + (x - i) * (table[i + 1] - table[i]);
  };
  ScratchArray<Vec3> n(nt), next(nt);
  std::copy(given.begin(), given.end(), n.begin());
  for (int pass = 0; pass < passes; ++pass) {
    parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
      for (std::size_t t = t0; t < t1; ++t) {
        if (n[t].squaredNorm() == 0.0) {
          next[t] = n[t];
          continue;
        }
        Vec3 sum = faces.areas[t] * n[t];
        for (std::size_t k = start[t]; k < start[t + 1]; ++k) {
          const Vec3& nj = n[neighbour[k]];
          const double d2 = (nj - n[t]).squaredNorm();
          if (d2 < cut) sum += weight[k] * rangeWeight(d2) * nj;
        }
        const double len = sum.norm();
        next[t] = len > 0.0 ? Vec3(sum / len) : n[t];
      }
    });
    std::swap(n, next);
  }
  return std::vector<Vec3>(n.begin(), n.end());
}

FaceGeometry smoothedFaceGeometry(const TriMesh& mesh, const MeshTopology& topo, double scale) {
  FaceGeometry g = faceGeometry(mesh);
  if (scale > 0.0) {
    const std::vector<Vec3> n = filteredFaceNormals(mesh, topo, g, scale);
    std::copy(n.begin(), n.end(), g.normals.begin());
  }
  return g;
}

}  // namespace silimp
