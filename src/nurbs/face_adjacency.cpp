#include "nurbs/face_adjacency.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "nurbs/construct.hpp"
#include "nurbs/segment_grid.hpp"

namespace silimp {
namespace {

struct SampledEdge {
  FaceEdge edge;
  bool declared = false;  // the trim names its neighbour
  int nbFace = -1, nbIndex = -1;
  bool kink = false;  // across itself; not a neighbour of anything else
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

// Whether piece ab merely goes on from piece cd (the next side of a finely
// sampled loop, the curve after this one): cd's midpoint q lies beyond ab's
// end, and that end touches cd. A piece across cd runs beside it, so q lies
// over it; without this, the short sides of a loop of a million points were
// all "across" each other and the loop drew no boundary.
bool continues(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& q, double tol) {
  const Vec3 ab = b - a;
  const double u = (q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300);
  if (u >= 0.0 && u <= 1.0) return false;
  const Vec3& end = u < 0.0 ? a : b;
  return std::min((end - c).squaredNorm(), (end - d).squaredNorm()) <= tol * tol;
}

// A face's kink lines, sampled, cut to its trim: one edge per inside run.
void addKinks(const Face& f, int fi, double chordTol, double size, std::vector<SampledEdge>& edges) {
  const ParametricSurface& s = *f.surface;
  const Domain d = s.domain();
  const std::vector<double> ku = s.kinksU(), kv = s.kinksV();
  for (std::size_t k = 0; k < ku.size() + kv.size(); ++k) {
    const bool alongV = k < ku.size();  // u = const
    const double t = alongV ? ku[k] : kv[k - ku.size()];
    const Vec2 a = alongV ? Vec2(t, d.v0) : Vec2(d.u0, t), b = alongV ? Vec2(t, d.v1) : Vec2(d.u1, t);
    const std::vector<Vec2> uv = samplePolyline(lineSegment2(a, b), s, chordTol);
    const double eps = 1e-9 * (alongV ? d.width() : d.height());
    // Runs of pieces whose midpoint is inside the trim.
    for (std::size_t i = 0; i + 1 < uv.size();) {
      std::size_t j = i;
      while (j + 1 < uv.size() && f.inside(0.5 * (uv[j].x() + uv[j + 1].x()), 0.5 * (uv[j].y() + uv[j + 1].y()))) ++j;
      if (j > i) {
        SampledEdge e;
        e.edge.face = fi;
        e.edge.kind = FaceEdgeKind::Kink;
        e.edge.index = static_cast<int>(k);
        e.edge.kinkStep = alongV ? Vec2(eps, 0.0) : Vec2(0.0, eps);
        e.edge.uv.assign(uv.begin() + static_cast<std::ptrdiff_t>(i), uv.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        for (const Vec2& q : e.edge.uv) e.edge.p.push_back(s.point(q.x(), q.y()));
        e.kink = true;
        if (polylineLength(e.edge.p) > 1e-9 * size) edges.push_back(std::move(e));
      }
      i = j + 1;
    }
  }
}

// The edges of every face, sampled; trim curves keyed by (face, index).
std::vector<SampledEdge> sampleEdges(std::span<const Face> faces, double chordTol, double size,
                                     std::map<std::pair<int, int>, int>& byKey) {
  std::vector<SampledEdge> edges;
  for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi) {
    const Face& f = faces[fi];
    const ParametricSurface& s = *f.surface;
    auto add = [&](SampledEdge e, const NurbsCurve2& c) {
      e.edge.face = fi;
      e.edge.uv = samplePolyline(c, s, chordTol);
      for (const Vec2& q : e.edge.uv) e.edge.p.push_back(s.point(q.x(), q.y()));
      if (polylineLength(e.edge.p) <= 1e-9 * size) return;  // collapses to a point
      if (e.edge.kind == FaceEdgeKind::TrimCurve) byKey[{fi, e.edge.index}] = static_cast<int>(edges.size());
      edges.push_back(std::move(e));
    };
    if (f.trim && !f.trim->empty()) {
      for (int k = 0; k < f.trim->curveCount(); ++k) {
        const TrimCurve& tc = f.trim->curveAt(k);
        if (tc.degenerate || tc.curve.empty()) continue;
        SampledEdge e;
        e.edge.kind = FaceEdgeKind::TrimCurve;
        e.edge.index = k;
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
        SampledEdge e;
        e.edge.kind = FaceEdgeKind::DomainSide;
        e.edge.index = side;
        add(std::move(e), lineSegment2(ends[side][0], ends[side][1]));
      }
    }
    addKinks(f, fi, chordTol, size, edges);
  }
  // Declared neighbours that were dropped (degenerate, collapsed): fall back
  // to the geometric search.
  for (SampledEdge& e : edges)
    if (e.declared && !byKey.count({e.nbFace, e.nbIndex})) e.declared = false;
  return edges;
}

}  // namespace

std::vector<FaceEdge> faceEdges(std::span<const Face> faces, double chordTol) {
  Box3 box;
  for (const Face& f : faces) box.add(f.surface->bounds());
  const double size = std::max(box.diagonal(), 1e-300);
  std::map<std::pair<int, int>, int> byKey;
  std::vector<SampledEdge> edges = sampleEdges(faces, chordTol, size, byKey);

  double trimTol = 0.0;
  for (const Face& f : faces)
    if (f.trim) trimTol = std::max(trimTol, f.trim->tolerance());
  const double tol = 2.0 * chordTol + 1e-6 * size + trimTol;
  // Pieces of the edges without declared neighbours.
  auto searched = [&](const SampledEdge& e) { return !e.declared && !e.kink; };
  std::vector<std::span<const Vec3>> lines;
  for (const SampledEdge& e : edges)
    if (searched(e)) lines.emplace_back(e.edge.p);
  SegmentGrid grid(SegmentGrid::cellFor(lines, tol), tol);
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    if (!searched(edges[e])) continue;
    const auto& p = edges[e].edge.p;
    for (int s = 0; s + 1 < static_cast<int>(p.size()); ++s) grid.add(e, s, p[s], p[s + 1]);
  }
  grid.index();

  for (int ei = 0; ei < static_cast<int>(edges.size()); ++ei) {
    SampledEdge& se = edges[ei];
    FaceEdge& e = se.edge;
    const std::size_t segs = e.p.size() - 1;
    e.across.assign(segs, std::nullopt);
    if (se.kink) {
      for (std::size_t i = 0; i < segs; ++i) e.across[i] = EdgeAcross{ei, 0.5 * (e.uv[i] + e.uv[i + 1])};
      continue;
    }
    for (std::size_t i = 0; i < segs; ++i) {
      const Vec3 q = 0.5 * (e.p[i] + e.p[i + 1]);
      double best = tol * tol;
      auto consider = [&](int other, int s) {
        const FaceEdge& x = edges[other].edge;
        const auto [t, d2] = closestOnSegment(x.p[s], x.p[s + 1], q);
        if (!(d2 <= best)) return;
        best = d2;
        e.across[i] = EdgeAcross{other, (1.0 - t) * x.uv[s] + t * x.uv[s + 1]};
      };
      if (se.declared) {
        const int other = byKey.at({se.nbFace, se.nbIndex});
        best = 1e300;  // declared: the nearest point, however far
        for (int s = 0; s + 1 < static_cast<int>(edges[other].edge.p.size()); ++s) consider(other, s);
      } else if (const auto cands = grid.at(q); !cands.empty()) {
        const Vec3 t = (e.p[i + 1] - e.p[i]).normalized();
        // A cell lists pieces by edge in order: this edge's own are one
        // run, skipped at once (a trim of a million points fills its cells).
        const auto own = std::equal_range(cands.begin(), cands.end(), SegmentGrid::Piece(ei, 0),
                                          [](const auto& a, const auto& b) { return a.first < b.first; });
        for (auto it = cands.begin(); it != cands.end(); ++it) {
          if (it == own.first) it = own.second;
          if (it == cands.end()) break;
          const auto [other, s] = *it;
          const Vec3 &a = edges[other].edge.p[s], &b = edges[other].edge.p[s + 1];
          const Vec3 ts = (b - a).normalized();
          if (std::abs(ts.dot(t)) < 0.9) continue;  // crosses, does not run along
          if (continues(a, b, e.p[i], e.p[i + 1], q, tol)) continue;
          consider(other, s);
        }
      }
    }
  }
  std::vector<FaceEdge> out;
  out.reserve(edges.size());
  for (SampledEdge& e : edges) out.push_back(std::move(e.edge));
  return out;
}

}  // namespace silimp
