#include "importance/grid_tessellation.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace silimp {
namespace {

// Points closer than this (relative to the surface's size) are one point.
constexpr double kWeldTolerance = 1e-9;

}  // namespace

Vec2 GridTessellation::param(const Eigen::Vector2i& ij) const {
  const auto at = [this](double a, double b, int k) { return k == n ? b : a + (b - a) * k / n; };
  return {at(domain.u0, domain.u1, ij.x()), at(domain.v0, domain.v1, ij.y())};
}

GridTessellation tessellateGrid(const ParametricSurface& s, int n) {
  if (n < 1 || n > 8192)
    throw InputError("grid tessellation: " + std::to_string(n) + " cells per side outside 1..8192");
  GridTessellation g;
  g.n = n;
  g.domain = s.domain();
  const int m = n + 1;
  std::vector<Vec3> P(static_cast<std::size_t>(m) * m);
  parallelFor(static_cast<std::size_t>(m), 16, [&](std::size_t j0, std::size_t j1) {
    for (std::size_t j = j0; j < j1; ++j)
      for (int i = 0; i < m; ++i) {
        const Vec2 uv = g.param({i, static_cast<int>(j)});
        P[j * m + i] = s.point(uv.x(), uv.y());
      }
  });
  Box3 box;
  for (const Vec3& p : P) box.add(p);
  const double tol = kWeldTolerance * std::max(box.diagonal(), 1e-300);
  const auto at = [&](int i, int j) -> const Vec3& { return P[static_cast<std::size_t>(j) * m + i]; };
  const auto same = [&](auto&& a, auto&& b) {  // two boundary lines coincide point by point
    for (int k = 0; k < m; ++k)
      if ((a(k) - b(k)).norm() > tol) return false;
    return true;
  };
  g.wrapU = same([&](int k) { return at(0, k); }, [&](int k) { return at(n, k); });
  g.wrapV = same([&](int k) { return at(k, 0); }, [&](int k) { return at(k, n); });
  const bool rowLo = same([&](int k) { return at(k, 0); }, [&](int) { return at(0, 0); });
  const bool rowHi = same([&](int k) { return at(k, n); }, [&](int) { return at(0, n); });
  const bool colLo = same([&](int k) { return at(0, k); }, [&](int) { return at(0, 0); });
  const bool colHi = same([&](int k) { return at(n, k); }, [&](int) { return at(n, 0); });

  // Representative grid index of each vertex, then compact numbering.
  std::vector<int> id(P.size(), -1);
  const auto rep = [&](int i, int j) {
    if (g.wrapU && i == n) i = 0;
    if (g.wrapV && j == n) j = 0;
    if ((rowLo && j == 0) || (rowHi && j == n)) i = 0;
    if ((colLo && i == 0) || (colHi && i == n)) j = 0;
    return static_cast<std::size_t>(j) * m + i;
  };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const std::size_t r = rep(i, j);
      if (id[r] < 0) {
        id[r] = g.mesh.vertexCount();
        g.mesh.positions.push_back(P[r]);
      }
    }
  const auto vid = [&](int i, int j) { return id[rep(i, j)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2i c00(i, j), c10(i + 1, j), c11(i + 1, j + 1), c01(i, j + 1);
      const int a = vid(i, j), b = vid(i + 1, j), c = vid(i + 1, j + 1), d = vid(i, j + 1);
      if (a != b && b != c && a != c) {
        g.mesh.triangles.emplace_back(a, b, c);
        g.cell.emplace_back(i, j);
        g.corners.push_back({c00, c10, c11});
      }
      if (a != c && c != d && a != d) {
        g.mesh.triangles.emplace_back(a, c, d);
        g.cell.emplace_back(i, j);
        g.corners.push_back({c00, c11, c01});
      }
    }
  if (g.mesh.triangles.empty()) throw InputError("grid tessellation: the surface collapses to a point or a curve");
  return g;
}

}  // namespace silimp
