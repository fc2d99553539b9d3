#include "nurbs/parametric.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {

void ParametricSurface::derivsGrid(std::span<const double> us, std::span<const double> vs, std::span<SurfaceDerivs> out,
                                   int order) const {
  for (std::size_t b = 0; b < vs.size(); ++b)
    for (std::size_t a = 0; a < us.size(); ++a) out[b * us.size() + a] = derivs(us[a], vs[b], order);
}

SurfaceJet3 ParametricSurface::jet3(double u, double v) const {
  SurfaceJet3 j;
  j.d = derivs(u, v, 2);
  const Domain dom = domain();
  // Central differences of the second derivatives, step h in each
  // direction, shifted inside at the domain's ends.
  const auto step = [](double x, double lo, double hi, double& a, double& b) {
    const double h = 1e-5 * (hi - lo);
    a = x - h;
    b = x + h;
    if (a < lo) a = lo, b = std::min(hi, lo + 2.0 * h);
    if (b > hi) b = hi, a = std::max(lo, hi - 2.0 * h);
  };
  double ua, ub, va, vb;
  step(u, dom.u0, dom.u1, ua, ub);
  step(v, dom.v0, dom.v1, va, vb);
  const SurfaceDerivs pu = derivs(ub, v, 2), mu = derivs(ua, v, 2);
  const SurfaceDerivs pv = derivs(u, vb, 2), mv = derivs(u, va, 2);
  j.suuu = (pu.suu - mu.suu) / (ub - ua);
  j.suuv = (pu.suv - mu.suv) / (ub - ua);
  j.suvv = (pv.suv - mv.suv) / (vb - va);
  j.svvv = (pv.svv - mv.svv) / (vb - va);
  return j;
}

SurfacePoint ParametricSurface::evaluate(double u, double v) const {
  SurfacePoint sp;
  sp.d = derivs(u, v, 2);
  sp.f = frameAt(u, v, sp.d);
  return sp;
}

NormalFrame ParametricSurface::frameAt(double u, double v, const SurfaceDerivs& d) const {
  NormalFrame f = normalFrame(d);
  if (!f.degenerate) return f;
  // Degenerate point (e.g. a pole): approach it from the domain's interior
  // along a, in domain-relative units. To first order
  //   n(p + h a) = h (a_u n_u + a_v n_v),  n_u = S_uu x S_v + S_u x S_uv, ...
  const Vec2 a = inward(u, v, 1.0) - Vec2(u, v);
  const Vec3 nu = d.suu.cross(d.sv) + d.su.cross(d.suv);
  const Vec3 nv = d.suv.cross(d.sv) + d.su.cross(d.svv);
  const Vec3 lim = a.x() * nu + a.y() * nv;  // a's scale does not matter
  // The partials N_u, N_v are taken a little inside, where they are defined.
  NormalFrame inner;
  for (double h = 1e-7; h <= 1e-2; h *= 10.0) {
    const Vec2 q = inward(u, v, h);
    inner = normalFrame(derivs(q.x(), q.y(), 2));
    if (!inner.degenerate) break;
  }
  const double scale = std::max({nu.norm(), nv.norm(), 1e-300});
  if (lim.norm() > 1e-8 * scale) {
    f.n = lim.normalized();
  } else if (!inner.degenerate) {
    f.n = inner.n;
  } else {
    f.n = Vec3::UnitZ();  // no normal anywhere near: a point-like patch
  }
  if (!inner.degenerate) {
    f.nu = inner.nu;
    f.nv = inner.nv;
  }
  f.area = 0.0;
  f.degenerate = true;
  return f;
}

Vec2 ParametricSurface::inward(double u, double v, double h) const {
  const Domain dom = domain();
  Vec2 a((dom.center().x() - u) / dom.width(), (dom.center().y() - v) / dom.height());
  if (a.squaredNorm() == 0.0) a = Vec2(1.0, 1.0);
  a.normalize();
  return {u + h * a.x() * dom.width(), v + h * a.y() * dom.height()};
}

Curvature ParametricSurface::curvatureAt(double u, double v) const {
  const SurfacePoint sp = evaluate(u, v);
  if (!sp.f.degenerate) return curvature(sp.d, sp.f.n);
  // Degenerate point: curvature just inside, w.r.t. the limit normal, at two
  // distances h and 2h, extrapolated to h = 0 (Richardson). Near a pole the
  // forms lose precision like eps / h^2, so h cannot simply be tiny.
  auto inside = [&](double h, Curvature& c) {
    const Vec2 q = inward(u, v, h);
    const SurfaceDerivs d = derivs(q.x(), q.y(), 2);
    const NormalFrame f = normalFrame(d);
    if (f.degenerate) return false;
    c = curvature(d, f.n);
    if (f.n.dot(sp.f.n) < 0.0) c = Curvature{-c.k2, -c.k1, c.K, -c.H, c.dir2, c.dir1, c.t2, c.t1, c.umbilic};
    return true;
  };
  for (double h = 1e-4; h <= 1e-1; h *= 10.0) {
    Curvature c1, c2;
    if (!inside(h, c1) || !inside(2.0 * h, c2)) continue;
    c1.k1 = 2.0 * c1.k1 - c2.k1;
    c1.k2 = 2.0 * c1.k2 - c2.k2;
    c1.K = 2.0 * c1.K - c2.K;
    c1.H = 2.0 * c1.H - c2.H;
    return c1;
  }
  return Curvature{};
}

std::optional<Vec2> withinDomain(const ParametricSurface& s, double u, double v) {
  const Domain d = s.domain();
  const double slack = 1e-12 * std::max({1.0, std::abs(d.u1), std::abs(d.v1), std::abs(d.u0), std::abs(d.v0)});
  const auto fit = [slack](double& x, double lo, double hi, bool periodic) {
    if (periodic && (x < lo - slack || x > hi + slack)) x -= std::floor((x - lo) / (hi - lo)) * (hi - lo);
    if (!(x >= lo - slack && x <= hi + slack)) return false;
    x = std::clamp(x, lo, hi);
    return true;
  };
  if (!fit(u, d.u0, d.u1, s.periodicU()) || !fit(v, d.v0, d.v1, s.periodicV())) return std::nullopt;
  return Vec2(u, v);
}

}  // namespace silimp
