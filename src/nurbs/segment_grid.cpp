#include "nurbs/segment_grid.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {
namespace {

std::int64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
  const std::uint64_t m = (1u << 21) - 1;
  return std::int64_t(((std::uint64_t(x) & m) << 42) | ((std::uint64_t(y) & m) << 21) | (std::uint64_t(z) & m));
}

}  // namespace

std::pair<double, double> closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& q) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return {t, (a + t * ab - q).squaredNorm()};
}

SegmentGrid::SegmentGrid(double cell, double pad) : cell_(cell), pad_(pad) {}

void SegmentGrid::add(int line, int segment, const Vec3& a, const Vec3& b) {
  // Filed a stretch of at most a cell at a time: a long piece costs cells in
  // proportion to its length, not to its box's volume.
  const int n = std::max(1, static_cast<int>(std::min(std::ceil((b - a).norm() / cell_), 1e6)));
  const std::pair<int, int> piece(line, segment);
  for (int k = 0; k < n; ++k) {
    const Vec3 p0 = a + (b - a) * (double(k) / n);
    const Vec3 p1 = k + 1 == n ? b : Vec3(a + (b - a) * (double(k + 1) / n));
    const Vec3 lo = p0.cwiseMin(p1).array() - pad_, hi = p0.cwiseMax(p1).array() + pad_;
    const auto c0 = cellOf(lo), c1 = cellOf(hi);
    for (auto x = c0[0]; x <= c1[0]; ++x)
      for (auto y = c0[1]; y <= c1[1]; ++y)
        for (auto z = c0[2]; z <= c1[2]; ++z) {
          auto& list = cells_[key(x, y, z)];
          if (list.empty() || list.back() != piece) list.push_back(piece);  // once per cell
        }
  }
}

double SegmentGrid::cellFor(double extent, double reach, double meanPiece) {
  return std::max({2.0 * reach, std::min(extent / 256.0, 16.0 * meanPiece), extent * 1e-6, 1e-300});
}

const std::vector<std::pair<int, int>>* SegmentGrid::at(const Vec3& q) const {
  const auto c = cellOf(q);
  const auto it = cells_.find(key(c[0], c[1], c[2]));
  return it == cells_.end() ? nullptr : &it->second;
}

std::array<std::int64_t, 3> SegmentGrid::cellOf(const Vec3& p) const {
  return {std::int64_t(std::floor(p.x() / cell_)), std::int64_t(std::floor(p.y() / cell_)),
          std::int64_t(std::floor(p.z() / cell_))};
}

}  // namespace silimp
