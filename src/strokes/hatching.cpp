#include "strokes/hatching.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace silimp {
namespace {

// Where a level line crosses a tessellation edge (a, b), a < b.
struct Crossing {
  int a = 0, b = 0;
  double t = 0.0;  // from a to b
};

struct Segment {
  Crossing ends[2];
  bool trimmed = false;  // its triangle crosses the trim
  bool used = false;
};

std::uint64_t edgeKey(int a, int b) { return (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b)); }

StrokeVertex vertexAt(const Face& face, const Vec3& normal, const Vec2& uv) {
  StrokeVertex v;
  v.uv = uv;
  v.p = face.surface->point(uv.x(), uv.y());
  v.n = normal;
  return v;
}

Vec2 uvOf(const FaceTessellation& tess, const Crossing& c) {
  return (1.0 - c.t) * tess.uv[c.a] + c.t * tess.uv[c.b];
}

// The lines of one family: levels of g(p) = a.p at multiples of `spacing`
// (offset by half a step, so that no level passes through the origin's
// grid exactly), chained through shared edges.
void family(const Face& face, const FaceTessellation& tess, const Vec3& normal, const Vec3& a, double spacing,
            std::vector<std::vector<StrokeVertex>>& out) {
  const int nv = tess.vertexCount();
  std::vector<double> g(nv);
  for (int i = 0; i < nv; ++i) g[i] = a.dot(tess.positions[i]) / spacing - 0.5;
  // Segments per level, in triangle order.
  std::map<long, std::vector<Segment>> levels;
  for (int t = 0; t < tess.triangleCount(); ++t) {
    const Eigen::Vector3i& tri = tess.triangles[t];
    const double lo = std::min({g[tri[0]], g[tri[1]], g[tri[2]]}), hi = std::max({g[tri[0]], g[tri[1]], g[tri[2]]});
    for (long k = long(std::ceil(lo)); k <= long(std::floor(hi)) && hi > lo; ++k) {
      Segment s;
      int found = 0;
      for (int e = 0; e < 3 && found < 2; ++e) {
        int i = tri[e], j = tri[(e + 1) % 3];
        if (i > j) std::swap(i, j);
        const double gi = g[i] - double(k), gj = g[j] - double(k);
        // Half-open at the upper end, so a level through a vertex cuts two edges, not three.
        if ((gi < 0.0) == (gj < 0.0)) continue;
        s.ends[found++] = Crossing{i, j, gi / (gi - gj)};
      }
      if (found < 2) continue;
      s.trimmed = tess.crossesTrim[t] != 0;
      levels[k].push_back(s);
    }
  }
  for (auto& [level, segs] : levels) {
    std::multimap<std::uint64_t, int> byEdge;
    for (int i = 0; i < int(segs.size()); ++i)
      for (const Crossing& c : segs[i].ends) byEdge.emplace(edgeKey(c.a, c.b), i);
    auto other = [&](int seg, const Crossing& c) {
      auto [first, last] = byEdge.equal_range(edgeKey(c.a, c.b));
      for (auto it = first; it != last; ++it)
        if (it->second != seg && !segs[it->second].used) return it->second;
      return -1;
    };
    auto endsHere = [&](int seg, int end) { return other(seg, segs[seg].ends[end]) < 0; };
    // Open chains first (from an end no other segment shares), then closed ones.
    for (int pass = 0; pass < 2; ++pass)
      for (int start = 0; start < int(segs.size()); ++start) {
        if (segs[start].used) continue;
        int from = endsHere(start, 0) ? 0 : endsHere(start, 1) ? 1 : -1;
        if (from < 0) {
          if (pass == 0) continue;
          from = 0;
        }
        // Walk: (uv, trimmed-segment-before) per point.
        std::vector<std::pair<Vec2, bool>> chain{{uvOf(tess, segs[start].ends[from]), false}};
        int seg = start, end = 1 - from;
        while (seg >= 0) {
          segs[seg].used = true;
          const Crossing c = segs[seg].ends[end];
          chain.push_back({uvOf(tess, c), segs[seg].trimmed});
          const int next = other(seg, c);
          if (next < 0) break;
          end = edgeKey(segs[next].ends[0].a, segs[next].ends[0].b) == edgeKey(c.a, c.b) ? 1 : 0;
          seg = next;
        }
        // Cut at the trim: pieces through trimmed triangles are sampled and
        // their crossings bisected.
        std::vector<StrokeVertex> line;
        auto flush = [&] {
          if (line.size() >= 2) out.push_back(std::move(line));
          line.clear();
        };
        auto inside = [&](const Vec2& q) { return face.inside(q.x(), q.y()); };
        if (inside(chain[0].first)) line.push_back(vertexAt(face, normal, chain[0].first));
        for (std::size_t i = 1; i < chain.size(); ++i) {
          const Vec2 p = chain[i - 1].first, q = chain[i].first;
          if (!chain[i].second) {
            line.push_back(vertexAt(face, normal, q));
            continue;
          }
          constexpr int kSteps = 8;
          Vec2 prev = p;
          bool was = inside(p);
          for (int s = 1; s <= kSteps; ++s) {
            const Vec2 x = p + (q - p) * (double(s) / kSteps);
            const bool is = inside(x);
            if (is != was) {
              Vec2 lo = prev, hi = x;  // inside(lo) == was
              for (int b = 0; b < 20; ++b) {
                const Vec2 mid = 0.5 * (lo + hi);
                (inside(mid) == was ? lo : hi) = mid;
              }
              const Vec2 at = was ? lo : hi;
              line.push_back(vertexAt(face, normal, at));
              if (was) flush();
            }
            if (is && s == kSteps) line.push_back(vertexAt(face, normal, x));
            prev = x;
            was = is;
          }
        }
        flush();
      }
  }
}

}  // namespace

std::optional<Vec3> flatNormal(const FaceTessellation& tess, double degrees) {
  if (tess.normals.empty()) return std::nullopt;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& n : tess.normals) mean += n;
  if (!(mean.norm() > 0.0)) return std::nullopt;
  mean.normalize();
  const double c = std::cos(degrees * std::numbers::pi / 180.0);
  for (const Vec3& n : tess.normals)
    if (!(n.dot(mean) >= c)) return std::nullopt;
  return mean;
}

std::vector<std::vector<StrokeVertex>> hatchFace(const Face& face, const FaceTessellation& tess, const Vec3& normal,
                                                 double tone, const HatchOptions& o) {
  std::vector<std::vector<StrokeVertex>> out;
  if (!(tone > 0.0) || !(o.spacing > 0.0) || tess.triangleCount() == 0) return out;
  // The lines' direction in the face's plane, and the normal of their level planes.
  Vec3 along = o.light - o.light.dot(normal) * normal;
  if (along.norm() < 0.2 * o.light.norm()) along = o.up.cross(normal);
  if (along.norm() < 1e-6) along = Vec3::UnitX() - normal.x() * normal;
  along.normalize();
  const Vec3 across = normal.cross(along).normalized();
  const bool crossed = tone > o.crossAbove;
  // Ink per unit area is 1 / spacing per family: two families share it.
  const double spacing = o.spacing / tone * (crossed ? 2.0 : 1.0);
  family(face, tess, normal, across, spacing, out);
  if (crossed) family(face, tess, normal, along, spacing, out);
  return out;
}

}  // namespace silimp
