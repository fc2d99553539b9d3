#include "strokes/separation.hpp"

#include <cmath>

namespace silimp {

SampleGrid::SampleGrid(double radius) : r_(radius) {}

std::int64_t SampleGrid::key(const Vec3& p, int dx, int dy, int dz) const {
  const std::uint64_t m = (1u << 21) - 1;
  const auto c = [&](double x, int d) { return std::uint64_t(std::int64_t(std::floor(x / r_)) + d) & m; };
  return std::int64_t((c(p.x(), dx) << 42) | (c(p.y(), dy) << 21) | c(p.z(), dz));
}

void SampleGrid::add(const Vec3& p) { cells_[key(p)].push_back(p); }

bool SampleGrid::near(const Vec3& p) const {
  const double r2 = r_ * r_;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(key(p, dx, dy, dz));
        if (it == cells_.end()) continue;
        for (const Vec3& q : it->second)
          if ((q - p).squaredNorm() < r2) return true;
      }
  return false;
}

void SampleGrid::addPolyline(std::span<const StrokeVertex> points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    add(points[i].p);
    if (i + 1 == points.size()) break;
    const Vec3 a = points[i].p, b = points[i + 1].p;
    const int pieces = static_cast<int>(std::ceil((b - a).norm() / (0.5 * r_)));
    for (int k = 1; k < pieces; ++k) add(a + (b - a) * (double(k) / pieces));
  }
}

void separateStrokes(std::vector<TracedStroke>& strokes, double radius) {
  if (!(radius > 0.0)) return;
  SampleGrid grid(radius);
  for (TracedStroke& s : strokes) {
    auto& pts = s.points;
    if (pts.empty()) continue;
    const int seed = s.seedIndex;
    if (grid.near(pts[seed].p)) {
      pts.clear();
      continue;
    }
    int hi = seed;
    while (hi + 1 < static_cast<int>(pts.size()) && !grid.near(pts[hi + 1].p)) ++hi;
    int lo = seed;
    while (lo > 0 && !grid.near(pts[lo - 1].p)) --lo;
    if (hi - lo + 1 < 2) {
      pts.clear();
      continue;
    }
    pts = std::vector<StrokeVertex>(pts.begin() + lo, pts.begin() + hi + 1);
    s.seedIndex = seed - lo;
    grid.addPolyline(pts);
  }
}

}  // namespace silimp
