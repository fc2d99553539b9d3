#include "duplicate_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace silimp::test {
namespace {

Vec2 direction(const Vec2& a, const Vec2& b) {
  const double len = (b - a).norm();
  return len > 0.0 ? Vec2((b - a) / len) : Vec2(Vec2::Zero());
}

// Ink covers only where it runs the same way, either direction, within the
// angle (a crossing is not a duplicate). A segment of next to no length
// (1e-9 mm) runs no way: it is no ink.
bool parallel(const Vec2& dir, const Vec2& a, const Vec2& b, double cosAngle) {
  return (b - a).norm() > 1e-9 && std::abs(dir.dot(direction(a, b))) >= cosAngle;
}

// Whether p (at arc length s of `path`) is within tol - slack of the path's
// own ink more than 3 tol (+ 5 slack) back along it: around the loop when the path is
// closed (ends within tol + slack), so a loop's end is not covered by its
// own start.
bool ownCovered(const PlotPath& path, const Vec2& p, const Vec2& dir, double s, double tol, double slack,
                double cosAngle) {
  const double length = pathLength(path), gap = (path.back() - path.front()).norm();
  const bool loop = gap <= tol + slack;
  // Rounded coordinates move arc lengths too, by up to a thousandth of a
  // millimetre per vertex: the window grows by 5 slacks.
  const double back = 3 * tol + 5 * slack;
  const double from = loop ? s + back - (length + gap) : -1.0, to = s - back;
  double t = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    const double t0 = std::max(t, from), t1 = std::min(t + len, to);
    t += len;
    if (!(t1 > t0) || len == 0.0 || !parallel(dir, path[i - 1], path[i], cosAngle)) continue;
    const Vec2 d = (path[i] - path[i - 1]) / len;
    if (segmentDistance(p, path[i - 1] + d * (t0 - (t - len)), path[i - 1] + d * (t1 - (t - len))) <= tol - slack)
      return true;
  }
  return false;
}

// The segments of the paths drawn so far, by grid cell.
class Earlier {
 public:
  explicit Earlier(double cell) : cell_(cell) {}
  void add(const PlotPath& p, double tol) {
    for (std::size_t i = 1; i < p.size(); ++i) {
      const Vec2 lo = p[i].cwiseMin(p[i - 1]).array() - tol, hi = p[i].cwiseMax(p[i - 1]).array() + tol;
      for (long long x = cell(lo.x()); x <= cell(hi.x()); ++x)
        for (long long y = cell(lo.y()); y <= cell(hi.y()); ++y) cells_[key(x, y)].push_back({p[i - 1], p[i]});
    }
  }
  bool covers(const Sample& x, double tol, double cosAngle) const {
    const auto it = cells_.find(key(cell(x.p.x()), cell(x.p.y())));
    if (it == cells_.end()) return false;
    for (const auto& [a, b] : it->second)
      if (parallel(x.dir, a, b, cosAngle) && segmentDistance(x.p, a, b) <= tol) return true;
    return false;
  }

 private:
  long long cell(double v) const { return std::llround(std::floor(v / cell_)); }
  static long long key(long long x, long long y) { return x * 4000037LL + y; }
  double cell_;
  std::unordered_map<long long, std::vector<std::pair<Vec2, Vec2>>> cells_;
};

}  // namespace

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

std::vector<Sample> samples(const PlotPath& path, double spacing) {
  std::vector<Sample> out;
  double s = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    Vec2 dir = path.size() >= 2 ? direction(path[0], path[1]) : Vec2(Vec2::Zero());
    if (i > 0) {
      const double len = (path[i] - path[i - 1]).norm();
      dir = direction(path[i - 1], path[i]);
      const int m = std::max(1, int(std::ceil(len / spacing)));
      for (int j = 1; j < m; ++j)
        out.push_back({path[i - 1] + (path[i] - path[i - 1]) * (double(j) / m), s + len * j / m, dir});
      s += len;
    }
    out.push_back({path[i], s, dir});
  }
  return out;
}

std::vector<std::size_t> penOrder(const std::vector<PenLayer>& layers) {
  std::vector<std::size_t> order(layers.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return layers[a].pen.widthMm > layers[b].pen.widthMm; });
  return order;
}

double longestDuplicate(const std::vector<PenLayer>& layers, double tol, double spacing, double angleDeg,
                        double slack) {
  const double cosAngle = std::cos(angleDeg * M_PI / 180);
  Earlier before(std::max(4 * tol, 0.5));
  double longest = 0.0;
  for (std::size_t l : penOrder(layers))
    for (const PlotPath& path : layers[l].paths) {
      if (path.empty()) continue;
      double runStart = -1.0;
      for (const Sample& x : samples(path, spacing)) {
        if (!(ownCovered(path, x.p, x.dir, x.s, tol, slack, cosAngle) || before.covers(x, tol - slack, cosAngle))) {
          runStart = -1.0;
          continue;
        }
        if (runStart < 0.0) runStart = x.s;
        longest = std::max(longest, x.s - runStart);
      }
      before.add(path, tol);
    }
  return longest;
}

}  // namespace silimp::test
