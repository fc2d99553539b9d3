// Pieces of 3-D polylines (sampled edges) filed in a uniform grid of cells,
// to find the pieces near a point without walking every edge; and the
// nearest point of one piece. Plumbing for face adjacency and seam crossing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

// Closest point of segment [a, b] to q: its parameter in [0, 1] and the
// squared distance (a segment of no length: its start).
std::pair<double, double> closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& q);

// Each piece, named (line, segment) by the caller, is filed in every cell
// that it comes within `pad` of, so at(q) lists every piece within pad of q
// (and maybe others), in the order they were added. Add the pieces, then
// index() once; the grid is then read-only and safe to share between threads.
class SegmentGrid {
 public:
  using Piece = std::pair<int, int>;

  SegmentGrid() = default;
  SegmentGrid(double cell, double pad);

  void add(int line, int segment, const Vec3& a, const Vec3& b);
  void index();
  // The pieces filed in q's cell (empty when none are).
  std::span<const Piece> at(const Vec3& q) const;

  // A cell size for `pieces` pieces of mean length `meanPiece` spread over
  // `extent`, found within `reach`: a few pieces a cell, even where a trim
  // has millions, and no finer than 2 reaches (a stretch then meets at most
  // 27 cells) or a millionth of the extent; one cell for a few pieces.
  static double cellFor(double extent, double reach, double meanPiece, std::size_t pieces);
  // The same for the pieces of these polylines: their extent, mean piece
  // length and count.
  static double cellFor(std::span<const std::span<const Vec3>> polylines, double reach);

 private:
  std::int64_t cellKey(const Vec3& p, int dx = 0, int dy = 0, int dz = 0) const;
  double cell_ = 1.0, pad_ = 0.0;
  // (cell, piece) pairs, sorted by cell (then in the order added) by index().
  std::vector<std::pair<std::int64_t, Piece>> filed_;
  std::vector<std::int64_t> keys_;  // filed_'s cells, for the lookup
  std::vector<Piece> pieces_;       // filed_'s pieces
};

}  // namespace silimp
