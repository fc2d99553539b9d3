#include "nurbs/differential.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {

FundamentalForms fundamentalForms(const SurfaceDerivs& d, const Vec3& n) {
  FundamentalForms f;
  f.E = d.su.dot(d.su);
  f.F = d.su.dot(d.sv);
  f.G = d.sv.dot(d.sv);
  f.L = d.suu.dot(n);
  f.M = d.suv.dot(n);
  f.N = d.svv.dot(n);
  return f;
}

namespace {

// Direction (du, dv) in the kernel of II - k I, scaled to unit 3-D length.
Vec2 principalDirection(const FundamentalForms& f, double k, const SurfaceDerivs& d) {
  const double a = f.L - k * f.E, b = f.M - k * f.F, c = f.N - k * f.G;
  // Rows (a, b) and (b, c) of the singular matrix; use the larger one.
  Vec2 dir = (a * a + b * b >= b * b + c * c) ? Vec2(-b, a) : Vec2(c, -b);
  if (dir.squaredNorm() == 0.0) dir = Vec2(1.0, 0.0);
  const double len = (d.su * dir.x() + d.sv * dir.y()).norm();
  return len > 0.0 ? Vec2(dir / len) : dir;
}

}  // namespace

Curvature curvature(const SurfaceDerivs& d, const Vec3& n) {
  const FundamentalForms f = fundamentalForms(d, n);
  Curvature c;
  const double det = f.E * f.G - f.F * f.F;
  if (!(det > 0.0)) {
    c.umbilic = true;
    return c;
  }
  c.K = (f.L * f.N - f.M * f.M) / det;
  c.H = (f.E * f.N - 2.0 * f.F * f.M + f.G * f.L) / (2.0 * det);
  // Eigenvalues of the shape operator W = I^-1 II: H +- sqrt(((W11-W22)/2)^2 + W12 W21),
  // the discriminant clamped at 0 against rounding (W is self-adjoint in I).
  const double w11 = (f.G * f.L - f.F * f.M) / det, w12 = (f.G * f.M - f.F * f.N) / det;
  const double w21 = (f.E * f.M - f.F * f.L) / det, w22 = (f.E * f.N - f.F * f.M) / det;
  const double half = 0.5 * (w11 - w22);
  const double r = std::sqrt(std::max(0.0, half * half + w12 * w21));
  c.k1 = c.H + r;
  c.k2 = c.H - r;
  c.umbilic = (c.k1 - c.k2) <= 1e-8 * std::max(std::abs(c.k1), std::abs(c.k2));
  if (c.umbilic) {
    const double lu = d.su.norm();
    c.dir1 = lu > 0.0 ? Vec2(1.0 / lu, 0.0) : Vec2(1.0, 0.0);
  } else {
    c.dir1 = principalDirection(f, c.k1, d);
  }
  c.t1 = d.su * c.dir1.x() + d.sv * c.dir1.y();
  // The second direction: orthogonal in 3-D, n x t1, expressed in (u, v).
  c.t2 = n.cross(c.t1);
  const Mat2 I{{f.E, f.F}, {f.F, f.G}};
  const Vec2 rhs(d.su.dot(c.t2), d.sv.dot(c.t2));
  c.dir2 = I.inverse() * rhs;
  return c;
}

}  // namespace silimp
