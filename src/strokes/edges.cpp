#include "strokes/edges.hpp"

#include <cmath>
#include <tuple>

#include "strokes/chain.hpp"

namespace silimp {

std::vector<FaceEdgeLine> surfaceEdgeLines(std::span<const Face> faces, std::span<const FaceEdge> edges,
                                           const EdgeOptions& o) {
  std::vector<FaceEdgeLine> out;
  if (!o.boundaries && !o.creases) return out;
  const double cosCrease = std::cos(o.creaseAngleDegrees * M_PI / 180.0);
  for (const FaceEdge& e : edges) {
    const Face& f = faces[e.face];
    const std::size_t segs = e.across.size();
    enum Kind { None, Boundary, Crease };
    std::vector<Kind> kind(segs, None);
    for (std::size_t i = 0; i < segs; ++i) {
      if (!e.across[i]) {
        kind[i] = o.boundaries ? Boundary : None;
        continue;
      }
      const FaceEdge& x = edges[e.across[i]->edge];
      if (!o.creases || std::tuple(x.face, int(x.kind), x.index) < std::tuple(e.face, int(e.kind), e.index))
        continue;  // the other side reports it
      const Vec2 mid = 0.5 * (e.uv[i] + e.uv[i + 1]);
      const Face& g = faces[x.face];
      // A kink's two sides: its own face just before and just after the line.
      const Domain gd = g.surface->domain();
      const Vec2 a = f.surface->domain().clamp(mid - e.kinkStep), b = gd.clamp(e.across[i]->uv + e.kinkStep);
      const Vec3 n1 = f.outward(f.surface->evaluate(a.x(), a.y()).f.n);
      const Vec3 n2 = g.outward(g.surface->evaluate(b.x(), b.y()).f.n);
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

std::vector<FaceEdgeLine> surfaceEdgeLines(std::span<const Face> faces, const EdgeOptions& options) {
  if (!options.boundaries && !options.creases) return {};
  return surfaceEdgeLines(faces, faceEdges(faces, options.chordTol), options);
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
      const Vec3 &a = m.faces->normals[faces[0]], &b = m.faces->normals[faces[1]];
      crease = a.squaredNorm() > 0.0 && b.squaredNorm() > 0.0 && a.dot(b) < cosLimit;
    }
    if (crease) segs.emplace_back(topo.edges[e][0], topo.edges[e][1]);
  }
  return chainedEdges(m, segs, imp);
}

}  // namespace silimp
