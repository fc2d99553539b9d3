#include "strokes/seam_crossing.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {

SeamIndex::SeamIndex(const PreparedScene& scene) : scene_(scene), piecesOfPart_(scene.partCount()) {
  double trimTol = 0.0;
  for (const SurfacePart& p : scene.surfaces())
    if (p.face->trim) trimTol = std::max(trimTol, p.face->trim->tolerance());
  // A boundary point found by the tracer lies within the edges' sampling
  // (chord) tolerance of their polylines, and the trims' of the curves.
  tolerance_ = 4.0 * scene.lineTolerance() + trimTol;
  for (const SurfacePart& p : scene.surfaces()) {
    const auto edges = scene.edges(p.object);
    Box3 box;
    double length = 0.0;
    std::size_t pieces = 0;
    for (const FaceEdge& edge : edges)
      if (edge.face == p.faceIndex)
        for (std::size_t i = 0; i < edge.p.size(); ++i) {
          box.add(edge.p[i]);
          if (i == 0) continue;
          length += (edge.p[i] - edge.p[i - 1]).norm();
          ++pieces;
        }
    // A trim of millions of points costs a lookup per query, not a walk.
    const double mean = length / double(std::max<std::size_t>(pieces, 1));
    SegmentGrid& grid = piecesOfPart_[p.id.index];
    grid = SegmentGrid(SegmentGrid::cellFor(box.diagonal(), tolerance_, mean, pieces), tolerance_);
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
      const FaceEdge& edge = edges[e];
      if (edge.face != p.faceIndex || edge.kind == FaceEdgeKind::Kink) continue;
      for (std::size_t i = 0; i + 1 < edge.p.size(); ++i)
        if (edge.across[i]) grid.add(e, static_cast<int>(i), edge.p[i], edge.p[i + 1]);
    }
    grid.index();
  }
}

std::optional<SeamEntry> SeamIndex::across(const SurfacePart& from, const Vec2& uv, double creaseAngleDegrees) const {
  const auto edges = scene_.edges(from.object);
  const Vec3 p = from.face->surface->point(uv.x(), uv.y());
  double best = tolerance_ * tolerance_;
  const FaceEdge* other = nullptr;
  for (const auto& [e, i] : piecesOfPart_[from.id.index].at(p)) {
    const FaceEdge& edge = edges[e];
    const double d2 = closestOnSegment(edge.p[i], edge.p[i + 1], p).second;
    if (d2 <= best) {
      best = d2;
      other = &edges[edge.across[i]->edge];
    }
  }
  if (!other || other->kind == FaceEdgeKind::Kink) return std::nullopt;
  // The nearest point of the neighbour's edge.
  double bestOther = HUGE_VAL;
  Vec2 uvOther = Vec2::Zero();
  for (std::size_t i = 0; i + 1 < other->p.size(); ++i) {
    const auto [t, d2] = closestOnSegment(other->p[i], other->p[i + 1], p);
    if (d2 < bestOther) {
      bestOther = d2;
      uvOther = (1.0 - t) * other->uv[i] + t * other->uv[i + 1];
    }
  }
  const SurfacePart& to = scene_.surface(scene_.surfacePart(from.object, other->face));
  const Vec3 n1 = from.face->outward(from.face->surface->evaluate(uv.x(), uv.y()).f.n);
  const Vec2 q = to.face->surface->domain().clamp(uvOther);
  const Vec3 n2 = to.face->outward(to.face->surface->evaluate(q.x(), q.y()).f.n);
  if (n1.dot(n2) < std::cos(creaseAngleDegrees * M_PI / 180.0)) return std::nullopt;
  return SeamEntry{to.id, q};
}

}  // namespace silimp
