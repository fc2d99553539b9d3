#include "strokes/zero_set.hpp"

#include <algorithm>
#include <cmath>

#include "strokes/chain.hpp"

namespace silimp {

void FaceField::row(const ParametricSurface& s, std::span<const double> us, double v, std::span<FieldValue> out) const {
  for (std::size_t a = 0; a < us.size(); ++a) out[a] = at(Vec2(us[a], v), s.evaluate(us[a], v));
}

Inclination FaceField::partials(const ParametricSurface& s, const Vec2& uv, const SurfacePoint& sp,
                                const Vec3& reference) const {
  // Central differences, a millionth of the domain, shifted inside at its ends.
  const Domain d = s.domain();
  const auto value = [&](const Vec2& q) { return alignedValue(at(q, s.evaluate(q.x(), q.y())), reference); };
  const auto diff = [&](int axis, double lo, double hi) {
    const double h = 1e-6 * (hi - lo);
    Vec2 a = uv, b = uv;
    a[axis] = std::max(lo, uv[axis] - h);
    b[axis] = std::min(hi, uv[axis] + h);
    return b[axis] > a[axis] ? (value(b) - value(a)) / (b[axis] - a[axis]) : 0.0;
  };
  return {alignedValue(at(uv, sp), reference), diff(0, d.u0, d.u1), diff(1, d.v0, d.v1)};
}

namespace {

struct CurvePoint {
  Vec2 uv;
  SurfacePoint sp;
};

int nearestIndex(const std::vector<double>& xs, double x) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(xs.size()); ++i)
    if (std::abs(xs[i] - x) < std::abs(xs[best] - x)) best = i;
  return best;
}

class ZeroSetFinder {
 public:
  ZeroSetFinder(const Face& face, std::span<const PatchBounds> patches, const FaceField& field, const ZeroSetOptions& o)
      : face_(face),
        s_(*face.surface),
        patches_(patches),
        field_(field),
        o_(o),
        dom_(s_.domain()),
        pu_(s_.periodicU()),
        pv_(s_.periodicV()) {}

  std::vector<std::vector<StrokeVertex>> run() {
    buildGrid();
    evaluateNodes();
    march();
    std::vector<std::pair<int, int>> segs(segments_.begin(), segments_.end());
    std::vector<std::vector<StrokeVertex>> out;
    for (const Chain& c : chainSegments(static_cast<int>(points_.size()), segs)) {
      std::vector<CurvePoint> curve;
      for (int id : c) curve.push_back(points_[id]);
      const bool closed = c.size() > 2 && c.front() == c.back();
      curve = refine(curve);
      cutAtTrim(curve, closed, out);
    }
    return out;
  }

 private:
  // --- the grid -----------------------------------------------------------
  void buildGrid() {
    // Spans between the surface's breaks; with patch bounds, only spans of
    // patches that may hold zeros are searched, each as finely as the field
    // asks.
    std::vector<double> bu{dom_.u0, dom_.u1}, bv{dom_.v0, dom_.v1};
    std::vector<int> cellsU{16}, cellsV{16};
    std::vector<std::vector<char>> active{{1}};
    if (!patches_.empty()) {
      bu = spanEnds(s_.breaksU(), dom_.u0, dom_.u1);
      bv = spanEnds(s_.breaksV(), dom_.v0, dom_.v1);
      const int su = static_cast<int>(bu.size()) - 1, sv = static_cast<int>(bv.size()) - 1;
      cellsU.assign(su, 1);
      cellsV.assign(sv, 1);
      active.assign(su, std::vector<char>(sv, 0));
      for (const PatchBounds& pb : patches_) {
        if (!field_.mayHold(pb)) continue;
        const int iu0 = std::min(nearestIndex(bu, pb.domain.u0), su - 1);
        const int iv0 = std::min(nearestIndex(bv, pb.domain.v0), sv - 1);
        const int iu1 = std::max(nearestIndex(bu, pb.domain.u1), iu0 + 1);
        const int iv1 = std::max(nearestIndex(bv, pb.domain.v1), iv0 + 1);
        const int asked = field_.cells(pb);
        const int k = o_.cells > 0 ? o_.cells : asked > 0 ? asked : 16;
        for (int iu = iu0; iu < iu1; ++iu) {
          cellsU[iu] = std::max(cellsU[iu], k);
          for (int iv = iv0; iv < iv1; ++iv) active[iu][iv] = 1;
        }
        for (int iv = iv0; iv < iv1; ++iv) cellsV[iv] = std::max(cellsV[iv], k);
      }
    } else if (o_.cells > 0) {
      cellsU = cellsV = {o_.cells};
    }
    auto lines = [](const std::vector<double>& b, const std::vector<int>& cells, std::vector<double>& xs,
                    std::vector<int>& spanOf) {
      xs.clear();
      spanOf.clear();
      for (std::size_t s = 0; s + 1 < b.size(); ++s)
        for (int k = 0; k < cells[s]; ++k) {
          xs.push_back(b[s] + (b[s + 1] - b[s]) * k / cells[s]);
          spanOf.push_back(static_cast<int>(s));
        }
      xs.push_back(b.back());
    };
    std::vector<int> spanU, spanV;
    lines(bu, cellsU, us_, spanU);
    lines(bv, cellsV, vs_, spanV);
    nu_ = static_cast<int>(us_.size());
    nv_ = static_cast<int>(vs_.size());
    cellActive_.assign(std::size_t(nu_ - 1) * (nv_ - 1), 0);
    for (int i = 0; i + 1 < nu_; ++i)
      for (int j = 0; j + 1 < nv_; ++j) cellActive_[cell(i, j)] = active[spanU[i]][spanV[j]];
  }

  std::size_t cell(int i, int j) const { return std::size_t(i) * (nv_ - 1) + j; }
  std::size_t node(int i, int j) const { return std::size_t(i) * nv_ + j; }

  void evaluateNodes() {
    g_.assign(std::size_t(nu_) * nv_, FieldValue{});
    // Columns of nodes touching an active cell, a row at a time.
    std::vector<char> need(std::size_t(nu_) * nv_, 0);
    for (int i = 0; i + 1 < nu_; ++i)
      for (int j = 0; j + 1 < nv_; ++j)
        if (cellActive_[cell(i, j)])
          need[node(i, j)] = need[node(i + 1, j)] = need[node(i, j + 1)] = need[node(i + 1, j + 1)] = 1;
    // A crossing on a periodic seam is solved on its first copy (crossing()),
    // so both copies of a seam node are evaluated when either is needed.
    if (pu_)
      for (int j = 0; j < nv_; ++j)
        need[node(0, j)] = need[node(nu_ - 1, j)] = need[node(0, j)] | need[node(nu_ - 1, j)];
    if (pv_)
      for (int i = 0; i < nu_; ++i)
        need[node(i, 0)] = need[node(i, nv_ - 1)] = need[node(i, 0)] | need[node(i, nv_ - 1)];
    std::vector<double> col;
    std::vector<int> which;
    std::vector<FieldValue> values;
    for (int j = 0; j < nv_; ++j) {
      col.clear();
      which.clear();
      for (int i = 0; i < nu_; ++i)
        if (need[node(i, j)]) col.push_back(us_[i]), which.push_back(i);
      if (col.empty()) continue;
      values.assign(col.size(), FieldValue{});
      field_.row(s_, col, vs_[j], values);
      for (std::size_t a = 0; a < col.size(); ++a) g_[node(which[a], j)] = values[a];
    }
  }

  // --- crossings ----------------------------------------------------------
  SurfacePoint eval(const Vec2& uv) const {
    const Vec2 c = dom_.clamp(uv);
    return s_.evaluate(c.x(), c.y());
  }

  // The zero of the field on the segment a -> b (values ga, gb of opposite
  // signs, aligned with `reference`): Newton, falling back to bisection
  // outside the bracket.
  CurvePoint solveOnEdge(const Vec2& a, const Vec2& b, double ga, double gb, const Vec3& reference) const {
    double lo = 0.0, hi = 1.0;
    const bool loPositive = ga >= 0.0;
    double t = ga != gb ? std::clamp(ga / (ga - gb), 0.0, 1.0) : 0.5;
    CurvePoint best;
    const double tol = 0.1 * field_.tolerance();
    for (int it = 0; it < 60; ++it) {
      const Vec2 uv = a + t * (b - a);
      const SurfacePoint sp = eval(uv);
      const Inclination g = field_.partials(s_, uv, sp, reference);
      best = {uv, sp};
      if (std::abs(g.f) <= tol || hi - lo <= 1e-16) break;
      if ((g.f >= 0.0) == loPositive)
        lo = t;
      else
        hi = t;
      const double slope = g.fu * (b - a).x() + g.fv * (b - a).y();
      double next = slope != 0.0 ? t - g.f / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      t = next;
    }
    return best;
  }

  static constexpr int kUnsolved = -2, kNone = -1;

  // The crossing id on a grid edge, solved once (kNone: the aligned values
  // do not change sign there). Horizontal edge (i, j) runs
  // from node (i, j) to (i + 1, j), vertical (i, j) from (i, j) to (i, j + 1);
  // on periodic surfaces the seam's two copies share one id.
  int crossing(bool horizontal, int i, int j) {
    if (!horizontal && pu_ && i == nu_ - 1) i = 0;
    if (horizontal && pv_ && j == nv_ - 1) j = 0;
    const std::size_t key =
        horizontal ? std::size_t(j) * (nu_ - 1) + i : std::size_t(nv_) * (nu_ - 1) + std::size_t(i) * (nv_ - 1) + j;
    if (edgePoint_[key] != kUnsolved) return edgePoint_[key];
    const int i1 = horizontal ? i + 1 : i, j1 = horizontal ? j : j + 1;
    // Aligned with the edge's first node: the same crossing from either cell.
    const FieldValue& a = g_[node(i, j)];
    const double ga = a.f, gb = alignedValue(g_[node(i1, j1)], a.orient);
    if ((ga >= 0.0) == (gb >= 0.0)) return edgePoint_[key] = kNone;
    const CurvePoint p = solveOnEdge(Vec2(us_[i], vs_[j]), Vec2(us_[i1], vs_[j1]), ga, gb, a.orient);
    points_.push_back(p);
    return edgePoint_[key] = static_cast<int>(points_.size()) - 1;
  }

  void march() {
    edgePoint_.assign(std::size_t(nv_) * (nu_ - 1) + std::size_t(nu_) * (nv_ - 1), kUnsolved);
    for (int i = 0; i + 1 < nu_; ++i)
      for (int j = 0; j + 1 < nv_; ++j) {
        if (!cellActive_[cell(i, j)]) continue;
        const FieldValue& na = g_[node(i, j)];
        const FieldValue& nb = g_[node(i + 1, j)];
        const FieldValue& nc = g_[node(i + 1, j + 1)];
        const FieldValue& nd = g_[node(i, j + 1)];
        if (!na.valid || !nb.valid || !nc.valid || !nd.valid) continue;
        if (!na.mayKeep && !nb.mayKeep && !nc.mayKeep && !nd.mayKeep) continue;
        const Vec3& ref = na.orient;
        const bool sa = na.f >= 0.0, sb = alignedValue(nb, ref) >= 0.0;
        const bool sc = alignedValue(nc, ref) >= 0.0, sd = alignedValue(nd, ref) >= 0.0;
        if (sa == sb && sb == sc && sc == sd) continue;
        // Edges: 0 bottom (a b), 1 right (b c), 2 top (d c), 3 left (a d).
        int e[4] = {-1, -1, -1, -1};
        if (sa != sb) e[0] = crossing(true, i, j);
        if (sb != sc) e[1] = crossing(false, i + 1, j);
        if (sd != sc) e[2] = crossing(true, i, j + 1);
        if (sa != sd) e[3] = crossing(false, i, j);
        const int count = (e[0] >= 0) + (e[1] >= 0) + (e[2] >= 0) + (e[3] >= 0);
        if (count == 2) {
          int p[2], k = 0;
          for (int q : e)
            if (q >= 0) p[k++] = q;
          segments_.emplace_back(p[0], p[1]);
        } else if (count == 4) {
          // Saddle: the centre's sign says which diagonal corners connect.
          const Vec2 mid(0.5 * (us_[i] + us_[i + 1]), 0.5 * (vs_[j] + vs_[j + 1]));
          if ((alignedValue(field_.at(mid, eval(mid)), ref) >= 0.0) == sa) {
            segments_.emplace_back(e[0], e[1]);
            segments_.emplace_back(e[2], e[3]);
          } else {
            segments_.emplace_back(e[0], e[3]);
            segments_.emplace_back(e[1], e[2]);
          }
        }
      }
  }

  // --- refinement and trimming --------------------------------------------
  // uv moved across periodic seams to lie nearest ref.
  Vec2 near(Vec2 uv, const Vec2& ref) const {
    if (pu_) uv.x() += dom_.width() * std::round((ref.x() - uv.x()) / dom_.width());
    if (pv_) uv.y() += dom_.height() * std::round((ref.y() - uv.y()) / dom_.height());
    return uv;
  }
  Vec2 wrap(Vec2 uv) const {
    uv = near(uv, dom_.center());
    return dom_.clamp(uv);
  }

  // Pulls uv onto the curve (Newton along the surface gradient of the
  // field, aligned with its orientation at the start).
  bool pull(Vec2& uv, SurfacePoint& sp) const {
    const Vec3 reference = field_.at(uv, sp).orient;
    const double tol = field_.tolerance();
    for (int it = 0; it < 8; ++it) {
      const Inclination g = field_.partials(s_, uv, sp, reference);
      if (std::abs(g.f) <= tol) return true;
      const std::optional<Vec2> delta = levelCorrection(sp.d, g, 0.0);
      if (!delta || !delta->allFinite()) return false;
      uv = wrap(uv + *delta);
      sp = eval(uv);
    }
    return std::abs(alignedValue(field_.at(uv, sp), reference)) <= 100.0 * tol;
  }

  void subdivide(const CurvePoint& a, const CurvePoint& b, int depth, std::vector<CurvePoint>& out) const {
    if (depth < 10) {
      CurvePoint m;
      m.uv = wrap(0.5 * (a.uv + near(b.uv, a.uv)));
      m.sp = eval(m.uv);
      const Vec3 mid = 0.5 * (a.sp.d.p + b.sp.d.p);
      if (pull(m.uv, m.sp) && (m.sp.d.p - mid).norm() > o_.chordTol &&
          (m.sp.d.p - a.sp.d.p).norm() < (b.sp.d.p - a.sp.d.p).norm() + 4.0 * o_.chordTol + 1e-300) {
        subdivide(a, m, depth + 1, out);
        out.push_back(m);
        subdivide(m, b, depth + 1, out);
      }
    }
  }

  std::vector<CurvePoint> refine(const std::vector<CurvePoint>& c) const {
    std::vector<CurvePoint> out;
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (k > 0) subdivide(c[k - 1], c[k], 0, out);
      out.push_back(c[k]);
    }
    return out;
  }

  // Inside the trim and kept by the field.
  bool drawn(const Vec2& uv) const {
    const Vec2 w = wrap(uv);
    if (!face_.inside(w.x(), w.y())) return false;
    return !field_.filters() || field_.keep(w, eval(w));
  }

  // The point where the chord a (drawn) -> b (not drawn) meets the trim or
  // the field's filter, pulled onto the curve.
  CurvePoint cut(const CurvePoint& a, const CurvePoint& b) const {
    const Vec2 bu = near(b.uv, a.uv);
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 48; ++it) {
      const double mid = 0.5 * (lo + hi);
      (drawn(a.uv + mid * (bu - a.uv)) ? lo : hi) = mid;
    }
    CurvePoint p;
    p.uv = wrap(a.uv + lo * (bu - a.uv));
    p.sp = eval(p.uv);
    pull(p.uv, p.sp);
    return p;
  }

  StrokeVertex vertex(const CurvePoint& c) const {
    StrokeVertex v;
    v.p = c.sp.d.p;
    v.n = face_.outward(c.sp.f.n);
    v.uv = c.uv;
    return v;
  }

  void cutAtTrim(std::vector<CurvePoint> c, bool closed, std::vector<std::vector<StrokeVertex>>& out) const {
    if (c.size() < 2) return;
    std::vector<char> in(c.size(), 1);
    bool all = true;
    if (face_.trim || field_.filters())
      for (std::size_t k = 0; k < c.size(); ++k) {
        in[k] = drawn(c[k].uv);
        all = all && in[k];
      }
    if (all) {
      std::vector<StrokeVertex> line;
      for (const CurvePoint& p : c) line.push_back(vertex(p));
      out.push_back(std::move(line));
      return;
    }
    if (closed) {
      // Start the loop at an outside point so that no inside run wraps round.
      c.pop_back();
      in.pop_back();
      const std::size_t s = std::find(in.begin(), in.end(), 0) - in.begin();
      std::rotate(c.begin(), c.begin() + s, c.end());
      std::rotate(in.begin(), in.begin() + s, in.end());
      c.push_back(c.front());
      in.push_back(in.front());
    }
    std::vector<StrokeVertex> run;
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (in[k]) {
        if (run.empty() && k > 0) run.push_back(vertex(cut(c[k], c[k - 1])));
        run.push_back(vertex(c[k]));
        if (k + 1 < c.size() && !in[k + 1]) {
          run.push_back(vertex(cut(c[k], c[k + 1])));
          if (run.size() >= 2) out.push_back(std::move(run));
          run.clear();
        }
      }
    }
    if (run.size() >= 2) out.push_back(std::move(run));
  }

  const Face& face_;
  const ParametricSurface& s_;
  std::span<const PatchBounds> patches_;
  const FaceField& field_;
  const ZeroSetOptions& o_;
  Domain dom_;
  bool pu_, pv_;
  std::vector<double> us_, vs_;
  int nu_ = 0, nv_ = 0;
  std::vector<char> cellActive_;
  std::vector<FieldValue> g_;
  std::vector<int> edgePoint_;
  std::vector<CurvePoint> points_;
  std::vector<std::pair<int, int>> segments_;
};

}  // namespace

std::vector<std::vector<StrokeVertex>> zeroSet(const Face& face, std::span<const PatchBounds> patches,
                                               const FaceField& field, const ZeroSetOptions& options) {
  return ZeroSetFinder(face, patches, field, options).run();
}

}  // namespace silimp
