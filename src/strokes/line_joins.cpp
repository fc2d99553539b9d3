#include "strokes/line_joins.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

#include "strokes/chain.hpp"

namespace silimp {
namespace {

double polylineLength(const std::vector<StrokeVertex>& pts) {
  double len = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) len += (pts[i].p - pts[i - 1].p).norm();
  return len;
}

// Numbers the end points, one number per cluster of ends within the
// tolerance (a grid of cells that wide; the first end of a cluster names it).
class EndClusters {
 public:
  explicit EndClusters(double tolerance) : tol_(tolerance) {}
  int id(const Vec3& p) {
    const auto c = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells_.end()) continue;
          for (const auto& [q, n] : it->second)
            if ((q - p).norm() <= tol_) return n;
        }
    cells_[key(c[0], c[1], c[2])].emplace_back(p, count_);
    return count_++;
  }
  int count() const { return count_; }

 private:
  std::array<std::int64_t, 3> cellOf(const Vec3& p) const {
    return {std::int64_t(std::floor(p.x() / tol_)), std::int64_t(std::floor(p.y() / tol_)),
            std::int64_t(std::floor(p.z() / tol_))};
  }
  static std::int64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    const std::uint64_t m = (1u << 21) - 1;
    return std::int64_t(((std::uint64_t(x) & m) << 42) | ((std::uint64_t(y) & m) << 21) | (std::uint64_t(z) & m));
  }
  double tol_;
  int count_ = 0;
  std::unordered_map<std::int64_t, std::vector<std::pair<Vec3, int>>> cells_;
};

}  // namespace

int joinLines(std::vector<Stroke>& strokes, double tolerance, int firstLine) {
  if (!(tolerance > 0.0)) return 0;
  EndClusters ends(tolerance);
  std::vector<std::pair<int, int>> segments;
  std::map<std::pair<int, int>, int> strokeOf;  // (lower end, higher end) -> stroke
  for (int s = 0; s < static_cast<int>(strokes.size()); ++s) {
    const Stroke& st = strokes[s];
    if (st.line || st.points.size() < 2) continue;
    const int a = ends.id(st.points.front().p), b = ends.id(st.points.back().p);
    if (a == b) continue;  // closed
    if (strokeOf.emplace(std::minmax(a, b), s).second) segments.emplace_back(a, b);
  }
  int lines = 0;
  for (const Chain& chain : chainSegments(ends.count(), segments)) {
    if (chain.size() < 3) continue;  // one stroke: nothing to join
    std::vector<int> members;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const int s = strokeOf.at(std::minmax(chain[k], chain[k + 1]));
      // Turned to run from chain[k] to chain[k + 1].
      if (ends.id(strokes[s].points.front().p) != chain[k]) std::reverse(strokes[s].points.begin(), strokes[s].points.end());
      members.push_back(s);
    }
    double total = 0.0;
    std::vector<double> length;
    for (int s : members) total += length.emplace_back(polylineLength(strokes[s].points));
    double at = 0.0;
    for (std::size_t k = 0; k < members.size(); ++k) {
      Stroke& st = strokes[members[k]];
      st.line = firstLine + lines;
      st.arcBegin = total > 0.0 ? at / total : 0.0;
      at += length[k];
      st.arcEnd = total > 0.0 ? at / total : 1.0;
    }
    ++lines;
  }
  return lines;
}

}  // namespace silimp
