// A uniform grid of square cells over a box of the page (dense, not hashed:
// the cell count is bounded instead), each cell a list of small values: the
// spatial index of the plotter passes that ask "what lies near here" (path
// ends to merge, ink already kept when removing duplicates).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

template <class T>
class PlaneGrid {
 public:
  // Covers [lo, hi] with cells of side at least `minCell`, made larger when
  // that would take more than about `maxCells` cells (a tolerance tiny next
  // to the drawing), so memory stays O(maxCells). Boxes reaching outside
  // [lo, hi] land in the border cells, so nothing is lost, only slower.
  PlaneGrid(const Vec2& lo, const Vec2& hi, double minCell, std::size_t maxCells) : lo_(lo) {
    // Extents that are negative, infinite or NaN (no points, bad points)
    // give one cell: still correct, as every box clamps into it.
    auto extent = [](double v) { return v > 0.0 && v < 1e300 ? v : 0.0; };
    const double w = extent(hi.x() - lo.x()), h = extent(hi.y() - lo.y());
    const double n = double(std::max<std::size_t>(maxCells, 1));
    // (w/c + 1)(h/c + 1) = wh/c² + (w+h)/c + 1 <= 2n + 1 for c no smaller
    // than both terms below.
    double c = std::max({minCell, std::sqrt(w * h / n), (w + h) / n});
    if (!(c > 0.0 && c < 1e300)) c = 1.0;
    inverse_ = 1.0 / c;
    nx_ = int(w * inverse_) + 1;
    ny_ = int(h * inverse_) + 1;
    head_.assign(std::size_t(nx_) * std::size_t(ny_), kNone);
  }

  std::size_t cells() const { return head_.size(); }
  // The cell holding p: values inserted in the order of their cells lie
  // together in memory, which makes lookups near each other cheap.
  std::size_t cellOf(const Vec2& p) const { return index(column(p.x()), row(p.y())); }
  void reserve(std::size_t entries) {
    entries_.reserve(entries);
    cellOfEntry_.reserve(entries);
  }

  // Adds `value` to every cell the box [lo, hi] touches.
  void insert(const Vec2& lo, const Vec2& hi, const T& value) {
    const int x0 = column(lo.x()), x1 = column(hi.x()), y0 = row(lo.y()), y1 = row(hi.y());
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::size_t cell = index(x, y);
        entries_.push_back({value, head_[cell]});
        cellOfEntry_.push_back(std::uint32_t(cell));
        head_[cell] = std::uint32_t(entries_.size() - 1);
      }
  }

  // Calls visit(value) for the values of every cell the box [lo, hi]
  // touches: each value inserted with a box that overlaps it, and possibly
  // others; one inserted into several of those cells comes once per cell.
  template <class Visit>
  void query(const Vec2& lo, const Vec2& hi, Visit&& visit) const {
    const int x0 = column(lo.x()), x1 = column(hi.x()), y0 = row(lo.y()), y1 = row(hi.y());
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (std::uint32_t e = head_[index(x, y)]; e != kNone; e = entries_[e].next) visit(entries_[e].value);
  }

  // As query, but each value once: corner(value) gives the lower corner of
  // the box it was inserted with, and a value is visited only from the cell
  // holding the lower corner of where that box meets [lo, hi] (one it was
  // inserted into).
  template <class Corner, class Visit>
  void queryOnce(const Vec2& lo, const Vec2& hi, Corner&& corner, Visit&& visit) const {
    const int x0 = column(lo.x()), x1 = column(hi.x()), y0 = row(lo.y()), y1 = row(hi.y());
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (std::uint32_t e = head_[index(x, y)]; e != kNone; e = entries_[e].next) {
          const T& v = entries_[e].value;
          const Vec2 from = corner(v).cwiseMax(lo);
          if (column(from.x()) == x && row(from.y()) == y) visit(v);
        }
  }

  // Undoes every insert made since mark() returned `mark`.
  std::size_t mark() const { return entries_.size(); }
  void rollback(std::size_t mark) {
    // Newest first, each entry is its cell's head when its turn comes.
    for (std::size_t e = entries_.size(); e-- > mark;) head_[cellOfEntry_[e]] = entries_[e].next;
    entries_.resize(std::min(mark, entries_.size()));
    cellOfEntry_.resize(entries_.size());
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  struct Entry {
    T value;
    std::uint32_t next;  // the cell's next (older) entry, or kNone
  };

  // Cell coordinate of v (in cells from the box's corner), clamped to
  // [0, n); NaN goes to 0 rather than into undefined behaviour.
  static int clampCell(double v, int n) { return v >= 0.0 ? (v < double(n) ? int(v) : n - 1) : 0; }
  int column(double x) const { return clampCell((x - lo_.x()) * inverse_, nx_); }
  int row(double y) const { return clampCell((y - lo_.y()) * inverse_, ny_); }
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(nx_) + std::size_t(x); }

  Vec2 lo_;
  double inverse_ = 1.0;  // of the cell size
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> head_;  // per cell: its newest entry, or kNone
  std::vector<Entry> entries_;       // each cell's entries linked newest first
  std::vector<std::uint32_t> cellOfEntry_;  // apart: only rollback reads it
};

}  // namespace silimp
