#include "io/cad/param_map.hpp"

#include <Bnd_Box.hxx>
#include <Geom_BSplineCurve.hxx>
#include <gp_Vec.hxx>

#include <algorithm>
#include <cmath>

#include "io/cad/occt_nurbs.hpp"

namespace silimp::occt {
namespace {

constexpr int kSamples = 65;   // per direction, for starting guesses
constexpr int kMaxNewton = 40;

}  // namespace

double ParamMap::interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  // Piecewise linear, extended linearly past both ends.
  const auto it = std::upper_bound(xs.begin() + 1, xs.end() - 1, x);
  const std::size_t k = static_cast<std::size_t>(it - xs.begin()) - 1;
  const double t = (x - xs[k]) / (xs[k + 1] - xs[k]);
  return ys[k] + t * (ys[k + 1] - ys[k]);
}

double ParamMap::solve(bool alongU, double s, double guess) const {
  const gp_Pnt pp = (alongU ? fromU_ : fromV_)->Value(s);
  const Vec3 p(pp.X(), pp.Y(), pp.Z());
  const NurbsCurve3& to = alongU ? toU_ : toV_;
  double t = guess, residual = 1e300;
  Vec3 d[2];
  for (int it = 0; it < kMaxNewton; ++it) {
    // The guess nearly always needs a step and a step's result nearly never
    // does: the derivative first at the guess, later only when the point
    // (the same either way) is not the answer.
    to.derivs(t, it == 0 ? 1 : 0, d);
    const Vec3 r = d[0] - p;
    residual = r.norm();
    if (residual <= 1e-3 * tol_) break;  // converged (quadratically: one step from tol_)
    if (it > 0) to.derivs(t, 1, d);
    const double dd = d[1].squaredNorm();
    if (!(dd > 0.0)) break;
    // Gauss-Newton on |to - p|^2: quadratic convergence, the residual is 0.
    t -= r.dot(d[1]) / dd;
  }
  if (!(residual <= tol_) || !std::isfinite(t))
    throw ParamMapFailure("parameter " + std::to_string(s) + " has no image on the B-spline");
  return t;
}

double ParamMap::mapU(double u) const { return solve(true, u, interpolate(us_, usT_, u)); }
double ParamMap::mapV(double v) const { return solve(false, v, interpolate(vs_, vsT_, v)); }

std::optional<ParamMap> ParamMap::build(const Handle(Geom_Surface)& from, const Handle(Geom_BSplineSurface)& to,
                                        double u0, double u1, double v0, double v1) {
  if (!(u1 > u0) || !(v1 > v0) || from.IsNull() || to.IsNull()) return std::nullopt;
  ParamMap m;
  m.from_ = from;
  m.to_ = to;
  Bnd_Box box;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) box.Add(from->Value(u0 + (u1 - u0) * i / 4, v0 + (v1 - v0) * j / 4));
  m.tol_ = 1e-9 * std::sqrt(box.SquareExtent()) + 1e-12;
  m.uMid_ = 0.5 * (u0 + u1);
  m.vMid_ = 0.5 * (v0 + v1);

  // The image of the middle point: 2-D Gauss-Newton from the affine guess.
  double a0, a1, b0, b1;
  to->Bounds(a0, a1, b0, b1);
  double s = a0 + (m.uMid_ - u0) / (u1 - u0) * (a1 - a0);
  double t = b0 + (m.vMid_ - v0) / (v1 - v0) * (b1 - b0);
  const gp_Pnt p = from->Value(m.uMid_, m.vMid_);
  gp_Pnt q;
  gp_Vec du, dv;
  for (int it = 0; it < kMaxNewton; ++it) {
    to->D1(s, t, q, du, dv);
    const gp_Vec r(p, q);
    const double a = du.Dot(du), b = du.Dot(dv), c = dv.Dot(dv);
    const double det = a * c - b * b;
    if (!(det > 1e-300)) return std::nullopt;  // degenerate middle point
    const double ru = r.Dot(du), rv = r.Dot(dv);
    const double ds = -(c * ru - b * rv) / det, dt = -(a * rv - b * ru) / det;
    s += ds;
    t += dt;
    if (std::abs(ds) + std::abs(dt) <= 1e-15 * (1.0 + std::abs(s) + std::abs(t))) break;
  }
  if (!(to->Value(s, t).Distance(p) <= m.tol_)) return std::nullopt;
  m.uMidT_ = s;
  m.vMidT_ = t;
  m.fromU_ = from->VIso(m.vMid_);
  m.fromV_ = from->UIso(m.uMid_);
  const auto isoU = Handle(Geom_BSplineCurve)::DownCast(to->VIso(t));
  const auto isoV = Handle(Geom_BSplineCurve)::DownCast(to->UIso(s));
  if (isoU.IsNull() || isoV.IsNull()) return std::nullopt;
  try {
    m.toU_ = toNative(isoU);
    m.toV_ = toNative(isoV);
  } catch (const std::exception&) {
    return std::nullopt;  // beyond the native type (degree > 15)
  }

  try {
    // Sampled maps, each solve starting from the previous one.
    for (int dir = 0; dir < 2; ++dir) {
      auto& xs = dir == 0 ? m.us_ : m.vs_;
      auto& ys = dir == 0 ? m.usT_ : m.vsT_;
      const double lo = dir == 0 ? u0 : v0, hi = dir == 0 ? u1 : v1;
      const double tlo = dir == 0 ? a0 : b0, thi = dir == 0 ? a1 : b1;
      double guess = tlo;
      for (int k = 0; k < kSamples; ++k) {
        const double x = lo + (hi - lo) * k / (kSamples - 1);
        if (k > 0) guess = ys.back() + (thi - tlo) / (kSamples - 1);
        xs.push_back(x);
        ys.push_back(m.solve(dir == 0, x, guess));
      }
      for (std::size_t k = 1; k < ys.size(); ++k)
        if (!(ys[k] > ys[k - 1])) return std::nullopt;  // not monotone: not a reparametrisation
    }
    // Separable: the product of the two 1-D maps reproduces the surface
    // (on a 5 x 5 grid: five images per direction).
    double us[5], vs[5], usT[5], vsT[5];
    for (int k = 0; k < 5; ++k) {
      us[k] = u0 + (u1 - u0) * (k + 0.37) / 5;
      vs[k] = v0 + (v1 - v0) * (k + 0.61) / 5;
      usT[k] = m.mapU(us[k]);
      vsT[k] = m.mapV(vs[k]);
    }
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        if (!(to->Value(usT[i], vsT[j]).Distance(from->Value(us[i], vs[j])) <= m.tol_)) return std::nullopt;
  } catch (const ParamMapFailure&) {
    return std::nullopt;
  }
  return m;
}

}  // namespace silimp::occt
