#include "strokes/seam_crossing.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {
namespace {

// Closest point of segment [a, b] to q: parameter and squared distance.
std::pair<double, double> closest(const Vec3& a, const Vec3& b, const Vec3& q) {
  const Vec3 ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return {t, (a + t * ab - q).squaredNorm()};
}

}  // namespace

SeamIndex::SeamIndex(const PreparedScene& scene) : scene_(scene), edgesOfPart_(scene.partCount()) {
  double trimTol = 0.0;
  for (const SurfacePart& p : scene.surfaces()) {
    if (p.face->trim) trimTol = std::max(trimTol, p.face->trim->tolerance());
    const auto edges = scene.edges(p.object);
    for (int e = 0; e < static_cast<int>(edges.size()); ++e)
      if (edges[e].face == p.faceIndex && edges[e].kind != FaceEdgeKind::Kink) edgesOfPart_[p.id.index].push_back(e);
  }
  // A boundary point found by the tracer lies within the edges' sampling
  // (chord) tolerance of their polylines, and the trims' of the curves.
  tolerance_ = 4.0 * scene.lineTolerance() + trimTol;
}

std::optional<SeamEntry> SeamIndex::across(const SurfacePart& from, const Vec2& uv, double creaseAngleDegrees) const {
  const auto edges = scene_.edges(from.object);
  const Vec3 p = from.face->surface->point(uv.x(), uv.y());
  double best = tolerance_ * tolerance_;
  const FaceEdge* other = nullptr;
  for (const int e : edgesOfPart_[from.id.index]) {
    const FaceEdge& edge = edges[e];
    for (std::size_t i = 0; i + 1 < edge.p.size(); ++i) {
      if (!edge.across[i]) continue;
      const double d2 = closest(edge.p[i], edge.p[i + 1], p).second;
      if (d2 <= best) {
        best = d2;
        other = &edges[edge.across[i]->edge];
      }
    }
  }
  if (!other || other->kind == FaceEdgeKind::Kink) return std::nullopt;
  // The nearest point of the neighbour's edge.
  double bestOther = HUGE_VAL;
  Vec2 uvOther = Vec2::Zero();
  for (std::size_t i = 0; i + 1 < other->p.size(); ++i) {
    const auto [t, d2] = closest(other->p[i], other->p[i + 1], p);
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
