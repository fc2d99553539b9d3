#include "strokes/hatching.hpp"

#include "strokes/mesh_vertex.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <span>

namespace silimp {
namespace {

// Where a level line crosses a tessellation edge (a, b), a < b.
struct Crossing {
  int a = 0, b = 0;
  double t = 0.0;  // from a to b
};

struct Segment {
  Crossing ends[2];
  int triangle = 0;
  bool used = false;
};

// A point of a level line: where it crosses an edge of `triangle` (the one
// the line came through to reach it; the first point's own).
struct LevelPoint {
  Crossing at;
  int triangle = 0;
};

std::uint64_t edgeKey(int a, int b) { return (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b)); }

// The lines of one family over the triangles `triangles` (vertex positions
// from position(i)): levels of g(p) = a.p at multiples of `spacing` (offset
// by half a step, so that no level passes through the origin's grid
// exactly), each triangle's piece chained to the next through shared edges.
template <class Position>
std::vector<std::vector<LevelPoint>> levelLines(std::span<const Eigen::Vector3i> triangles, std::span<const int> which,
                                                Position&& position, const Vec3& a, double spacing) {
  const auto g = [&](int i) { return a.dot(position(i)) / spacing - 0.5; };
  // Segments per level, in triangle order.
  std::map<long, std::vector<Segment>> levels;
  for (const int t : which) {
    const Eigen::Vector3i& tri = triangles[t];
    const double g3[3] = {g(tri[0]), g(tri[1]), g(tri[2])};
    const double lo = std::min({g3[0], g3[1], g3[2]}), hi = std::max({g3[0], g3[1], g3[2]});
    for (long k = long(std::ceil(lo)); k <= long(std::floor(hi)) && hi > lo; ++k) {
      Segment s;
      s.triangle = t;
      int found = 0;
      for (int e = 0; e < 3 && found < 2; ++e) {
        int i = tri[e], j = tri[(e + 1) % 3];
        double gi = g3[e] - double(k), gj = g3[(e + 1) % 3] - double(k);
        if (i > j) std::swap(i, j), std::swap(gi, gj);
        // Half-open at the upper end, so a level through a vertex cuts two edges, not three.
        if ((gi < 0.0) == (gj < 0.0)) continue;
        s.ends[found++] = Crossing{i, j, gi / (gi - gj)};
      }
      if (found == 2) levels[k].push_back(s);
    }
  }
  std::vector<std::vector<LevelPoint>> lines;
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
        std::vector<LevelPoint> line{{segs[start].ends[from], segs[start].triangle}};
        int seg = start, end = 1 - from;
        while (seg >= 0) {
          segs[seg].used = true;
          const Crossing c = segs[seg].ends[end];
          line.push_back({c, segs[seg].triangle});
          const int next = other(seg, c);
          if (next < 0) break;
          end = edgeKey(segs[next].ends[0].a, segs[next].ends[0].b) == edgeKey(c.a, c.b) ? 1 : 0;
          seg = next;
        }
        lines.push_back(std::move(line));
      }
  }
  return lines;
}

StrokeVertex vertexAt(const Face& face, const Vec3& normal, const Vec2& uv) {
  StrokeVertex v;
  v.uv = uv;
  v.p = face.surface->point(uv.x(), uv.y());
  v.n = normal;
  return v;
}

Vec2 uvOf(const FaceTessellation& tess, const Crossing& c) { return (1.0 - c.t) * tess.uv[c.a] + c.t * tess.uv[c.b]; }

// One family on a face: the level lines of its tessellation, cut at the
// trim (pieces through triangles the trim crosses are sampled and their
// crossings bisected).
void family(const Face& face, const FaceTessellation& tess, const Vec3& normal, const Vec3& a, double spacing,
            std::vector<std::vector<StrokeVertex>>& out) {
  std::vector<int> all(tess.triangleCount());
  for (int t = 0; t < tess.triangleCount(); ++t) all[t] = t;
  const auto lines = levelLines(
      tess.triangles, all, [&](int i) { return tess.positions[i]; }, a, spacing);
  auto inside = [&](const Vec2& q) { return face.inside(q.x(), q.y()); };
  for (const std::vector<LevelPoint>& chain : lines) {
    std::vector<StrokeVertex> line;
    auto flush = [&] {
      if (line.size() >= 2) out.push_back(std::move(line));
      line.clear();
    };
    const Vec2 first = uvOf(tess, chain[0].at);
    if (inside(first)) line.push_back(vertexAt(face, normal, first));
    for (std::size_t i = 1; i < chain.size(); ++i) {
      const Vec2 p = uvOf(tess, chain[i - 1].at), q = uvOf(tess, chain[i].at);
      if (!tess.crossesTrim[chain[i].triangle]) {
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

// The lines' direction in a plane of normal `normal`, and whether the tone
// calls for the crossing family; the spacing of each family.
struct Families {
  Vec3 along, across;
  bool crossed = false;
  double spacing = 0.0;
};

Families familiesFor(const Vec3& normal, double tone, const HatchOptions& o) {
  Families f;
  f.along = o.light - o.light.dot(normal) * normal;
  if (f.along.norm() < 0.2 * o.light.norm()) f.along = o.up.cross(normal);
  if (f.along.norm() < 1e-6) f.along = Vec3::UnitX() - normal.x() * normal;
  f.along.normalize();
  f.across = normal.cross(f.along).normalized();
  f.crossed = tone > o.crossAbove;
  // Ink per unit area is 1 / spacing per family: two families share it.
  f.spacing = o.spacing / tone * (f.crossed ? 2.0 : 1.0);
  return f;
}

}  // namespace

std::vector<std::vector<StrokeVertex>> hatchFace(const Face& face, const FaceTessellation& tess, const Vec3& normal,
                                                 double tone, const HatchOptions& o) {
  std::vector<std::vector<StrokeVertex>> out;
  if (!(tone > 0.0) || !(o.spacing > 0.0) || tess.triangleCount() == 0) return out;
  const Families f = familiesFor(normal, tone, o);
  family(face, tess, normal, f.across, f.spacing, out);
  if (f.crossed) family(face, tess, normal, f.along, f.spacing, out);
  return out;
}

std::vector<std::vector<StrokeVertex>> hatchRegion(const MeshData& m, const FlatRegion& r, double tone,
                                                   const HatchOptions& o, std::span<const float> vertexImportance) {
  std::vector<std::vector<StrokeVertex>> out;
  if (!(tone > 0.0) || !(o.spacing > 0.0) || r.triangles.empty()) return out;
  const Families f = familiesFor(r.normal, tone, o);
  const TriMesh& mesh = *m.mesh;
  for (int k = 0; k < (f.crossed ? 2 : 1); ++k)
    for (const std::vector<LevelPoint>& chain : levelLines(
             mesh.triangles, r.triangles, [&](int i) { return mesh.positions[i]; }, k ? f.along : f.across,
             f.spacing)) {
      std::vector<StrokeVertex> line;
      for (const LevelPoint& p : chain) {
        line.push_back(meshEdgeVertex(m, p.triangle, p.at.a, p.at.b, p.at.t, vertexImportance));
        line.back().n = r.normal;
      }
      if (line.size() >= 2) out.push_back(std::move(line));
    }
  return out;
}

}  // namespace silimp
