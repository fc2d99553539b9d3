// Importance of a parameter cell [u0,u1] x [v0,v1] of a smooth surface
// (paper §2.2): Eq. 3, the exact Theorem 2 value, and the intrinsic density.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "core/vec.hpp"
#include "nurbs/parametric.hpp"

namespace silimp {

// Perimeter of the spherical convex hull of unit vectors that lie in an open
// hemisphere (docs/importance.md, "exact"). The gnomonic projection onto the
// plane normal to a centre of that hemisphere maps great arcs to lines, so a
// 2-D hull of the projected points gives the hull's vertices in order; the
// perimeter is the sum of great-arc lengths between them (a hull that is a
// segment counts its length twice, a point gives 0). Sets *inHemisphere to
// false, and returns 2 pi, when no open hemisphere holds all the points.
double sphericalHullPerimeter(std::span<const Vec3> unitNormals, bool* inHemisphere = nullptr);

// Theorem 2, exact: the probability that a uniformly random view direction
// V gives the corner normals mixed signs of V.N. By Cauchy-Crofton on S^2 it
// is perimeter(hull) / (2 pi); when the normals lie in no open hemisphere
// their hull holds the origin, no V sees them all on one side, and it is 1.
double exactCellProbability(std::span<const Vec3> cornerNormals, bool* inHemisphere = nullptr);

// Eq. 3: (|N_u| du + |N_v| dv) / pi from the analytic partials at the cell's
// centre (first order in the cell size), clamped to 1.
// Its arithmetic from |N_u|, |N_v| and |du|, |dv| (maps evaluate it a row at
// a time); the fused multiply-add is explicit so that every caller rounds alike.
inline double paperProbability(double nu, double nv, double adu, double adv) {
  const double p = std::fma(nu, adu, nv * adv) / M_PI;
  return p <= 1.0 ? p : 1.0;  // also 1 for NaN and infinity
}
inline double paperCellProbability(const NormalFrame& centre, double du, double dv) {
  return paperProbability(centre.nu.norm(), centre.nv.norm(), std::abs(du), std::abs(dv));
}

// docs/importance.md, "intrinsic": sigma = (1/4pi) Int sqrt(k1^2 cos^2 t +
// k2^2 sin^2 t) dt, the expected silhouette length per unit area
// (parametrisation-free, 1/length): a quarter of the perimeter of the
// ellipse with semi-axes |k1|, |k2|, over pi. Computed with the arithmetic-
// geometric mean (Gauss-Kummer), about five times faster than
// std::comp_ellint_2 at the same precision: maps evaluate it per texel.
double intrinsicDensity(double k1, double k2);
double intrinsicDensity(const Curvature& c);

// The principal curvatures alone (no directions), k1 >= k2 with respect to
// n: the eigenvalues of the shape operator, as nurbs' curvature() computes
// them. 0, 0 where the first fundamental form is singular.
Vec2 principalCurvatures(const SurfaceDerivs& d, const Vec3& n);

// Everything about one cell. `paper` and `intrinsic` use the centre, `exact`
// the four corners; the normals are the surface's limit normals at degenerate
// points (never NaN). Orientation does not matter (all three are even in N).
struct CellImportance {
  double paper = 0.0, exact = 0.0, intrinsic = 0.0;
  bool inHemisphere = true;  // false: exact = 1, the cell is too large for its curvature
};
CellImportance cellImportance(const ParametricSurface& s, const Domain& cell);

// Which of the three to compute, as a bit set (a map's raw channels).
enum MapChannel : unsigned { kMapPaper = 1u, kMapExact = 2u, kMapIntrinsic = 4u };

// The same from what has been evaluated for the cell: second-order
// derivatives d and their frame f (ParametricSurface::frameAt) at its centre
// (u, v), its size du x dv, and its four corner normals in cyclic order
// (read for `exact` only). Only the values in `which` are computed; the
// others stay 0. cellImportance(s, cell) evaluates one cell and calls it;
// maps call it per texel with the values of grid evaluations (Eq. 3 they
// take a row at a time, through paperProbability). Inline: maps call it
// per texel.
inline CellImportance cellImportance(const ParametricSurface& s, double u, double v, const SurfaceDerivs& d,
                                     const NormalFrame& f, double du, double dv, std::span<const Vec3> corners,
                                     unsigned which) {
  CellImportance r;
  if (which & kMapPaper) r.paper = paperCellProbability(f, du, dv);
  if (which & kMapExact) r.exact = exactCellProbability(corners, &r.inHemisphere);
  if (which & kMapIntrinsic) {
    if (f.degenerate) {
      r.intrinsic = intrinsicDensity(s.curvatureAt(u, v));
    } else {
      const Vec2 k = principalCurvatures(d, f.n);
      r.intrinsic = intrinsicDensity(k.x(), k.y());
    }
  }
  return r;
}

}  // namespace silimp
