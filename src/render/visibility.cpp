#include "render/visibility.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "strokes/fields.hpp"
#include "strokes/mesh_vertex.hpp"

namespace silimp {
namespace {

struct Probe {
  const DepthBuffer& buf;
  double z;         // the point's depth
  double pix;       // world size of a buffer pixel at that depth
  double tolZ;      // depth difference always accepted (rounding)
  double tolPerp;   // distance from a buffer surface within which the point lies on it, beyond its tessellation's
  int part;         // the point's part (PartId index)
  int facing;       // +1 the point faces the viewer, -1 away, 0 either (silhouettes)
  double ownReach;  // depth gap up to which the point's own mesh does not hide it
  const TriMesh* mesh = nullptr;  // a mesh point's mesh and triangle
  int triangle = -1;

  // Another sheet of the point's own surface: a primitive of its part, facing
  // the other way, that is not a triangle next to the mesh triangle the point
  // lies on (those meet it at the point's own fold, within a pixel).
  // Another sheet of the point's own surface: a primitive of its part, facing
  // the other way, that is not a triangle next to the mesh triangle the point
  // lies on (those meet it at the point's own edges, where facing flips).
  bool otherSheet(int prim) const {
    if (facing == 0 || buf.partOf(prim) != part || (buf.frontFacing(prim) ? 1 : -1) == facing) return false;
    if (!mesh) return true;
    const Eigen::Vector3i &a = mesh->triangles[buf.sourceTriangle(prim)], &b = mesh->triangles[triangle];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (a[i] == b[j]) return false;
    return true;
  }

  // True when the buffer at buffer coordinates (bx, by) holds a surface
  // nearer than the point, which the point does not lie on: the pixel's
  // primitive (its plane, at the exact position; if the primitive does not
  // cover that position, only when the plane is not steep), or a primitive
  // of a neighbouring pixel that covers the exact position (sub-pixel
  // accuracy at outlines).
  bool occluded(double bx, double by) const {
    const int x = static_cast<int>(std::floor(bx)), y = static_cast<int>(std::floor(by));
    if (!buf.inside(x, y)) return false;
    const int centre = buf.primitive(x, y);
    // A steep primitive's plane is no guide to depth beyond its edges (its
    // facing still is).
    if (centre >= 0 &&
        occludedBy(centre, bx, by, buf.depth(x, y), buf.covers(centre, bx, by) || buf.depthSlope(centre) < 4.0 * pix))
      return true;
    // The neighbours' other primitives gathered first (in scan order): most
    // often every neighbour shows the centre's primitive or nothing.
    int around[9], n = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (buf.inside(x + dx, y + dy)) {
          const int prim = buf.primitive(x + dx, y + dy);
          if (prim >= 0 && prim != centre) around[n++] = prim;
        }
    int seen[9], nseen = 0;
    for (int k = 0; k < n; ++k) {
      const int prim = around[k];
      if (std::find(seen, seen + nseen, prim) != seen + nseen) continue;
      seen[nseen++] = prim;
      if (buf.covers(prim, bx, by) && occludedBy(prim, bx, by, -HUGE_VAL, true)) return true;
    }
    return false;
  }

  // The primitive of the pixel at (bx, by) covers that very position and
  // lies nearer than the point by more than `margin` buffer pixels beyond
  // the tolerances: a surface well in front, not the faces the point lies on.
  bool farBehind(double bx, double by, double margin) const {
    const int x = static_cast<int>(std::floor(bx)), y = static_cast<int>(std::floor(by));
    if (!buf.inside(x, y)) return false;
    const int prim = buf.primitive(x, y);
    if (prim < 0 || !buf.covers(prim, bx, by)) return false;
    const double dz = z - std::max<double>(buf.depth(x, y), buf.planeDepth(prim, bx, by));
    const double slope = buf.depthSlope(prim) / pix;
    return dz / std::sqrt(1.0 + slope * slope) > margin * pix + tolPerp + 1.5 * buf.partTolerance(buf.partOf(prim));
  }

  // The pixel at (bx, by) shows the point's own surface facing the other
  // way, nearer than the point.
  bool foldInFront(double bx, double by) const {
    const int x = static_cast<int>(std::floor(bx)), y = static_cast<int>(std::floor(by));
    if (!buf.inside(x, y)) return false;
    const int prim = buf.primitive(x, y);
    if (prim < 0) return false;
    return otherSheet(prim) && buf.planeDepth(prim, bx, by) < z - tolZ;
  }

  // Whether primitive `prim` hides the point at (bx, by); `pixelDepth` is
  // the buffer's depth at the pixel centre when prim is that pixel's. If
  // its plane's depth is not `reliable` there, only a fold of the own
  // surface counts.
  bool occludedBy(int prim, double bx, double by, double pixelDepth, bool reliable) const {
    const double zb = std::max(pixelDepth, buf.planeDepth(prim, bx, by));
    const double dz = z - zb;
    if (!(dz > tolZ)) return false;
    // The own surface, the other sheet of a fold: whatever the distance.
    const int primPart = buf.partOf(prim);
    if (dz < ownReach && primPart == part) return false;
    if (otherSheet(prim)) return true;
    if (!reliable) return false;
    // Distance from the point to the primitive's plane: the depth gap times
    // the cosine of the plane's tilt. A point of the buffer's own surface
    // lies within the tessellation tolerance of it even where the surface
    // is grazing (and the depth gap large); a point behind a grazing sheet
    // is a few times its distance on screen from the outline away.
    const double slope = buf.depthSlope(prim) / pix;
    return dz / std::sqrt(1.0 + slope * slope) > tolPerp + 1.5 * buf.partTolerance(primPart);
  }
};

// Position and unit normal a fraction t in (0, 1) from a to b.
void blend(const StrokeVertex& a, const StrokeVertex& b, double t, Vec3& p, Vec3& n) {
  p = a.p + t * (b.p - a.p);
  const Vec3 nn = a.n + t * (b.n - a.n);
  n = nn.norm() > 1e-12 ? Vec3(nn.normalized()) : a.n;
}

}  // namespace

bool sampleVisible(const DepthBuffer& buffer, const StrokeSample& sample) {
  const Vec3 &p = sample.p, &n = sample.n;
  const StrokeKind kind = sample.kind;
  const Camera& cam = buffer.camera();
  const ScreenPoint sp = cam.project(p);
  if (cam.projection() == Projection::Perspective && !(sp.depth >= cam.nearDepth())) return false;
  const double s = buffer.scale();
  const double bx = sp.x * s, by = sp.y * s;
  const int ix = static_cast<int>(std::floor(bx)), iy = static_cast<int>(std::floor(by));
  if (!buffer.inside(ix, iy)) return true;
  const double pix = cam.pixelSize(sp.depth) / s;  // world size of a buffer pixel here

  const double cosView = n.dot(cam.toViewer(p));
  // Smooth faces face as their normal does (their tessellation is off the
  // surface by up to its tolerance); mesh strokes lie on the very triangles
  // rasterised, so they face as their triangle does (their interpolated
  // normals need not match it).
  int facing = 0;
  const TriMesh* mesh = sample.meshTriangle >= 0 ? sample.mesh : nullptr;
  if (kind != StrokeKind::Silhouette && sample.partKind == PartKind::Surface) {
    facing = cosView > 0.0 ? 1 : -1;
  } else if (kind != StrokeKind::Silhouette && mesh) {
    const Eigen::Vector3i& t = mesh->triangles[sample.meshTriangle];
    const Vec3& a = mesh->positions[t[0]];
    facing = (mesh->positions[t[1]] - a).cross(mesh->positions[t[2]] - a).dot(cam.toViewer(p)) > 0.0 ? 1 : -1;
  }
  const Probe probe{buffer,     sp.depth,           pix,    0.02 * pix + 1e-6 * std::abs(sp.depth),
                    0.05 * pix, sample.part.index,  facing, sample.ownReach,
                    mesh,       sample.meshTriangle};
  // The image of the normal: outward across the outline at a fold.
  Vec2 out = Vec2::Zero();
  if (kind == StrokeKind::Silhouette || (facing < 0 && std::abs(cosView) < 0.3)) {
    const ScreenPoint q = cam.project(p + n * (pix * 4.0));
    out = Vec2((q.x - sp.x) * s, (q.y - sp.y) * s);
    const double len = out.norm();
    out = len > 1e-9 ? Vec2(out / len) : Vec2(Vec2::Zero());
  }
  if (!probe.occluded(bx, by)) {
    // A back-facing point near a fold of its own surface is behind that
    // fold's front sheet, which lies just inward on screen; within the
    // tessellation's error of the outline the point's own pixel may miss it.
    if (facing < 0 && out.squaredNorm() > 0.0)
      for (double k : {1.0, 2.0})
        if (probe.foldInFront(bx - k * out.x(), by - k * out.y())) return false;
    return true;
  }

  if (kind == StrokeKind::Silhouette) {
    // Outward across the outline.
    if (out.squaredNorm() > 0.0)
      for (double k : {0.75, 1.5})
        if (!probe.occluded(bx + k * out.x(), by + k * out.y())) return true;
  } else if (kind == StrokeKind::Boundary || kind == StrokeKind::Crease) {
    // An edge lies on its faces' outlines, so a pixel beside it may show it
    // where its own pixel shows one of those faces; not where a surface
    // well in front covers it (an edge just inside the outline of another
    // face, seen at a grazing angle, would come through in pieces).
    if (probe.farBehind(bx, by, 3.0)) return false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx || dy) && !probe.occluded(bx + dx, by + dy)) return true;
  }
  return false;
}

StrokeSample segmentSample(const StrokeVertex& a, const StrokeVertex& b, double t, StrokeKind kind, PartId part,
                           PartKind partKind, const MeshReach* reach) {
  StrokeSample s{Vec3::Zero(), Vec3::UnitZ(), kind, part, partKind, 0.0};
  if (reach) s.ownReach = std::max(reach->of(a.mesh.triangle), reach->of(b.mesh.triangle));
  if (t <= 0.0) {
    s.p = a.p;
    s.n = a.n;
  } else if (t >= 1.0) {
    s.p = b.p;
    s.n = b.n;
  } else {
    blend(a, b, t, s.p, s.n);
  }
  return s;
}

namespace {

// A position along a stroke: vertex index plus fraction of the next segment.
struct StrokeParam {
  int i = 0;
  double t = 0.0;
  double g() const { return i + t; }
};

StrokeParam paramAt(double g, int last) {
  int i = std::clamp(static_cast<int>(std::floor(g)), 0, std::max(0, last - 1));
  return {i, std::clamp(g - i, 0.0, 1.0)};
}

class Splitter {
 public:
  Splitter(const Stroke& stroke, int index, const PreparedScene& scene, const DepthBuffer& buf,
           const VisibilityOptions& o, const MeshReach* reach)
      : st_(stroke), index_(index), kind_(scene.kind(stroke.part)), buf_(buf), o_(o), reach_(reach) {
    if (kind_ == PartKind::Surface) {
      face_ = scene.surface(stroke.part).face;
      const ParametricSurface& surf = *face_->surface;
      surface_ = &surf;
      const Domain d = surf.domain();
      wrapU_ = surf.periodicU() ? d.width() : 0.0;
      wrapV_ = surf.periodicV() ? d.height() : 0.0;
      u0_ = d.u0;
      v0_ = d.v0;
    } else {
      mesh_ = &scene.mesh(stroke.part).data;
    }
    const auto& P = st_.points;
    arc_.assign(P.size(), 0.0);
    for (std::size_t k = 1; k < P.size(); ++k) arc_[k] = arc_[k - 1] + (P[k].p - P[k - 1].p).norm();
    total_ = arc_.empty() ? 0.0 : arc_.back();
  }

  void run(std::vector<StrokePiece>& out) {
    const auto& P = st_.points;
    const int n = static_cast<int>(P.size());
    if (n == 0) return;
    const Camera& cam = buf_.camera();
    const double s = buf_.scale();
    // Samples along the stroke, spaced on screen.
    std::vector<double> gs;
    std::vector<ScreenPoint> sp(n);
    for (int k = 0; k < n; ++k) sp[k] = cam.project(P[k].p);
    gs.push_back(0.0);
    for (int k = 0; k + 1 < n; ++k) {
      double len = std::hypot(sp[k + 1].x - sp[k].x, sp[k + 1].y - sp[k].y) * s;
      if (!std::isfinite(len)) len = 0.0;
      const int sub = std::clamp(static_cast<int>(std::ceil(len / o_.spacing)), 1, 1 << 16);
      for (int q = 1; q <= sub; ++q) gs.push_back(k + double(q) / sub);
    }
    std::vector<char> vis(gs.size());
    for (std::size_t k = 0; k < gs.size(); ++k) vis[k] = test(gs[k]);
    smooth(vis);
    // Runs of equal state; each change located by bisection between samples.
    std::size_t a = 0;
    double gStart = 0.0;
    while (a < gs.size()) {
      std::size_t b = a;
      while (b + 1 < gs.size() && vis[b + 1] == vis[a]) ++b;
      double gEnd = gs[b];
      if (b + 1 < gs.size()) {
        double lo = gs[b], hi = gs[b + 1];
        for (int r = 0; r < o_.refineSteps; ++r) {
          const double mid = 0.5 * (lo + hi);
          (test(mid) == vis[a] ? lo : hi) = mid;
        }
        gEnd = 0.5 * (lo + hi);
      }
      if (vis[a] || o_.keepHidden) emit(gStart, gEnd, vis[a] != 0, out);
      gStart = gEnd;
      a = b + 1;
    }
  }

 private:
  // The visibility test needs only the position and normal: at()'s
  // (u,v), importance and tone are not interpolated for each sample.
  bool test(double g) const {
    const auto& P = st_.points;
    const int last = static_cast<int>(P.size()) - 1;
    const StrokeParam q = paramAt(g, std::max(last, 1));
    StrokeSample s = last <= 0 ? segmentSample(P[0], P[0], 0.0, st_.kind, st_.part, kind_, reach_)
                               : segmentSample(P[q.i], P[q.i + 1], q.t, st_.kind, st_.part, kind_, reach_);
    if (mesh_) {
      s.mesh = mesh_->mesh;
      s.meshTriangle = (last <= 0 || q.t < 0.5 ? P[q.i] : P[q.i + 1]).mesh.triangle;
    }
    return sampleVisible(buf_, s);
  }

  // Interior runs shorter than minRunSamples take their neighbours' state.
  void smooth(std::vector<char>& vis) const {
    const std::size_t n = vis.size();
    std::size_t a = 0;
    std::vector<std::pair<std::size_t, std::size_t>> flips;
    while (a < n) {
      std::size_t b = a;
      while (b + 1 < n && vis[b + 1] == vis[a]) ++b;
      if (a > 0 && b + 1 < n && static_cast<int>(b - a + 1) < o_.minRunSamples) flips.emplace_back(a, b);
      a = b + 1;
    }
    for (auto [lo, hi] : flips)
      for (std::size_t k = lo; k <= hi; ++k) vis[k] = !vis[k];
  }

  static double unwrap(double a, double b, double period) {
    if (period > 0.0 && std::abs(b - a) > 0.5 * period) return b + (b < a ? period : -period);
    return b;
  }
  // Back into [lo, lo + period) after interpolating across a seam.
  static double rewrap(double x, double lo, double period) {
    if (!(period > 0.0)) return x;
    if (x >= lo + period) return x - period;
    if (x < lo) return x + period;
    return x;
  }

  StrokeVertex at(double g) const {
    const auto& P = st_.points;
    const int last = static_cast<int>(P.size()) - 1;
    if (last <= 0) return P[0];
    const StrokeParam q = paramAt(g, last);
    const StrokeVertex &a = P[q.i], &b = P[q.i + 1];
    if (q.t <= 0.0) return a;
    if (q.t >= 1.0) return b;
    StrokeVertex v = a;
    const double t = q.t;
    blend(a, b, t, v.p, v.n);
    if (kind_ == PartKind::Mesh) {
      v.mesh = meshPointAt(*mesh_, v.p, a.mesh.triangle, b.mesh.triangle);
    } else {
      const double bu = unwrap(a.uv.x(), b.uv.x(), wrapU_), bv = unwrap(a.uv.y(), b.uv.y(), wrapV_);
      v.uv = Vec2(rewrap(a.uv.x() + t * (bu - a.uv.x()), u0_, wrapU_),
                  rewrap(a.uv.y() + t * (bv - a.uv.y()), v0_, wrapV_));
    }
    v.importance = static_cast<float>(a.importance + t * (b.importance - a.importance));
    v.tone = static_cast<float>(a.tone + t * (b.tone - a.tone));
    return v;
  }

  // Position along the stroke's whole line (its share of it when the line
  // runs on across parts).
  double arcAt(double g) const {
    const int last = static_cast<int>(arc_.size()) - 1;
    if (last <= 0 || !(total_ > 0.0)) return st_.arcBegin;
    const StrokeParam q = paramAt(g, last);
    const double own = (arc_[q.i] + q.t * (arc_[q.i + 1] - arc_[q.i])) / total_;
    return st_.arcBegin + own * (st_.arcEnd - st_.arcBegin);
  }

  void emit(double g0, double g1, bool visible, std::vector<StrokePiece>& out) const {
    StrokePiece piece;
    piece.stroke = index_;
    piece.visible = visible;
    auto push = [&](double g) {
      StrokeVertex v = at(g);
      // A cut between two vertices: the point on the surface at the
      // interpolated (u,v), not on the chord, so that p = S(uv) holds for
      // every output point (lines JSON); put back on the stroke's equation
      // where it has one (silhouettes, isoclines).
      if (surface_ && g != std::floor(g)) {
        if (st_.level) {
          Vec2 uv = v.uv;
          if (pullOntoLevel(*surface_, surface_->domain(), *st_.level, uv)) v.uv = uv;
          v.n = face_->outward(surface_->evaluate(v.uv.x(), v.uv.y()).f.n);
        }
        v.p = surface_->point(v.uv.x(), v.uv.y());
      }
      if (!piece.points.empty() && (piece.points.back().p - v.p).squaredNorm() <= 1e-24 * (1.0 + v.p.squaredNorm()))
        return;
      piece.points.push_back(v);
      piece.arc.push_back(arcAt(g));
    };
    push(g0);
    for (int k = static_cast<int>(std::floor(g0)) + 1; k < g1; ++k) push(k);
    push(g1);
    if (piece.points.size() < 2) return;
    piece.screen.reserve(piece.points.size());
    for (const StrokeVertex& v : piece.points) piece.screen.push_back(buf_.camera().project(v.p));
    out.push_back(std::move(piece));
  }

  const Stroke& st_;
  int index_;
  PartKind kind_;
  const DepthBuffer& buf_;
  const VisibilityOptions& o_;
  const MeshReach* reach_;                      // mesh silhouettes: their mesh's reach
  const Face* face_ = nullptr;                  // surface strokes: their face
  const ParametricSurface* surface_ = nullptr;  // and its surface
  const MeshData* mesh_ = nullptr;              // mesh strokes: their mesh
  double wrapU_ = 0.0, wrapV_ = 0.0, u0_ = 0.0, v0_ = 0.0;
  std::vector<double> arc_;
  double total_ = 0.0;
};

// A silhouette on a mesh part whose points name their triangles: its reach.
const MeshReach* meshSilhouetteReach(const Stroke& s, const PreparedScene& scene) {
  if (s.kind != StrokeKind::Silhouette || scene.kind(s.part) != PartKind::Mesh || s.points.empty() ||
      s.points.front().mesh.triangle < 0)
    return nullptr;
  return &scene.mesh(s.part).reach;
}

}  // namespace

std::vector<StrokePiece> splitByVisibility(const std::vector<Stroke>& strokes, const PreparedScene& scene,
                                           const DepthBuffer& buffer, const VisibilityOptions& options) {
  std::vector<std::vector<StrokePiece>> per(strokes.size());
  parallelFor(strokes.size(), 16, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if (strokes[i].points.size() < 2) continue;
      Splitter(strokes[i], static_cast<int>(i), scene, buffer, options, meshSilhouetteReach(strokes[i], scene))
          .run(per[i]);
    }
  });
  std::vector<StrokePiece> out;
  std::size_t total = 0;
  for (const auto& v : per) total += v.size();
  out.reserve(total);
  for (auto& v : per)
    for (auto& p : v) out.push_back(std::move(p));
  return out;
}

}  // namespace silimp
