#include "plotter/path_merge.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "plotter/plane_grid.hpp"

namespace silimp {

namespace {

// Points this close are one point: the join drops the second of them.
constexpr double kSamePoint = 1e-9;

// End e (0 front, 1 back) of path i is end id 2i + e.
const Vec2& endPoint(const std::vector<PlotPath>& paths, std::uint32_t id) {
  const PlotPath& p = paths[id / 2];
  return id % 2 == 0 ? p.front() : p.back();
}

// Appends `from` (backwards when `reversed`) to `to`, dropping its first
// point when it repeats the last one of `to`.
void append(PlotPath& to, const PlotPath& from, bool reversed) {
  const std::size_t before = to.size();
  if (reversed)
    to.insert(to.end(), from.rbegin(), from.rend());
  else
    to.insert(to.end(), from.begin(), from.end());
  if (before > 0 && (to[before] - to[before - 1]).norm() <= kSamePoint) to.erase(to.begin() + std::ptrdiff_t(before));
}

}  // namespace

int mergePaths(std::vector<PlotPath>& paths, double tolerance) {
  if (!(tolerance > 0.0) || paths.size() < 2) return 0;
  const std::size_t n = paths.size();

  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::size_t ends = 0;
  for (const PlotPath& p : paths)
    if (!p.empty()) {
      for (const Vec2& q : {p.front(), p.back()}) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      ends += 2;
    }
  struct End {
    Vec2 at, other;  // this end, the path's other end
    std::uint32_t id;
  };
  // Cells a tolerance wide, or about one end per cell when the tolerance is
  // tiny next to the drawing.
  PlaneGrid<End> grid(lo, hi, tolerance, 2 * ends + 64);
  // Inserted cell by cell (a counting sort), so that ends near each other
  // are near in memory too.
  std::vector<std::uint32_t> cellOf(2 * n), first(grid.cells() + 1, 0), sorted(ends);
  for (std::uint32_t id = 0; id < 2 * n; ++id)
    if (!paths[id / 2].empty()) ++first[(cellOf[id] = std::uint32_t(grid.cellOf(endPoint(paths, id)))) + 1];
  for (std::size_t c = 1; c < first.size(); ++c) first[c] += first[c - 1];
  for (std::uint32_t id = 0; id < 2 * n; ++id)
    if (!paths[id / 2].empty()) sorted[first[cellOf[id]]++] = id;
  grid.reserve(ends);
  for (std::uint32_t id : sorted) {
    const Vec2& at = endPoint(paths, id);
    grid.insert(at, at, {at, endPoint(paths, id ^ 1u), id});
  }

  std::vector<char> used(n, 0);
  const double tol2 = tolerance * tolerance;
  const Vec2 reach = Vec2::Constant(tolerance);
  // The nearest free end within the tolerance of `at` (ties: lower id, so
  // lower path, then front before back), or -1; its squared distance in d2,
  // its path's other end in `other`.
  auto nearest = [&](const Vec2& at, double& d2, Vec2& other) {
    std::int64_t best = -1;
    d2 = std::numeric_limits<double>::infinity();
    grid.query(at - reach, at + reach, [&](const End& end) {
      const double d = (end.at - at).squaredNorm();
      if (d <= tol2 && (d < d2 || (d == d2 && end.id < best)) && !used[end.id / 2]) {
        best = end.id;
        d2 = d;
        other = end.other;
      }
    });
    return best;
  };

  // A chain is headSide (reversed) + seed + tailSide; each entry is a path
  // and whether it is drawn backwards.
  using Link = std::pair<std::uint32_t, bool>;
  std::vector<Link> headSide, tailSide;
  std::vector<PlotPath> merged;
  merged.reserve(n);
  int joins = 0;
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (used[seed]) continue;
    used[seed] = 1;
    if (paths[seed].empty()) {  // no ends: nothing joins it
      merged.push_back(std::move(paths[seed]));
      continue;
    }
    headSide.clear();
    tailSide.clear();
    Vec2 head = paths[seed].front(), tail = paths[seed].back();
    // Grows the chain at `end` (its tail, or its head) until no free end is
    // near, or its other end `other` is the nearest: then it closes as a
    // loop and grows no more at either end. Returns whether it closed.
    auto grow = [&](Vec2& end, const Vec2& other, std::vector<Link>& side, bool atTail) {
      for (;;) {
        double d2;
        Vec2 far;
        const std::int64_t id = nearest(end, d2, far);
        const double own = (other - end).squaredNorm();
        if (own <= tol2 && own <= d2) return true;
        if (id < 0) return false;
        const std::uint32_t path = std::uint32_t(id / 2);
        const bool atFront = id % 2 == 0;
        used[path] = 1;
        ++joins;
        // Whether it runs backwards in the chain: at the tail when it touches
        // by its back, at the head when it touches by its front.
        side.push_back({path, atTail ? !atFront : atFront});
        end = far;
      }
    };
    if (!grow(tail, head, tailSide, true)) grow(head, tail, headSide, false);

    if (headSide.empty() && tailSide.empty()) {
      merged.push_back(std::move(paths[seed]));
      continue;
    }
    std::size_t points = paths[seed].size();
    for (const auto* side : {&headSide, &tailSide})
      for (const Link& l : *side) points += paths[l.first].size();
    PlotPath chain;
    chain.reserve(points);
    for (auto l = headSide.rbegin(); l != headSide.rend(); ++l) append(chain, paths[l->first], l->second);
    append(chain, paths[seed], false);
    for (const Link& l : tailSide) append(chain, paths[l.first], l.second);
    merged.push_back(std::move(chain));
  }
  paths = std::move(merged);
  return joins;
}

}  // namespace silimp
