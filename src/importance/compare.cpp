#include "importance/compare.hpp"

#include <array>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "importance/grid_tessellation.hpp"
#include "importance/mesh_importance.hpp"
#include "importance/monte_carlo.hpp"
#include "importance/spherical.hpp"
#include "importance/surface_importance.hpp"
#include "nurbs/construct.hpp"

namespace silimp {
namespace {

constexpr std::size_t kGrain = 4096;

// Mean analytic triangle values below this (edges turning by less than
// ~3e-9 rad) are a flat surface: errors relative to them mean nothing.
constexpr double kFlat = 1e-9;

// Signed step between two cell indices, the short way round a joined seam.
int cellStep(int from, int to, int n, bool wrap) {
  int d = to - from;
  if (wrap) {
    if (d > n / 2) d -= n;
    if (d < -(n / 2)) d += n;
  }
  return d;
}

// A parameter inside the domain: wrapped across a joined seam, else clamped.
double intoRange(double x, double a, double b, bool wrap) {
  if (wrap) {
    const double w = b - a;
    while (x > b) x -= w;
    while (x < a) x += w;
  }
  return std::min(std::max(x, a), b);
}

// The analytic value of edge e (see CompareReference).
double analyticEdge(const ParametricSurface& s, const GridTessellation& g, const MeshTopology& topo, int e,
                    CompareReference ref) {
  const std::span<const int> f = topo.facesOf(e);
  const int t1 = f[0], t2 = f[1];
  const Domain& D = g.domain;
  Vec2 mid, step;
  if (ref == CompareReference::Across) {
    const int di = cellStep(g.cell[t1].x(), g.cell[t2].x(), g.n, g.wrapU);
    const int dj = cellStep(g.cell[t1].y(), g.cell[t2].y(), g.n, g.wrapV);
    if (di == 0 && dj == 0) return 0.0;  // the diagonal inside one cell
    step = Vec2(di * g.du(), dj * g.dv());
    mid = Vec2(D.u0 + (g.cell[t1].x() + 0.5) * g.du(), D.v0 + (g.cell[t1].y() + 0.5) * g.dv()) + 0.5 * step;
  } else {
    // The edge's corners as triangle t1 sees them.
    const Eigen::Vector2i& ab = topo.edges[e];
    const Eigen::Vector3i& tri = g.mesh.triangles[t1];
    Vec2 p[2] = {Vec2::Zero(), Vec2::Zero()};
    for (int k = 0; k < 3; ++k) {
      if (tri[k] == ab[0]) p[0] = g.param(g.corners[t1][k]);
      if (tri[k] == ab[1]) p[1] = g.param(g.corners[t1][k]);
    }
    step = p[1] - p[0];
    mid = 0.5 * (p[0] + p[1]);
  }
  const double u = intoRange(mid.x(), D.u0, D.u1, g.wrapU), v = intoRange(mid.y(), D.v0, D.v1, g.wrapV);
  const SurfacePoint sp = s.evaluate(u, v);
  return (sp.f.nu * step.x() + sp.f.nv * step.y()).norm() / M_PI;
}

MonteCarloStats summarize(const std::vector<double>& z) {
  MonteCarloStats m;
  double sum = 0.0;
  for (double x : z) {
    if (std::isnan(x)) continue;
    ++m.tested;
    m.maxZ = std::max(m.maxZ, std::abs(x));
    sum += std::abs(x);
  }
  m.meanZ = m.tested ? sum / static_cast<double>(m.tested) : 0.0;
  return m;
}

// z-scores of Theorem 1 per informative two-face edge and of the exact
// Theorem 2 per grid cell; NaN where p is 0 or 1 (nothing to test).
void monteCarlo(const ParametricSurface& s, const GridTessellation& g, const MeshTopology& topo,
                const std::vector<Vec3>& fn, const CompareOptions& o, CompareLevel& level) {
  const ViewDirections dirs =
      randomViewDirections(static_cast<std::size_t>(o.monteCarlo), o.seed, static_cast<std::uint64_t>(g.n));
  const std::size_t K = dirs.size();
  std::vector<double> ze(topo.edgeCount(), std::nan(""));
  parallelFor(ze.size(), kGrain / 4, [&](std::size_t e0, std::size_t e1) {
    for (std::size_t e = e0; e < e1; ++e) {
      const std::span<const int> f = topo.facesOf(static_cast<int>(e));
      if (f.size() != 2 || !(fn[f[0]].squaredNorm() > 0.0) || !(fn[f[1]].squaredNorm() > 0.0)) continue;
      const double p = dihedralProbability(fn[f[0]], fn[f[1]]);
      if (!(p > 0.0 && p < 1.0)) continue;
      const std::array<Vec3, 2> n2 = {fn[f[0]], fn[f[1]]};
      ze[e] = zScore(countMixedSigns(dirs, n2), K, p);
    }
  });
  level.edges = summarize(ze);

  const int n = g.n;
  std::vector<Vec3> cn(static_cast<std::size_t>(n + 1) * (n + 1));
  parallelFor(cn.size(), kGrain, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
      const Vec2 uv = g.param({static_cast<int>(k % (n + 1)), static_cast<int>(k / (n + 1))});
      cn[k] = s.evaluate(uv.x(), uv.y()).f.n;
    }
  });
  std::vector<double> zc(static_cast<std::size_t>(n) * n, std::nan(""));
  parallelFor(zc.size(), kGrain / 4, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c) {
      const std::size_t i = c % n, j = c / n, k = j * (n + 1) + i;
      const std::array<Vec3, 4> n4 = {cn[k], cn[k + 1], cn[k + n + 2], cn[k + n + 1]};
      const double p = exactCellProbability(n4);
      if (!(p > 0.0 && p < 1.0)) continue;
      zc[c] = zScore(countMixedSigns(dirs, n4), K, p);
    }
  });
  level.cells = summarize(zc);
}

CompareLevel compareLevel(const ParametricSurface& s, int n, const CompareOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  CompareLevel level;
  level.n = n;
  const GridTessellation g = tessellateGrid(s, n);
  const auto topo = std::make_shared<const MeshTopology>(buildTopology(g.mesh));
  const MeshImportance mi = meshImportance(g.mesh, topo, TriangleRule::Average);
  const std::size_t ne = static_cast<std::size_t>(topo->edgeCount()), nt = g.mesh.triangles.size();
  level.triangles = nt;

  std::vector<double> analytic(ne, 0.0);
  parallelFor(ne, kGrain, [&](std::size_t e0, std::size_t e1) {
    for (std::size_t e = e0; e < e1; ++e)
      if (mi.informative[e] && topo->facesOf(static_cast<int>(e)).size() == 2)
        analytic[e] = analyticEdge(s, g, *topo, static_cast<int>(e), o.reference);
  });
  // Both sides averaged over the same (informative) edges of each triangle.
  std::vector<double> tm(nt, 0.0), ta(nt, 0.0);
  std::vector<char> used(nt, 0);
  double diagonal = 0.0, total = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    int count = 0;
    for (int k = 0; k < 3; ++k) {
      const int e = topo->triangleEdges[t][k];
      if (!mi.informative[e]) continue;
      tm[t] += mi.edge[e];
      ta[t] += analytic[e];
      ++count;
    }
    if (count) {
      tm[t] /= count;
      ta[t] /= count;
      used[t] = 1;
    }
  }
  for (std::size_t e = 0; e < ne; ++e) {
    if (!mi.informative[e]) continue;
    const std::span<const int> f = topo->facesOf(static_cast<int>(e));
    total += mi.edge[e];
    if (f.size() == 2 && g.cell[f[0]] == g.cell[f[1]]) diagonal += mi.edge[e];
  }
  level.diagonalShare = total > 0.0 ? diagonal / total : 0.0;
  double meanAnalytic = 0.0;
  std::size_t counted = 0;
  for (std::size_t t = 0; t < nt; ++t)
    if (used[t]) meanAnalytic += ta[t], ++counted;
  if (counted) meanAnalytic /= static_cast<double>(counted);
  if (!(meanAnalytic > kFlat)) {
    // Flat (to rounding): there is nothing to be relative to, and what the
    // mesh shows is rounding noise of the flat normals.
    level.flat = true;
  } else {
    double sum = 0.0;
    for (std::size_t t = 0; t < nt; ++t) {
      if (!used[t]) continue;
      const double err = std::abs(tm[t] - ta[t]) / meanAnalytic;
      sum += err;
      level.maxError = std::max(level.maxError, err);
    }
    level.meanError = sum / static_cast<double>(counted);
  }
  level.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (o.monteCarlo > 0) {
    monteCarlo(s, g, *topo, faceGeometry(g.mesh).normals, o, level);
  }
  return level;
}

}  // namespace

CompareResult compareSurface(const std::string& name, const ParametricSurface& s, const CompareOptions& o) {
  if (o.levels.empty()) throw InputError("compare: no levels");
  for (int n : o.levels)
    if (n < 1 || n > 4096) throw InputError("compare: level " + std::to_string(n) + " outside 1..4096");
  if (o.monteCarlo < 0 || o.monteCarlo > 100000000)
    throw InputError("compare: Monte Carlo count " + std::to_string(o.monteCarlo) + " outside 0..100000000");
  CompareResult r;
  r.name = name;
  for (int n : o.levels) {
    CompareLevel level = compareLevel(s, n, o);
    if (!r.levels.empty()) {
      const CompareLevel& prev = r.levels.back();
      if (!prev.flat && !level.flat && prev.meanError > 0.0 && level.meanError > 0.0 && n != prev.n)
        level.order = std::log(prev.meanError / level.meanError) / std::log(double(n) / prev.n);
    }
    r.levels.push_back(level);
  }
  return r;
}

const std::vector<std::string>& builtinSurfaceNames() {
  static const std::vector<std::string> names = {"sphere", "torus", "cylinder", "cone", "saddle"};
  return names;
}

std::shared_ptr<const ParametricSurface> builtinSurface(const std::string& name) {
  const Vec3 o = Vec3::Zero();
  if (name == "sphere") return std::make_shared<NurbsSurface>(sphere(o, 1.0));
  if (name == "torus") return std::make_shared<NurbsSurface>(torus(o, 1.0, 0.4));
  if (name == "cylinder") return std::make_shared<NurbsSurface>(cylinder(o, 1.0, 0.0, 2.0));
  if (name == "cone") return std::make_shared<NurbsSurface>(cone(o, 1.0, 0.0, 0.0, 1.5));
  if (name == "saddle") return std::make_shared<NurbsSurface>(saddle(1.0));
  return nullptr;
}

}  // namespace silimp
