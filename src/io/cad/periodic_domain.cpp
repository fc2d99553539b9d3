#include "io/cad/periodic_domain.hpp"

#include <algorithm>
#include <cmath>

#include "nurbs/knots.hpp"
#include "nurbs/refine.hpp"

namespace silimp::occt {
namespace {

bool periodicIn(const NurbsSurface& s, int dir) { return dir == 0 ? s.periodicU() : s.periodicV(); }

double periodIn(const NurbsSurface& s, int dir) {
  const Domain d = s.domain();
  return dir == 0 ? d.width() : d.height();
}

void translate(NurbsCurve2& c, const Vec2& d) {
  std::vector<NurbsCurve2::HPoint> h = c.homogeneousPoles();
  for (auto& p : h) p.head<2>() += p[2] * d;
  c = NurbsCurve2::fromHomogeneous(c.degree(), c.knots(), std::move(h));
}

Vec2 along(int dir, double x) { return dir == 0 ? Vec2(x, 0.0) : Vec2(0.0, x); }

void shiftLoop(TrimLoop& l, const Vec2& d) {
  for (TrimCurve& tc : l.curves) translate(tc.curve, d);
  for (Vec2& p : l.polyline) p += d;
}

// [min, max] of a loop's polygon in one direction (empty: min > max).
std::pair<double, double> extentOf(const TrimLoop& l, int dir) {
  double a = 1e300, b = -1e300;
  for (const Vec2& p : l.polyline) {
    a = std::min(a, p[dir]);
    b = std::max(b, p[dir]);
  }
  return {a, b};
}

// The surface closes in direction `dir` (its two boundary curves there are
// one, to rounding): a periodic surface that is not marked so, as the
// B-spline of a full revolution that GeomConvert makes, can then have its
// domain moved too.
bool closedIn(const NurbsSurface& s, int dir) {
  const Domain d = s.domain();
  const double size = s.bounds().diagonal();
  for (int k = 0; k <= 8; ++k) {
    const double t = dir == 0 ? d.v0 + d.height() * k / 8 : d.u0 + d.width() * k / 8;
    const Vec3 a = dir == 0 ? s.point(d.u0, t) : s.point(t, d.v0);
    const Vec3 b = dir == 0 ? s.point(d.u1, t) : s.point(t, d.v1);
    if (!((a - b).norm() <= 1e-12 * size)) return false;
  }
  return true;
}

// The same surface with u and v exchanged (so that one code path serves
// both directions).
NurbsSurface transposed(const NurbsSurface& s) {
  std::vector<Vec4> h(static_cast<std::size_t>(s.nU()) * s.nV());
  for (int i = 0; i < s.nU(); ++i)
    for (int j = 0; j < s.nV(); ++j) h[static_cast<std::size_t>(j) * s.nU() + i] = s.hpole(i, j);
  NurbsSurface t =
      NurbsSurface::fromHomogeneous(s.degreeV(), s.degreeU(), s.knotsV(), s.knotsU(), s.nV(), s.nU(), std::move(h));
  t.setPeriodic(s.periodicV(), s.periodicU());
  return t;
}

NurbsSurface withKnotsUShifted(const NurbsSurface& s, double shift) {
  std::vector<double> k = s.knotsU();
  for (double& x : k) x += shift;
  NurbsSurface out = NurbsSurface::fromHomogeneous(s.degreeU(), s.degreeV(), std::move(k), s.knotsV(), s.nU(), s.nV(),
                                                   s.homogeneousPoles());
  out.setPeriodic(s.periodicU(), s.periodicV());
  return out;
}

}  // namespace

void joinAcrossSeams(std::vector<TrimCurve>& curves, const NurbsSurface& s) {
  for (int dir = 0; dir < 2; ++dir) {
    if (!periodicIn(s, dir)) continue;
    const double period = periodIn(s, dir);
    for (std::size_t i = 1; i < curves.size(); ++i) {
      const NurbsCurve2& prev = curves[i - 1].curve;
      NurbsCurve2& c = curves[i].curve;
      if (prev.empty() || c.empty()) continue;
      const double gap = c.point(c.domain().first)[dir] - prev.point(prev.domain().second)[dir];
      // Half a period or more apart: the same point one or more periods on
      // (a true gap in a loop is far smaller).
      const double k = std::round(gap / period);
      if (k != 0.0) translate(c, along(dir, -k * period));
    }
  }
}

NurbsSurface withPeriodStart(const NurbsSurface& s, bool alongU, double start) {
  if (!alongU) return transposed(withPeriodStart(transposed(s), true, start));
  const NurbsSurface c = clampEnds(s);
  const Domain d = c.domain();
  const double a = d.u0, b = d.u1, period = b - a;
  // The start within [a, b), and the whole periods to add afterwards.
  double shift = std::floor((start - a) / period) * period;
  double t = start - shift;
  const double eps = 1e-14 * period;
  if (b - t <= eps) {
    t = a;
    shift += period;
  }
  if (t - a <= eps) {
    NurbsSurface out = withKnotsUShifted(c, shift);
    out.setPeriodic(true, s.periodicV());
    return out;
  }

  // Split at t (multiplicity p: the net passes through the curve there),
  // then [t, b] followed by [a, t] one period on. The two halves meet at
  // b = a + period, where the surface closes: pole row `joint` of the
  // second half (S(a)) is the first half's last row (S(b)), to rounding.
  const int p = c.degreeU();
  const NurbsSurface r = insertKnotU(c, t, std::max(0, p - knotMultiplicity(c.knotsU(), t)));
  const std::vector<double>& U = r.knotsU();
  const int n = r.nU(), nv = r.nV();
  const int f = static_cast<int>(std::lower_bound(U.begin(), U.end(), t) - U.begin());
  const int joint = f - 1;  // the pole at t
  std::vector<double> k;
  k.reserve(U.size());
  k.insert(k.end(), p + 1, t);
  k.insert(k.end(), U.begin() + f + p, U.begin() + n);  // inside (t, b)
  k.insert(k.end(), p, b);
  for (int i = p + 1; i < f; ++i) k.push_back(b + (U[i] - a));  // inside (a, t), a period on
  k.insert(k.end(), p + 1, b + (t - a));
  for (double& x : k) x += shift;
  std::vector<Vec4> h;
  h.reserve(static_cast<std::size_t>(n) * nv);
  for (int i = joint; i < n; ++i)
    for (int j = 0; j < nv; ++j) h.push_back(r.hpole(i, j));
  for (int i = 1; i <= joint; ++i)
    for (int j = 0; j < nv; ++j) h.push_back(r.hpole(i, j));
  NurbsSurface out = NurbsSurface::fromHomogeneous(p, r.degreeV(), std::move(k), r.knotsV(), n, nv, std::move(h));
  // Closed (the new ends are one line of the old domain's inside).
  out.setPeriodic(true, s.periodicV());
  return out;
}

PeriodicFit fitToDomain(std::vector<TrimLoop>& loops, NurbsSurface& s) {
  PeriodicFit fit = PeriodicFit::Inside;
  if (loops.empty()) return fit;
  for (int dir = 0; dir < 2; ++dir) {
    if (!periodicIn(s, dir) && !closedIn(s, dir)) continue;
    const Domain d = s.domain();
    const double lo = dir == 0 ? d.u0 : d.v0, period = periodIn(s, dir);
    const double slack = 1e-7 * period;
    // The outer loop from the domain's start on, each hole nearest to it.
    double outerMid = 0.0, e0 = 1e300, e1 = -1e300;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      auto [a, b] = extentOf(loops[i], dir);
      if (a > b) continue;
      const double k = i == 0 ? std::floor((a - lo + slack) / period) : std::round((0.5 * (a + b) - outerMid) / period);
      if (k != 0.0) {
        shiftLoop(loops[i], along(dir, -k * period));
        a -= k * period;
        b -= k * period;
      }
      if (i == 0) outerMid = 0.5 * (a + b);
      e0 = std::min(e0, a);
      e1 = std::max(e1, b);
    }
    if (e1 <= lo + period + slack) continue;
    if (e1 - e0 > period + slack) {
      fit = PeriodicFit::TooWide;
      continue;
    }
    // The trim's slack split evenly before and after it.
    const double start = e0 - 0.5 * std::max(0.0, period - (e1 - e0));
    s = withPeriodStart(s, dir == 0, start);
    if (fit == PeriodicFit::Inside) fit = PeriodicFit::Moved;
  }
  return fit;
}

}  // namespace silimp::occt
