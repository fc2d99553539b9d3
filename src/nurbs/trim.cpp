#include "nurbs/trim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nurbs/parametric.hpp"

namespace silimp {
namespace {

struct Sampler {
  const ParametricSurface& s;
  const NurbsCurve2& c;
  double tol3d, tolUV;
  int maxDepth;
  std::vector<Vec2>& out;

  // Appends points in (t0, t1], splitting while the chord is off the
  // curve by more than the tolerances, in 3-D on the surface or in (u,v).
  void refine(double t0, const Vec2& p0, const Vec3& q0, double t1, const Vec2& p1, const Vec3& q1, int depth) {
    const double tm = 0.5 * (t0 + t1);
    const Vec2 pm = c.point(tm);
    const Vec3 qm = s.point(pm.x(), pm.y());
    const bool off = (qm - 0.5 * (q0 + q1)).norm() > tol3d || (pm - 0.5 * (p0 + p1)).norm() > tolUV;
    if (depth < maxDepth && off) {
      refine(t0, p0, q0, tm, pm, qm, depth + 1);
      refine(tm, pm, qm, t1, p1, q1, depth + 1);
    } else {
      out.push_back(p1);
    }
  }
};

}  // namespace

std::vector<Vec2> loopPolyline(const std::vector<TrimCurve>& curves, const ParametricSurface& s, double tol3d,
                               int maxDepth) {
  std::vector<Vec2> poly;
  const Domain dom = s.domain();
  const double tolUV = 1e-5 * std::hypot(dom.width(), dom.height());
  for (const TrimCurve& tc : curves) {
    const NurbsCurve2& c = tc.curve;
    if (c.empty()) continue;
    const auto [a, b] = c.domain();
    // Start from every knot span, split in 4 for curved segments, so the
    // midpoint test cannot miss a whole wiggle.
    std::vector<double> ts{a};
    const int pieces = c.degree() > 1 ? 4 : 1;
    for (std::size_t k = 1; k < c.knots().size(); ++k) {
      const double k0 = c.knots()[k - 1], k1 = c.knots()[k];
      if (k1 > k0 && k0 >= a && k1 <= b)
        for (int q = 1; q <= pieces; ++q) ts.push_back(k0 + (k1 - k0) * q / pieces);
    }
    Sampler smp{s, c, tol3d, tolUV, maxDepth, poly};
    Vec2 p0 = c.point(ts[0]);
    Vec3 q0 = s.point(p0.x(), p0.y());
    poly.push_back(p0);
    for (std::size_t k = 1; k < ts.size(); ++k) {
      const Vec2 p1 = c.point(ts[k]);
      const Vec3 q1 = s.point(p1.x(), p1.y());
      smp.refine(ts[k - 1], p0, q0, ts[k], p1, q1, 0);
      p0 = p1;
      q0 = q1;
    }
    poly.pop_back();  // the next curve starts where this one ends
  }
  return poly;
}

double signedArea(const std::vector<Vec2>& polygon) {
  double a = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

Trim::Trim(std::vector<TrimLoop> loops, double tolerance) : loops_(std::move(loops)), tolerance_(tolerance) {
  buildIndex();
}

int Trim::curveCount() const {
  int n = 0;
  for (const auto& l : loops_) n += static_cast<int>(l.curves.size());
  return n;
}

int Trim::flatIndex(int loop, int curve) const {
  int n = 0;
  for (int l = 0; l < loop; ++l) n += static_cast<int>(loops_[l].curves.size());
  return n + curve;
}

std::pair<int, int> Trim::loopAndCurve(int flat) const {
  for (int l = 0; l < static_cast<int>(loops_.size()); ++l) {
    const int n = static_cast<int>(loops_[l].curves.size());
    if (flat < n) return {l, flat};
    flat -= n;
  }
  return {-1, -1};
}

TrimCurve& Trim::curveAt(int flat) {
  const auto [l, c] = loopAndCurve(flat);
  return loops_.at(l).curves.at(c);
}

const TrimCurve& Trim::curveAt(int flat) const {
  const auto [l, c] = loopAndCurve(flat);
  return loops_.at(l).curves.at(c);
}

void Trim::buildIndex() {
  segments_.clear();
  extent_ = Domain{1e300, -1e300, 1e300, -1e300};
  for (const TrimLoop& loop : loops_) {
    const auto& P = loop.polyline;
    for (std::size_t i = 0, n = P.size(); i < n; ++i) {
      Vec2 a = P[i], b = P[(i + 1) % n];
      extent_.u0 = std::min(extent_.u0, a.x());
      extent_.u1 = std::max(extent_.u1, a.x());
      extent_.v0 = std::min(extent_.v0, a.y());
      extent_.v1 = std::max(extent_.v1, a.y());
      if (a.y() == b.y()) continue;  // horizontal: never crossed by the half-open rule
      if (a.y() > b.y()) std::swap(a, b);
      segments_.push_back({a, b});
    }
  }
  slabStart_.clear();
  slabItems_.clear();
  slabCount_ = 0;
  if (segments_.empty()) return;
  const double h = extent_.v1 - extent_.v0;
  slabCount_ = static_cast<int>(std::clamp<std::size_t>(segments_.size() / 2, 1, 4096));
  slabV0_ = extent_.v0;
  slabInvH_ = h > 0.0 ? slabCount_ / h : 0.0;
  std::vector<int> count(slabCount_ + 1, 0);
  auto range = [&](const Segment& s) {
    return std::pair{slabOf(s.a.y()), slabOf(s.b.y())};
  };
  for (const Segment& s : segments_) {
    const auto [k0, k1] = range(s);
    for (int k = k0; k <= k1; ++k) ++count[k];
  }
  slabStart_.assign(slabCount_ + 1, 0);
  for (int k = 0; k < slabCount_; ++k) slabStart_[k + 1] = slabStart_[k] + count[k];
  slabItems_.resize(slabStart_[slabCount_]);
  std::vector<int> fill(slabStart_.begin(), slabStart_.end() - 1);
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
    const auto [k0, k1] = range(segments_[i]);
    for (int k = k0; k <= k1; ++k) slabItems_[fill[k]++] = i;
  }
}

int Trim::slabOf(double v) const {
  const int k = static_cast<int>((v - slabV0_) * slabInvH_);
  return std::clamp(k, 0, slabCount_ - 1);
}

bool Trim::inside(double u, double v) const {
  if (slabCount_ == 0 || v < extent_.v0 || v > extent_.v1 || u < extent_.u0 || u > extent_.u1) return false;
  const int k = slabOf(v);
  bool in = false;
  for (int it = slabStart_[k], end = slabStart_[k + 1]; it < end; ++it) {
    const Segment& s = segments_[slabItems_[it]];
    if (v < s.a.y() || v >= s.b.y()) continue;
    const double x = s.a.x() + (v - s.a.y()) * (s.b.x() - s.a.x()) / (s.b.y() - s.a.y());
    if (x > u) in = !in;
  }
  return in;
}

void Trim::spans(double v, std::vector<std::pair<double, double>>& out) const {
  out.clear();
  if (slabCount_ == 0 || v < extent_.v0 || v > extent_.v1) return;
  const int k = slabOf(v);
  thread_local std::vector<double> xs;
  xs.clear();
  for (int it = slabStart_[k], end = slabStart_[k + 1]; it < end; ++it) {
    const Segment& s = segments_[slabItems_[it]];
    if (v < s.a.y() || v >= s.b.y()) continue;
    xs.push_back(s.a.x() + (v - s.a.y()) * (s.b.x() - s.a.x()) / (s.b.y() - s.a.y()));
  }
  std::sort(xs.begin(), xs.end());
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
    if (xs[i + 1] > xs[i]) out.emplace_back(xs[i], xs[i + 1]);
}

double Trim::distanceToBoundary(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const TrimLoop& loop : loops_) {
    const auto& P = loop.polyline;
    for (std::size_t i = 0, n = P.size(); i < n; ++i) {
      const Vec2 a = P[i], b = P[(i + 1) % n];
      const Vec2 ab = b - a;
      const double L2 = ab.squaredNorm();
      const double t = L2 > 0.0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
      best = std::min(best, (a + t * ab - p).norm());
    }
  }
  return best;
}

}  // namespace silimp
