#include "render/line_agreement.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace silimp {
namespace {

struct Sample {
  Vec2 p;
  double length;  // the polyline length it stands for
};

std::vector<Sample> samples(std::span<const Polyline2> lines, double spacing) {
  std::vector<Sample> out;
  for (const Polyline2& l : lines)
    for (std::size_t i = 1; i < l.size(); ++i) {
      const Vec2 a = l[i - 1], b = l[i];
      const double len = (b - a).norm();
      if (!(len > 0.0) || !std::isfinite(len)) continue;
      const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
      for (int k = 0; k < n; ++k) out.push_back({a + (b - a) * ((k + 0.5) / n), len / n});
    }
  return out;
}

// Samples in a grid of cells one tolerance wide: near() looks at the 3 x 3 cells around.
class SampleIndex {
 public:
  SampleIndex(const std::vector<Sample>& s, double cell) : cell_(cell) {
    for (const Sample& x : s) cells_[key(cellOf(x.p.x()), cellOf(x.p.y()))].push_back(x.p);
  }
  bool near(const Vec2& p, double tolerance) const {
    const std::int64_t cx = cellOf(p.x()), cy = cellOf(p.y());
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Vec2& q : it->second)
          if ((q - p).squaredNorm() <= tolerance * tolerance) return true;
      }
    return false;
  }

 private:
  std::int64_t cellOf(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }
  static std::int64_t key(std::int64_t x, std::int64_t y) { return (x << 32) ^ (y & 0xffffffff); }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Vec2>> cells_;
};

}  // namespace

LineAgreement lineAgreement(std::span<const Polyline2> reference, std::span<const Polyline2> optional,
                            std::span<const Polyline2> candidate, double tolerance) {
  const double spacing = 0.25 * tolerance;
  const std::vector<Sample> ref = samples(reference, spacing), opt = samples(optional, spacing),
                            cand = samples(candidate, spacing);
  std::vector<Sample> anyRef = ref;
  anyRef.insert(anyRef.end(), opt.begin(), opt.end());
  const SampleIndex candIndex(cand, tolerance), refIndex(anyRef, tolerance);
  LineAgreement a;
  double found = 0.0, precise = 0.0;
  for (const Sample& s : ref) {
    a.referenceLength += s.length;
    if (candIndex.near(s.p, tolerance)) found += s.length;
  }
  for (const Sample& s : cand) {
    a.candidateLength += s.length;
    if (refIndex.near(s.p, tolerance)) precise += s.length;
  }
  a.recall = a.referenceLength > 0.0 ? found / a.referenceLength : 1.0;
  a.precision = a.candidateLength > 0.0 ? precise / a.candidateLength : 1.0;
  return a;
}

}  // namespace silimp
