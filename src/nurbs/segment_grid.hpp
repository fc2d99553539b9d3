// Pieces of 3-D polylines (sampled edges) filed in a uniform hash grid, to
// find the pieces near a point without walking every edge; and the nearest
// point of one piece. Plumbing for face adjacency and seam crossing.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

// Closest point of segment [a, b] to q: its parameter in [0, 1] and the
// squared distance (a segment of no length: its start).
std::pair<double, double> closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& q);

// Each piece, named (line, segment) by the caller, is filed in every cell
// that its box grown by `pad` meets, so at(q) lists every piece within pad of
// q (and maybe others), in the order they were added.
class SegmentGrid {
 public:
  SegmentGrid() = default;
  SegmentGrid(double cell, double pad);

  void add(int line, int segment, const Vec3& a, const Vec3& b);
  // A cell size for pieces of mean length `meanPiece` spread over `extent`,
  // found within `reach`: a few pieces a cell, even where a trim has millions,
  // and no finer than 2 reaches (a stretch then meets at most 27 cells) or a
  // millionth of the extent.
  static double cellFor(double extent, double reach, double meanPiece);
  // The pieces filed in q's cell; null when none are.
  const std::vector<std::pair<int, int>>* at(const Vec3& q) const;

 private:
  std::array<std::int64_t, 3> cellOf(const Vec3& p) const;
  double cell_ = 1.0, pad_ = 0.0;
  std::unordered_map<std::int64_t, std::vector<std::pair<int, int>>> cells_;
};

}  // namespace silimp
