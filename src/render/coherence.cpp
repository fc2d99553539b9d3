#include "render/coherence.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"

namespace silimp {
namespace {

constexpr int kTile = 8;  // pixels a side of the ray cast's screen bins

// Screen bins of a frame's opaque triangles, for rays cast along lines of
// sight (each such ray projects to one point of the picture).
class RayCaster {
 public:
  RayCaster(const SceneView& view, double diagonal) : view_(view), eps_(1e-7 * diagonal) {
    const Camera& c = view.camera;
    cols_ = (c.width() + kTile - 1) / kTile;
    rows_ = (c.height() + kTile - 1) / kTile;
    bins_.resize(static_cast<std::size_t>(cols_) * rows_);
    for (int p = 0; p < static_cast<int>(view.tessellation.parts.size()); ++p) {
      const TessellatedPart& part = view.tessellation.parts[p];
      if (part.transparent) continue;
      const std::span<const Vec3> pos = part.positions();
      const std::span<const Eigen::Vector3i> tri = part.triangles();
      for (int t = 0; t < static_cast<int>(tri.size()); ++t) {
        double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
        bool behind = false;
        for (int k = 0; k < 3; ++k) {
          const ScreenPoint s = c.project(pos[tri[t][k]]);
          behind |= !(s.depth > c.nearDepth()) || !std::isfinite(s.x) || !std::isfinite(s.y);
          x0 = std::min(x0, s.x), x1 = std::max(x1, s.x), y0 = std::min(y0, s.y), y1 = std::max(y1, s.y);
        }
        if (behind) continue;  // at or behind the eye: it hides nothing that is drawn
        const int c0 = std::max(0, static_cast<int>(std::floor(x0 / kTile)));
        const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor(x1 / kTile)));
        const int r0 = std::max(0, static_cast<int>(std::floor(y0 / kTile)));
        const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor(y1 / kTile)));
        for (int r = r0; r <= r1; ++r)
          for (int q = c0; q <= c1; ++q) bins_[static_cast<std::size_t>(r) * cols_ + q].push_back({p, t});
      }
    }
  }

  // Whether p (on the surface, within the tessellation's tolerance of it;
  // outward normal n) is seen: in the picture, and no opaque triangle
  // crosses its line of sight. A triangle that faces the viewer as p does,
  // within twice its chord tolerance of p (over the obliquity), is p's own
  // surface as tessellated; one facing the other way is another sheet (the
  // front of a fold that hides a back-facing point), except at grazing
  // angles, where facing says nothing.
  bool visible(const Vec3& p, const Vec3& n) const {
    const Camera& c = view_.camera;
    const ScreenPoint s = c.project(p);
    if (!(s.depth > c.nearDepth()) || !(s.x >= 0 && s.x < c.width() && s.y >= 0 && s.y < c.height())) return false;
    const Vec3 d = c.toViewer(p);
    const double cosView = n.dot(d);
    const int q = std::min(cols_ - 1, static_cast<int>(s.x / kTile)),
              r = std::min(rows_ - 1, static_cast<int>(s.y / kTile));
    for (const auto& [pi, t] : bins_[static_cast<std::size_t>(r) * cols_ + q]) {
      const TessellatedPart& part = view_.tessellation.parts[pi];
      const Eigen::Vector3i& tri = part.triangles()[t];
      const std::span<const Vec3> pos = part.positions();
      const Vec3 &a = pos[tri[0]], &b = pos[tri[1]], &e = pos[tri[2]];
      // Moller-Trumbore.
      const Vec3 e1 = b - a, e2 = e - a, h = d.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-300) continue;
      const double f = 1.0 / det;
      const Vec3 sv = p - a;
      const double u = f * sv.dot(h);
      if (u < 0.0 || u > 1.0) continue;
      const Vec3 qv = sv.cross(e1);
      const double v = f * d.dot(qv);
      if (v < 0.0 || u + v > 1.0) continue;
      const double dist = f * e2.dot(qv);
      if (!(dist > eps_)) continue;
      const Vec3 outward = e1.cross(e2) * (part.reversed ? -1.0 : 1.0);
      const bool sameFacing = (outward.dot(d) > 0.0) == (cosView > 0.0);
      const double slack = 2.0 * part.tolerance / std::max(std::abs(cosView), 0.05);
      if ((sameFacing || std::abs(cosView) < 0.05) && dist < slack) continue;
      if (part.crossesTrim(t) && part.trim) {
        const Vec2 uv = part.uv(tri[0]) * (1.0 - u - v) + part.uv(tri[1]) * u + part.uv(tri[2]) * v;
        if (!part.trim->inside(uv)) continue;
      }
      return false;
    }
    return true;
  }

 private:
  const SceneView& view_;
  double eps_;
  int cols_ = 1, rows_ = 1;
  std::vector<std::vector<std::pair<int, int>>> bins_;
};

}  // namespace

CoherenceMeter::Key CoherenceMeter::keyOf(const Stroke& s) {
  return {s.seed->stream, s.seed->index, s.part.index, s.arcBegin};
}

CoherenceMeter::CoherenceMeter(const PreparedScene& scene, const FixedStrokes& fixed) : scene_(scene) {
  ranges_.resize(fixed.strokes.size());
  for (std::size_t i = 0; i < fixed.strokes.size(); ++i) {
    const Stroke& s = fixed.strokes[i];
    ranges_[i] = {samples_.size(), samples_.size()};
    if (!s.seed || s.points.size() < 2) continue;
    strokeOf_.emplace(keyOf(s), static_cast<int>(i));
    std::vector<double> along(s.points.size(), 0.0);
    for (std::size_t k = 1; k < s.points.size(); ++k)
      along[k] = along[k - 1] + (s.points[k].p - s.points[k - 1].p).norm();
    const double total = along.back();
    if (!(total > 0.0)) continue;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      const double before = k > 0 ? along[k] - along[k - 1] : 0.0;
      const double after = k + 1 < s.points.size() ? along[k + 1] - along[k] : 0.0;
      samples_.push_back({s.points[k].p, s.points[k].n, static_cast<int>(i),
                          s.arcBegin + (s.arcEnd - s.arcBegin) * along[k] / total, 0.5 * (before + after)});
      length_ += samples_.back().weight;
    }
    ranges_[i].second = samples_.size();
  }
}

FrameVisibility CoherenceMeter::frame(const SceneView& view, const RenderResult& r) const {
  FrameVisibility out;
  out.drawn.assign(samples_.size(), 0);
  out.traced.assign(samples_.size(), 0);
  for (const StrokePiece& piece : r.pieces) {
    if (!piece.visible || piece.arc.empty()) continue;
    const Stroke& s = r.strokes[piece.stroke];
    if (!s.seed) continue;
    const auto it = strokeOf_.find(keyOf(s));
    if (it == strokeOf_.end()) continue;
    const auto [a, b] = ranges_[it->second];
    const double lo = piece.arc.front() - 1e-9, hi = piece.arc.back() + 1e-9;
    for (std::size_t i = a; i < b; ++i)
      if (samples_[i].arc >= lo && samples_[i].arc <= hi) out.drawn[i] = 1;
  }
  const RayCaster caster(view, scene_.diagonal());
  parallelFor(samples_.size(), 4096, [&](std::size_t a, std::size_t b) {
    for (std::size_t i = a; i < b; ++i) out.traced[i] = caster.visible(samples_[i].p, samples_[i].n) ? 1 : 0;
  });
  return out;
}

CoherenceMeter::Flips CoherenceMeter::flips(const FrameVisibility& a, const FrameVisibility& b) const {
  Flips f;
  if (!(length_ > 0.0)) return f;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    if (a.drawn[i] != b.drawn[i]) f.drawn += samples_[i].weight;
    if (a.traced[i] != b.traced[i]) f.traced += samples_[i].weight;
  }
  f.drawn /= length_;
  f.traced /= length_;
  return f;
}

}  // namespace silimp
