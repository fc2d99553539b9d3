#include "strokes/seam_crossing.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {

std::optional<SeamEntry> acrossSeam(const PreparedScene& scene, const SurfacePart& from, const Vec2& uv,
                                    double creaseAngleDegrees) {
  const auto edges = scene.edges(from.object);
  const Vec3 p = from.face->surface->point(uv.x(), uv.y());
  double best = scene.seamReach() * scene.seamReach();
  const FaceEdge* other = nullptr;
  for (const auto& [e, i] : from.seams.at(p)) {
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
  const SurfacePart& to = scene.surface(scene.surfacePart(from.object, other->face));
  const Vec3 n1 = from.face->outward(from.face->surface->evaluate(uv.x(), uv.y()).f.n);
  const Vec2 q = to.face->surface->domain().clamp(uvOther);
  const Vec3 n2 = to.face->outward(to.face->surface->evaluate(q.x(), q.y()).f.n);
  if (n1.dot(n2) < std::cos(creaseAngleDegrees * M_PI / 180.0)) return std::nullopt;
  return SeamEntry{to.id, q};
}

}  // namespace silimp
