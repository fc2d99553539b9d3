// Direction fields that strokes follow on a smooth surface, in parameter
// space (paper §3 stroke directions; docs/strokes.md): isoclines and orthoclines of
// f = N.d, both families of lines of curvature, iso-parametric lines.
#pragma once

#include <optional>

#include "nurbs/differential.hpp"
#include "nurbs/parametric.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

enum class FieldKind { Isocline, Orthocline, Curvature1, Curvature2, IsoU, IsoV };

struct DirectionField {
  FieldKind kind = FieldKind::Isocline;
  Vec3 d = -Vec3::UnitZ();  // isoclines, orthoclines: f = N.d (view or light direction, unit)
  double scale = 1.0;       // the scene's size: singular-point tests are relative to it
};

// f = N.d and its partials f_u = N_u.d, f_v = N_v.d (N = S_u x S_v / |.|).
struct Inclination {
  double f = 0.0, fu = 0.0, fv = 0.0;
};
Inclination inclination(const SurfacePoint& p, const Vec3& d);

// The 3-D vector of a parameter step, S_u du + S_v dv.
inline Vec3 tangentOf(const SurfaceDerivs& d, const Vec2& duv) { return d.su * duv.x() + d.sv * duv.y(); }

// The surface gradient of f as a parameter direction, G^-1 (f_u, f_v)
// (G the first fundamental form); its 3-D length is |grad f|. Null where G
// is singular (a pole).
std::optional<Vec2> surfaceGradient(const SurfaceDerivs& d, const Inclination& f);

// The field's direction (du, dv) at p, scaled so that |S_u du + S_v dv| = 1:
//   isocline (-f_v, f_u); orthocline G^-1 (f_u, f_v); Curvature1 / 2 the
//   principal direction of k1 >= k2 (eigenvectors of G^-1 II); IsoU (1, 0),
//   IsoV (0, 1).
// The sign is the field's own (callers keep it consistent along a curve).
// Null at singular points: degenerate metric, |grad f| * scale < 1e-9
// (isoclines, orthoclines: flat regions and N = +-d), umbilics
// ((k1 - k2) * scale < 1e-6 or relatively 1e-8).
std::optional<Vec2> fieldDirection(const DirectionField& field, const SurfacePoint& p);

// One Newton step moving (u, v) towards the level set f = f0 along the
// surface gradient (the shortest 3-D correction): returns the parameter
// change -(f - f0) G^-1 grad f / |grad f|^2, or null at a singular point.
std::optional<Vec2> levelCorrection(const SurfaceDerivs& d, const Inclination& f, double f0);

// The level function at p with its parameter partials.
Inclination levelFunction(const StrokeLevel& level, const SurfacePoint& p);

// Moves uv onto the level set by Newton steps along the surface gradient
// (kept inside `domain`); true when |f - f0| <= 1e-10 after at most 8.
bool pullOntoLevel(const ParametricSurface& s, const Domain& domain, const StrokeLevel& level, Vec2& uv);

}  // namespace silimp
