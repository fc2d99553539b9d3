#include "nurbs/segment_grid.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {

std::pair<double, double> closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& q) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return {t, (a + t * ab - q).squaredNorm()};
}

SegmentGrid::SegmentGrid(double cell, double pad) : cell_(cell), pad_(pad) {}

std::int64_t SegmentGrid::cellKey(const Vec3& p, int dx, int dy, int dz) const {
  const std::uint64_t m = (1u << 21) - 1;
  const auto c = [&](double x, int d) { return std::uint64_t(std::int64_t(std::floor(x / cell_)) + d) & m; };
  return std::int64_t((c(p.x(), dx) << 42) | (c(p.y(), dy) << 21) | c(p.z(), dz));
}

void SegmentGrid::add(int line, int segment, const Vec3& a, const Vec3& b) {
  // Filed a stretch of at most a cell at a time: a long piece costs cells in
  // proportion to its length, not to its box's volume.
  const int n = std::max(1, static_cast<int>(std::min(std::ceil((b - a).norm() / cell_), 1e6)));
  const Piece piece(line, segment);
  const std::size_t first = filed_.size();
  for (int k = 0; k < n; ++k) {
    const Vec3 p0 = a + (b - a) * (double(k) / n);
    const Vec3 p1 = k + 1 == n ? b : Vec3(a + (b - a) * (double(k + 1) / n));
    const Vec3 lo = p0.cwiseMin(p1).array() - pad_, hi = p0.cwiseMax(p1).array() + pad_;
    const auto cells = [&](double from, double to) {
      return static_cast<int>(std::floor(to / cell_) - std::floor(from / cell_));
    };
    const int nx = cells(lo.x(), hi.x()), ny = cells(lo.y(), hi.y()), nz = cells(lo.z(), hi.z());
    for (int x = 0; x <= nx; ++x)
      for (int y = 0; y <= ny; ++y)
        for (int z = 0; z <= nz; ++z) filed_.emplace_back(cellKey(lo, x, y, z), piece);
  }
  // Once per cell: a piece's stretches share cells (one stretch's cells
  // are distinct already).
  if (n == 1) return;
  std::sort(filed_.begin() + std::ptrdiff_t(first), filed_.end());
  filed_.erase(std::unique(filed_.begin() + std::ptrdiff_t(first), filed_.end()), filed_.end());
}

void SegmentGrid::index() {
  // Stable by cell: within a cell, pieces stay in the order they were added.
  std::stable_sort(filed_.begin(), filed_.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  keys_.resize(filed_.size());
  pieces_.resize(filed_.size());
  for (std::size_t i = 0; i < filed_.size(); ++i) {
    keys_[i] = filed_[i].first;
    pieces_[i] = filed_[i].second;
  }
  filed_ = {};
}

std::span<const SegmentGrid::Piece> SegmentGrid::at(const Vec3& q) const {
  const std::int64_t key = cellKey(q);
  const auto [lo, hi] = std::equal_range(keys_.begin(), keys_.end(), key);
  return {pieces_.data() + (lo - keys_.begin()), static_cast<std::size_t>(hi - lo)};
}

double SegmentGrid::cellFor(double extent, double reach, double meanPiece, std::size_t pieces) {
  // Few pieces: one cell holds them all, and a query walks them.
  if (pieces <= 128) return std::max({4.0 * extent, 4.0 * reach, 1e-300});
  return std::max({2.0 * reach, std::min(extent / 256.0, 16.0 * meanPiece), extent * 1e-6, 1e-300});
}

double SegmentGrid::cellFor(std::span<const std::span<const Vec3>> polylines, double reach) {
  Box3 box;
  double length = 0.0;
  std::size_t pieces = 0;
  for (const auto& line : polylines)
    for (std::size_t i = 0; i < line.size(); ++i) {
      box.add(line[i]);
      if (i == 0) continue;
      length += (line[i] - line[i - 1]).norm();
      ++pieces;
    }
  return cellFor(box.diagonal(), reach, length / double(std::max<std::size_t>(pieces, 1)), pieces);
}

}  // namespace silimp
