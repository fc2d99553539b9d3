#include "render/drawing.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {

std::size_t Drawing::pathCount() const {
  std::size_t n = 0;
  for (const DrawGroup& g : groups) n += g.paths.size();
  return n;
}

std::size_t Drawing::pointCount() const {
  std::size_t n = 0;
  for (const DrawGroup& g : groups)
    for (const DrawPath& p : g.paths) n += p.points.size();
  return n;
}

namespace {

template <int D>
double segmentDistance2(const Eigen::Matrix<double, D, 1>& p, const Eigen::Matrix<double, D, 1>& a,
                        const Eigen::Matrix<double, D, 1>& b) {
  const Eigen::Matrix<double, D, 1> ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0.0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

}  // namespace

template <int D>
std::vector<Eigen::Matrix<double, D, 1>> simplifyPolyline(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                                                          double tolerance) {
  const int n = static_cast<int>(points.size());
  if (n <= 2) return points;
  const double tol2 = tolerance * tolerance;
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  // Explicit stack instead of recursion (strokes may have many points).
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = -1.0;
    int at = -1;
    for (int i = a + 1; i < b; ++i) {
      const double d = segmentDistance2<D>(points[i], points[a], points[b]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (at >= 0 && worst > tol2) {
      keep[at] = 1;
      stack.emplace_back(a, at);
      stack.emplace_back(at, b);
    }
  }
  std::vector<Eigen::Matrix<double, D, 1>> out;
  for (int i = 0; i < n; ++i)
    if (keep[i]) out.push_back(points[i]);
  return out;
}

template std::vector<Eigen::Matrix<double, 2, 1>> simplifyPolyline<2>(const std::vector<Eigen::Matrix<double, 2, 1>>&,
                                                                      double);
template std::vector<Eigen::Matrix<double, 3, 1>> simplifyPolyline<3>(const std::vector<Eigen::Matrix<double, 3, 1>>&,
                                                                      double);

std::vector<Vec2> mitredNormals(const std::vector<Vec2>& c) {
  const int n = static_cast<int>(c.size());
  std::vector<Vec2> out(n, Vec2::Zero());
  if (n < 2) return out;
  auto dir = [&](int a, int b) {
    const Vec2 d = c[b] - c[a];
    const double len = d.norm();
    return len > 1e-12 ? Vec2(d / len) : Vec2(Vec2::Zero());
  };
  for (int i = 0; i < n; ++i) {
    const Vec2 dp = i > 0 ? dir(i - 1, i) : dir(0, 1);
    const Vec2 dn = i + 1 < n ? dir(i, i + 1) : dir(n - 2, n - 1);
    Vec2 t = dp + dn;
    if (t.norm() < 1e-9) t = dp.norm() > 0 ? dp : dn;
    if (t.norm() < 1e-12) continue;  // a run of coincident points: no direction
    t.normalize();
    const Vec2 nrm(-t.y(), t.x());
    const Vec2 segN(-dp.y(), dp.x());
    const double cosHalf = std::abs(nrm.dot(segN));
    out[i] = nrm / std::max(0.5, cosHalf > 0 ? cosHalf : 1.0);
  }
  return out;
}

}  // namespace silimp
