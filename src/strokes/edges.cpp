#include "strokes/edges.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "nurbs/construct.hpp"
#include "strokes/chain.hpp"

namespace silimp {
namespace {

// One edge of a face, sampled: a trim curve, or a side of an untrimmed domain.
struct Edge {
  int face = -1, index = -1;  // index: flat trim curve, or side 0 v=v0, 1 u=u1, 2 v=v1, 3 u=u0
  bool declared = false;      // the trim names its neighbour
  int nbFace = -1, nbIndex = -1;
  std::vector<Vec2> uv;
  std::vector<Vec3> p;
};

std::vector<Vec2> samplePolyline(const NurbsCurve2& c, const ParametricSurface& s, double tol) {
  std::vector<TrimCurve> one(1);
  one[0].curve = c;
  std::vector<Vec2> poly = loopPolyline(one, s, tol);
  poly.push_back(c.point(c.domain().second));
  return poly;
}

double polylineLength(const std::vector<Vec3>& p) {
  double len = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

// Closest point of segment [a, b] to q: parameter and squared distance.
std::pair<double, double> closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& q) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return {t, (a + t * ab - q).squaredNorm()};
}

// Segments of the edges without declared neighbours in a uniform 3-D grid.
class SegmentGrid {
 public:
  SegmentGrid(const std::vector<Edge>& edges, double cell, double pad) : edges_(edges), cell_(cell) {
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
      if (edges[e].declared) continue;
      const auto& p = edges[e].p;
      for (int s = 0; s + 1 < static_cast<int>(p.size()); ++s) {
        const Vec3 lo = p[s].cwiseMin(p[s + 1]).array() - pad, hi = p[s].cwiseMax(p[s + 1]).array() + pad;
        const auto a = cellOf(lo), b = cellOf(hi);
        for (auto x = a[0]; x <= b[0]; ++x)
          for (auto y = a[1]; y <= b[1]; ++y)
            for (auto z = a[2]; z <= b[2]; ++z) cells_[key(x, y, z)].emplace_back(e, s);
      }
    }
  }
  const std::vector<std::pair<int, int>>* at(const Vec3& q) const {
    const auto c = cellOf(q);
    const auto it = cells_.find(key(c[0], c[1], c[2]));
    return it == cells_.end() ? nullptr : &it->second;
  }

 private:
  std::array<std::int64_t, 3> cellOf(const Vec3& p) const {
    return {std::int64_t(std::floor(p.x() / cell_)), std::int64_t(std::floor(p.y() / cell_)),
            std::int64_t(std::floor(p.z() / cell_))};
  }
  static std::int64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    const std::uint64_t m = (1u << 21) - 1;
    return std::int64_t(((std::uint64_t(x) & m) << 42) | ((std::uint64_t(y) & m) << 21) | (std::uint64_t(z) & m));
  }
  const std::vector<Edge>& edges_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::pair<int, int>>> cells_;
};

// What lies across one sample of an edge.
struct Across {
  int edge = -1;  // index into the edge list, -1: nothing (a boundary)
  Vec2 uv = Vec2::Zero();
};

}  // namespace

std::vector<FaceEdgeLine> surfaceEdgeLines(std::span<const Face> faces, const EdgeOptions& o) {
  std::vector<FaceEdgeLine> out;
  if (!o.boundaries && !o.creases) return out;
  Box3 box;
  for (const Face& f : faces) box.add(f.surface->bounds());
  const double size = std::max(box.diagonal(), 1e-300);

  // 1. The edges, sampled.
  std::vector<Edge> edges;
  std::map<std::pair<int, int>, int> byKey;
  for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi) {
    const Face& f = faces[fi];
    const ParametricSurface& s = *f.surface;
    auto add = [&](Edge e, const NurbsCurve2& c) {
      e.face = fi;
      e.uv = samplePolyline(c, s, o.chordTol);
      for (const Vec2& q : e.uv) e.p.push_back(s.point(q.x(), q.y()));
      if (polylineLength(e.p) <= 1e-9 * size) return;  // collapses to a point
      byKey[{fi, e.index}] = static_cast<int>(edges.size());
      edges.push_back(std::move(e));
    };
    if (f.trim && !f.trim->empty()) {
      for (int k = 0; k < f.trim->curveCount(); ++k) {
        const TrimCurve& tc = f.trim->curveAt(k);
        if (tc.seam || tc.degenerate || tc.curve.empty()) continue;
        Edge e;
        e.index = k;
        e.declared = tc.neighborFace >= 0;
        e.nbFace = tc.neighborFace;
        e.nbIndex = tc.neighborCurve;
        add(std::move(e), tc.curve);
      }
    } else {
      const Domain d = s.domain();
      const Vec2 c00(d.u0, d.v0), c10(d.u1, d.v0), c11(d.u1, d.v1), c01(d.u0, d.v1);
      const Vec2 ends[4][2] = {{c00, c10}, {c10, c11}, {c11, c01}, {c01, c00}};
      for (int side = 0; side < 4; ++side) {
        const bool alongU = side % 2 == 0;  // v constant
        if ((alongU && s.periodicV()) || (!alongU && s.periodicU())) continue;
        Edge e;
        e.index = side;
        add(std::move(e), lineSegment2(ends[side][0], ends[side][1]));
      }
    }
  }
  // Declared neighbours that were dropped (degenerate, collapsed): fall back
  // to the geometric search.
  for (Edge& e : edges)
    if (e.declared && !byKey.count({e.nbFace, e.nbIndex})) e.declared = false;

  double trimTol = 0.0;
  for (const Face& f : faces)
    if (f.trim) trimTol = std::max(trimTol, f.trim->tolerance());
  const double tol = 2.0 * o.chordTol + 1e-6 * size + trimTol;
  const SegmentGrid grid(edges, std::max(16.0 * tol, size / 256.0), tol);
  const double cosCrease = std::cos(o.creaseAngleDegrees * M_PI / 180.0);

  // 2. Per segment (between consecutive samples, judged at its midpoint, so
  // that corners where edges merely touch do not count): what is across,
  // and which kind of line the segment belongs to.
  for (int ei = 0; ei < static_cast<int>(edges.size()); ++ei) {
    const Edge& e = edges[ei];
    const Face& f = faces[e.face];
    const std::size_t segs = e.p.size() - 1;
    std::vector<Across> across(segs);
    for (std::size_t i = 0; i < segs; ++i) {
      const Vec3 q = 0.5 * (e.p[i] + e.p[i + 1]);
      double best = tol * tol;
      auto consider = [&](int other, int s) {
        const Edge& x = edges[other];
        const auto [t, d2] = closestOnSegment(x.p[s], x.p[s + 1], q);
        if (!(d2 <= best)) return;
        best = d2;
        across[i].edge = other;
        across[i].uv = (1.0 - t) * x.uv[s] + t * x.uv[s + 1];
      };
      if (e.declared) {
        const int other = byKey.at({e.nbFace, e.nbIndex});
        best = 1e300;  // declared: the nearest point, however far
        for (int s = 0; s + 1 < static_cast<int>(edges[other].p.size()); ++s) consider(other, s);
      } else if (const auto* cands = grid.at(q)) {
        const Vec3 t = (e.p[i + 1] - e.p[i]).normalized();
        for (auto [other, s] : *cands) {
          if (other == ei) continue;
          const Vec3 ts = (edges[other].p[s + 1] - edges[other].p[s]).normalized();
          if (std::abs(ts.dot(t)) < 0.9) continue;  // crosses, does not run along
          consider(other, s);
        }
      }
    }
    enum Kind { None, Boundary, Crease };
    std::vector<Kind> kind(segs, None);
    for (std::size_t i = 0; i < segs; ++i) {
      if (across[i].edge < 0) {
        kind[i] = o.boundaries ? Boundary : None;
        continue;
      }
      const Edge& x = edges[across[i].edge];
      if (!o.creases || std::pair(x.face, x.index) < std::pair(e.face, e.index)) continue;  // the other side reports it
      const Vec2 mid = 0.5 * (e.uv[i] + e.uv[i + 1]);
      const Vec3 n1 = f.outward(f.surface->evaluate(mid.x(), mid.y()).f.n);
      const Face& g = faces[x.face];
      const Vec2 uv = g.surface->domain().clamp(across[i].uv);
      const Vec3 n2 = g.outward(g.surface->evaluate(uv.x(), uv.y()).f.n);
      if (n1.dot(n2) < cosCrease) kind[i] = Crease;
    }
    auto vertex = [&](std::size_t i) {
      StrokeVertex v;
      v.p = e.p[i];
      v.n = f.outward(f.surface->evaluate(e.uv[i].x(), e.uv[i].y()).f.n);
      v.uv = e.uv[i];
      return v;
    };
    // Runs of segments of one kind become polylines.
    for (std::size_t i = 0; i < segs;) {
      std::size_t j = i;
      while (j + 1 < segs && kind[j + 1] == kind[i]) ++j;
      if (kind[i] != None) {
        FaceEdgeLine line;
        line.kind = kind[i] == Boundary ? StrokeKind::Boundary : StrokeKind::Crease;
        line.face = e.face;
        for (std::size_t k = i; k <= j + 1; ++k) line.points.push_back(vertex(k));
        out.push_back(std::move(line));
      }
      i = j + 1;
    }
  }
  return out;
}

namespace {

std::vector<std::vector<StrokeVertex>> chainedEdges(const MeshData& m, const std::vector<std::pair<int, int>>& segs,
                                                    std::span<const float> imp) {
  std::vector<std::vector<StrokeVertex>> out;
  for (const Chain& c : chainSegments(m.mesh->vertexCount(), segs)) {
    std::vector<StrokeVertex> line;
    for (int v : c) line.push_back(meshCornerVertex(m, v, imp));
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace

std::vector<std::vector<StrokeVertex>> meshBoundaries(const MeshData& m, std::span<const float> imp) {
  const MeshTopology& topo = *m.topology;
  std::vector<std::pair<int, int>> segs;
  for (int e = 0; e < topo.edgeCount(); ++e)
    if (topo.isBoundary(e)) segs.emplace_back(topo.edges[e][0], topo.edges[e][1]);
  return chainedEdges(m, segs, imp);
}

std::vector<std::vector<StrokeVertex>> meshCreases(const MeshData& m, double angleDegrees, std::span<const float> imp) {
  const MeshTopology& topo = *m.topology;
  const double cosLimit = std::cos(angleDegrees * M_PI / 180.0);
  std::vector<std::pair<int, int>> segs;
  for (int e = 0; e < topo.edgeCount(); ++e) {
    const auto faces = topo.facesOf(e);
    bool crease = topo.isNonManifold(e);
    if (faces.size() == 2) {
      const Vec3 &a = m.faces.normals[faces[0]], &b = m.faces.normals[faces[1]];
      crease = a.squaredNorm() > 0.0 && b.squaredNorm() > 0.0 && a.dot(b) < cosLimit;
    }
    if (crease) segs.emplace_back(topo.edges[e][0], topo.edges[e][1]);
  }
  return chainedEdges(m, segs, imp);
}

}  // namespace silimp
