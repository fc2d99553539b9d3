#include "strokes/surface_tracer.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {
namespace {

// Largest change of the unit tangent in one step (about 29 degrees).
constexpr double kMaxTurn = 0.5;

// Distance from q to the segment [a, b].
double closestOnChord(const Vec3& a, const Vec3& b, const Vec3& q) {
  const Vec3 ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - q).norm();
}

class Tracer {
 public:
  Tracer(const Face& face, const DirectionField& field, const TraceOptions& o)
      : face_(face), s_(*face.surface), field_(field), o_(o), dom_(s_.domain()),
        pu_(s_.periodicU()), pv_(s_.periodicV()) {}

  TracedStroke run(const Vec2& seedUv) {
    TracedStroke out;
    if (!inside(seedUv)) return out;
    const Vec2 uv0 = wrap(seedUv);
    const SurfacePoint sp0 = s_.evaluate(uv0.x(), uv0.y());
    const std::optional<Vec2> dir0 = fieldDirection(field_, sp0);
    if (!dir0) return out;
    f0_ = inclination(sp0, field_.d).f;
    // Both halves grow in scratch kept by the thread, so that a stroke
    // costs one allocation of its own, not a vector's doublings.
    thread_local std::vector<StrokeVertex> back, fwd;
    back.clear();
    fwd.clear();
    // A closed curve (isoclines round a bump, parallels) ends where it
    // started: then there is no other way to go.
    if (!march(uv0, sp0, *dir0, 0.5 * o_.length, fwd, out.exitAfter))
      march(uv0, sp0, -*dir0, 0.5 * o_.length, back, out.exitBefore);
    out.points.reserve(back.size() + 1 + fwd.size());
    out.points.assign(back.rbegin(), back.rend());
    out.seedIndex = static_cast<int>(out.points.size());
    out.points.push_back(vertex(uv0, sp0));
    out.points.insert(out.points.end(), fwd.begin(), fwd.end());
    return out;
  }

  TracedStroke runFrom(const Vec2& start, const Vec3& tangent, double length) {
    TracedStroke out;
    const Vec2 uv0 = evalPoint(start);
    const SurfacePoint sp0 = s_.evaluate(uv0.x(), uv0.y());
    const std::optional<Vec2> dir0 = direction(sp0, tangent);
    if (!dir0) return out;
    f0_ = inclination(sp0, field_.d).f;
    out.points.push_back(vertex(uv0, sp0));
    march(uv0, sp0, *dir0, length, out.points, out.exitAfter);
    if (out.points.size() < 2) out.points.clear();
    return out;
  }

 private:
  bool projects() const { return field_.kind == FieldKind::Isocline; }

  double wrap1(double x, double a, double w) const {
    double r = std::fmod(x - a, w);
    if (r < 0.0) r += w;
    return a + r;
  }
  Vec2 wrap(const Vec2& uv) const {
    return {pu_ ? wrap1(uv.x(), dom_.u0, dom_.width()) : uv.x(), pv_ ? wrap1(uv.y(), dom_.v0, dom_.height()) : uv.y()};
  }
  // Wrapped across seams and clamped to the domain: where to evaluate.
  Vec2 evalPoint(const Vec2& uv) const { return dom_.clamp(wrap(uv)); }
  bool inside(const Vec2& uv) const {
    if (!inDomain(uv)) return false;
    const Vec2 w = wrap(uv);
    return face_.inside(w.x(), w.y());
  }

  StrokeVertex vertex(const Vec2& uv, const SurfacePoint& sp) const {
    StrokeVertex v;
    v.p = sp.d.p;
    v.n = face_.outward(sp.f.n);
    v.uv = uv;
    v.importance = o_.importance ? o_.importance->sample(uv.x(), uv.y()) : 0.0f;
    return v;
  }

  // Within the domain's non-periodic sides.
  bool inDomain(const Vec2& uv) const {
    return (pu_ || (uv.x() >= dom_.u0 && uv.x() <= dom_.u1)) && (pv_ || (uv.y() >= dom_.v0 && uv.y() <= dom_.v1));
  }

  // Newton steps onto f = f0 (isoclines); uv stays unwrapped-continuous.
  // Convergence is quadratic, so from a Heun step's residual one or two
  // steps reach 1e-8. Gives up (false) early where that fails, so that the
  // caller can take a shorter step: when a step would move farther than
  // maxMove in 3-D or leave the domain, when the residual does not at
  // least quarter, or after four steps.
  bool project(Vec2& uv, SurfacePoint& sp, double maxMove) const {
    double last = 1e300;
    for (int it = 0; it < 4; ++it) {
      const Inclination f = inclination(sp, field_.d);
      const double r = std::abs(f.f - f0_);
      if (r <= 1e-8) return true;
      if (r > 0.25 * last) return false;
      last = r;
      const std::optional<Vec2> delta = levelCorrection(sp.d, f, f0_);
      if (!delta || tangentOf(sp.d, *delta).norm() > maxMove) return false;
      uv += *delta;
      if (!inDomain(uv)) return false;
      const Vec2 e = evalPoint(uv);
      sp = s_.evaluate(e.x(), e.y());
    }
    return std::abs(inclination(sp, field_.d).f - f0_) <= 1e-8;
  }

  // Direction at sp, oriented along the 3-D tangent t.
  std::optional<Vec2> direction(const SurfacePoint& sp, const Vec3& t) const {
    std::optional<Vec2> k = fieldDirection(field_, sp);
    if (k && tangentOf(sp.d, *k).dot(t) < 0.0) *k = -*k;
    return k;
  }

  // The last point of the chord a -> b (a inside, b not) still on the face,
  // pulled onto the level set for isoclines; false if none is found.
  bool boundaryPoint(const Vec2& a, const Vec2& b, const Vec3& pa, Vec2& uv, SurfacePoint& sp) const {
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 48; ++it) {
      const double mid = 0.5 * (lo + hi);
      (inside(a + mid * (b - a)) ? lo : hi) = mid;
    }
    if (!projects()) {
      uv = a + lo * (b - a);
      const Vec2 e = evalPoint(uv);
      sp = s_.evaluate(e.x(), e.y());
      return lo > 0.0;
    }
    // The pull moves a point about the chord's sagitta off the chord: step
    // back along it until the pulled point is on the face.
    const double chord = std::max((s_.point(evalPoint(b).x(), evalPoint(b).y()) - pa).norm(), 1e-300);
    double back = 0.0;
    const double unit = 2.0 * o_.chordTol / chord;
    for (int k = 0; k < 8; ++k) {
      const double t = lo - back;
      if (!(t > 0.0)) break;
      uv = a + t * (b - a);
      const Vec2 e = evalPoint(uv);
      sp = s_.evaluate(e.x(), e.y());
      if (project(uv, sp, chord) && inside(uv)) return true;
      back = back == 0.0 ? unit : 2.0 * back;
    }
    return false;
  }

  // Appends the curve's vertices from (uv, sp) along dir for length L; true
  // when it came back to its start (the start is then repeated as the last
  // vertex). Where it leaves through the face's boundary, `exit` says so.
  bool march(Vec2 uv, SurfacePoint sp, Vec2 dir, double L, std::vector<StrokeVertex>& out,
             std::optional<TraceExit>& exit) const {
    const Vec2 uvStart = uv;
    const SurfacePoint spStart = sp;
    double travelled = 0.0;
    const double maxStep = o_.maxStep > 0.0 ? o_.maxStep : o_.length / 4.0;
    const double tol = o_.chordTol;
    const double hmin = 1e-9 * std::max(o_.length, 1e-300);
    double remaining = L;
    Vec3 T = tangentOf(sp.d, dir);
    // First step: the chord tolerance's step for the normal curvature along
    // dir, kappa_n = II(dir, dir) (the curve's own curvature is at least that).
    const double kn = std::abs(dir.x() * dir.x() * sp.d.suu.dot(sp.f.n) + 2.0 * dir.x() * dir.y() * sp.d.suv.dot(sp.f.n) +
                               dir.y() * dir.y() * sp.d.svv.dot(sp.f.n));
    double h = std::min({maxStep, 0.25 * L, std::sqrt(8.0 * tol / std::max(kn, 1e-300))});
    for (int step = 0; step < o_.maxSteps && remaining > 1e-9 * L; ++step) {
      const double hh = std::min(h, remaining);
      if (hh < hmin) return false;
      // Heun predictor-corrector in (u, v), lengths in 3-D.
      const Vec2 uv1 = uv + hh * dir;
      const Vec2 e1 = evalPoint(uv1);
      const SurfacePoint sp1 = s_.evaluate(e1.x(), e1.y());
      const std::optional<Vec2> k2 = direction(sp1, T);
      if (!k2) {
        h = 0.5 * hh;  // a singular point ahead: creep up to it
        continue;
      }
      // The 3-D tangents' turn over the step (the surface's own bending
      // included: S_u, S_v taken at each end) bounds the chord's sagitta.
      // Isoclines also turn at most kMaxTurn per step, so that Newton's pull
      // starts close to the curve on features smaller than the tolerance.
      const double turn = (tangentOf(sp1.d, *k2) - T).norm();
      const double err = 0.125 * hh * turn;
      const double maxTurn = projects() ? kMaxTurn : 2.0;
      if (err > tol || turn > maxTurn) {
        h = hh * std::max(0.2, 0.9 * std::min(std::sqrt(tol / err), maxTurn / turn));
        continue;
      }
      Vec2 uv2 = uv + 0.5 * hh * (dir + *k2);
      if (projects()) {
        // A first Newton step towards f = f0 from f linearised at the
        // predictor (no evaluation needed): the corrector lands next to the
        // level set, so the pull below rarely needs more than one step.
        Inclination f1 = inclination(sp1, field_.d);
        f1.f += f1.fu * (uv2 - uv1).x() + f1.fv * (uv2 - uv1).y();
        if (const std::optional<Vec2> delta = levelCorrection(sp1.d, f1, f0_)) uv2 += *delta;
      }
      SurfacePoint sp2;
      bool onFace = inDomain(uv2);
      if (onFace) {
        const Vec2 e2 = evalPoint(uv2);
        sp2 = s_.evaluate(e2.x(), e2.y());
        if (projects() && !project(uv2, sp2, hh)) {
          if (inDomain(uv2)) {
            h = 0.25 * hh;  // the pull did not converge: a much shorter step
            continue;
          }
          onFace = false;  // pulled out of the domain: the curve leaves here
        }
      }
      if (!onFace || !inside(uv2)) {
        Vec2 ub;
        SurfacePoint sb;
        if (boundaryPoint(uv, uv2, sp.d.p, ub, sb) && keep(ub)) {
          out.push_back(vertex(wrap(ub), sb));
          const double left = remaining - (sb.d.p - sp.d.p).norm();
          if (left > 1e-9 * L) exit = TraceExit{wrap(ub), T.normalized(), left};
        }
        return false;
      }
      if (!keep(uv2)) return false;
      const double moved = (sp2.d.p - sp.d.p).norm();
      // Back at the start: close the curve there.
      if (travelled > 2.0 * moved && closestOnChord(sp.d.p, sp2.d.p, spStart.d.p) <= tol) {
        out.push_back(vertex(uvStart, spStart));
        return true;
      }
      out.push_back(vertex(wrap(uv2), sp2));
      remaining -= moved;
      travelled += moved;
      const Vec3 Tprev = tangentOf(sp2.d, *k2);
      const std::optional<Vec2> next = direction(sp2, Tprev);
      if (!next) return false;
      uv = wrap(uv2);
      sp = sp2;
      dir = *next;
      T = tangentOf(sp.d, dir);
      h = std::min(maxStep, hh * std::min({2.0, 0.9 * std::sqrt(tol / std::max(err, 1e-300)),
                                           0.9 * maxTurn / std::max(turn, 1e-300)}));
    }
    return false;
  }

  // The importance threshold test.
  bool keep(const Vec2& uv) const {
    if (!o_.importance || o_.threshold < 0.0) return true;
    const Vec2 w = wrap(uv);
    return o_.importance->sample(w.x(), w.y()) >= o_.threshold;
  }

  const Face& face_;
  const ParametricSurface& s_;
  DirectionField field_;
  const TraceOptions& o_;
  Domain dom_;
  bool pu_, pv_;
  double f0_ = 0.0;
};

}  // namespace

TracedStroke traceOnSurface(const Face& face, const Vec2& seedUv, const DirectionField& field,
                            const TraceOptions& options) {
  return Tracer(face, field, options).run(seedUv);
}

TracedStroke continueOnSurface(const Face& face, const Vec2& start, const Vec3& tangent, double length,
                               const DirectionField& field, const TraceOptions& options) {
  return Tracer(face, field, options).runFrom(start, tangent, length);
}

}  // namespace silimp
