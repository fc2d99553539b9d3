#include "strokes/fields.hpp"

#include <cmath>

namespace silimp {
namespace {

// G^-1 applied to a covector, or null when G is singular to rounding.
std::optional<Vec2> solveMetric(const SurfaceDerivs& d, const Vec2& rhs) {
  const double E = d.su.dot(d.su), F = d.su.dot(d.sv), G = d.sv.dot(d.sv);
  const double det = E * G - F * F;
  if (!(det > 1e-20 * E * G) || !(det > 0.0)) return std::nullopt;
  return Vec2((G * rhs.x() - F * rhs.y()) / det, (E * rhs.y() - F * rhs.x()) / det);
}

std::optional<Vec2> unit3d(const SurfaceDerivs& d, const Vec2& duv) {
  const double len = tangentOf(d, duv).norm();
  if (!(len > 0.0) || !std::isfinite(len)) return std::nullopt;
  return Vec2(duv / len);
}

}  // namespace

Inclination inclination(const SurfacePoint& p, const Vec3& d) {
  return {p.f.n.dot(d), p.f.nu.dot(d), p.f.nv.dot(d)};
}

std::optional<Vec2> surfaceGradient(const SurfaceDerivs& d, const Inclination& f) {
  return solveMetric(d, Vec2(f.fu, f.fv));
}

std::optional<Vec2> fieldDirection(const DirectionField& field, const SurfacePoint& p) {
  const SurfaceDerivs& d = p.d;
  if (p.f.degenerate) return std::nullopt;
  switch (field.kind) {
    case FieldKind::Isocline:
    case FieldKind::Orthocline: {
      const Inclination f = inclination(p, field.d);
      const std::optional<Vec2> g = surfaceGradient(d, f);
      if (!g) return std::nullopt;
      const double gradLen = tangentOf(d, *g).norm();  // |grad f|, 1 / length
      if (!(gradLen * field.scale >= 1e-9)) return std::nullopt;
      if (field.kind == FieldKind::Orthocline) return unit3d(d, *g);
      return unit3d(d, Vec2(-f.fv, f.fu));
    }
    case FieldKind::Curvature1:
    case FieldKind::Curvature2: {
      if (!solveMetric(d, Vec2(1.0, 0.0))) return std::nullopt;
      const Curvature c = curvature(d, p.f.n);
      if (c.umbilic || !((c.k1 - c.k2) * field.scale >= 1e-6)) return std::nullopt;
      return unit3d(d, field.kind == FieldKind::Curvature1 ? c.dir1 : c.dir2);
    }
    case FieldKind::IsoU: return unit3d(d, Vec2(1.0, 0.0));
    case FieldKind::IsoV: return unit3d(d, Vec2(0.0, 1.0));
  }
  return std::nullopt;
}

std::optional<Vec2> levelCorrection(const SurfaceDerivs& d, const Inclination& f, double f0) {
  const std::optional<Vec2> g = surfaceGradient(d, f);
  if (!g) return std::nullopt;
  const double g2 = f.fu * g->x() + f.fv * g->y();  // |grad f|^2 = grad f^T G^-1 grad f
  if (!(g2 > 0.0) || !std::isfinite(g2)) return std::nullopt;
  return Vec2(-(f.f - f0) / g2 * *g);
}

Inclination levelFunction(const StrokeLevel& level, const SurfacePoint& p) {
  if (!level.eye) return inclination(p, level.d);
  // g = N.w, w = (S - C)/r: g_u = N_u.w + N.(S_u - w (w.S_u))/r = N_u.w - g (w.S_u)/r.
  const Vec3 w0 = p.d.p - *level.eye;
  const double r = w0.norm();
  if (!(r > 0.0)) return {};
  const Vec3 w = w0 / r;
  const double g = p.f.n.dot(w);
  return {g, p.f.nu.dot(w) - g * w.dot(p.d.su) / r, p.f.nv.dot(w) - g * w.dot(p.d.sv) / r};
}

bool pullOntoLevel(const ParametricSurface& s, const Domain& domain, const StrokeLevel& level, Vec2& uv) {
  SurfacePoint sp = s.evaluate(uv.x(), uv.y());
  for (int it = 0; it < 8; ++it) {
    const Inclination f = levelFunction(level, sp);
    if (std::abs(f.f - level.f0) <= 1e-10) return true;
    const std::optional<Vec2> delta = levelCorrection(sp.d, f, level.f0);
    if (!delta || !delta->allFinite()) return false;
    uv = domain.clamp(uv + *delta);
    sp = s.evaluate(uv.x(), uv.y());
  }
  return std::abs(levelFunction(level, sp).f - level.f0) <= 1e-10;
}

}  // namespace silimp
