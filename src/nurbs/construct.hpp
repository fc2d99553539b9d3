// Exact NURBS constructions (rational quadratic circles, surfaces of
// revolution, quadrics, extrusions, ruled surfaces, lofts) for scenes and
// tests; the closed forms the importance tests of paper §2.2 compare against.
#pragma once

#include <vector>

#include "nurbs/curve.hpp"
#include "nurbs/surface.hpp"

namespace silimp {

// Circular arc of `radius` about `center` in the plane spanned by the unit
// vectors xAxis, yAxis, from angle a0 to a1 (radians, a1 > a0, at most 2pi):
// rational quadratic, one segment per <= 90 degrees, parameter = angle.
NurbsCurve3 circularArc(const Vec3& center, const Vec3& xAxis, const Vec3& yAxis, double radius, double a0,
                        double a1);
NurbsCurve2 circularArc2(const Vec2& center, double radius, double a0, double a1);
NurbsCurve3 circle(const Vec3& center, const Vec3& normal, double radius);

// Straight segment as a degree-1 curve over [0, 1].
NurbsCurve3 lineSegment(const Vec3& a, const Vec3& b);
NurbsCurve2 lineSegment2(const Vec2& a, const Vec2& b);

// Profile curve C(v) swept about the axis through `origin` along unit `axis`
// by angles [a0, a1]: u is the angle (rational quadratic in u), v the
// profile's parameter. Full turns are marked periodic in u.
NurbsSurface revolve(const NurbsCurve3& profile, const Vec3& origin, const Vec3& axis, double a0 = 0.0,
                     double a1 = 2.0 * M_PI);

// Sphere of radius r: u in [0, 2pi] longitude, v in [-pi/2, pi/2] latitude,
// S(u,v) = c + r (cos v cos u, cos v sin u, sin v). Poles at v = +-pi/2.
NurbsSurface sphere(const Vec3& center, double r);
// Torus about z: major radius R, minor r; u, v in [0, 2pi],
// S = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v).
NurbsSurface torus(const Vec3& center, double R, double r);
// Cylinder about z of radius r from z0 to z1: u angle, v = z.
NurbsSurface cylinder(const Vec3& base, double r, double z0, double z1);
// Cone about z: radius r0 at z0 to r1 at z1 (either may be 0: an apex).
NurbsSurface cone(const Vec3& base, double r0, double r1, double z0, double z1);

// Translational sweep: S(u, v) = C(u) + v * direction, v in [0, 1].
NurbsSurface extrude(const NurbsCurve3& curve, const Vec3& direction);
// Ruled surface between two curves: S(u, v) = (1 - v) A(u) + v B(u). The
// curves are brought to common degree and knots first.
NurbsSurface ruled(const NurbsCurve3& a, const NurbsCurve3& b);
// Loft (skinning) through section curves C_k at v = k / (K - 1), with
// degree `degreeV` in v (<= K - 1): the curves are made compatible and the
// poles interpolated column by column.
NurbsSurface loft(const std::vector<NurbsCurve3>& sections, int degreeV);

// Bilinear patch through four corners: S(0,0)=p00, S(1,0)=p10, ...
NurbsSurface bilinear(const Vec3& p00, const Vec3& p10, const Vec3& p01, const Vec3& p11);
// Bicubic Bezier saddle z = a (x^2 - y^2) over [-1,1]^2 (exact: degree 2
// reproduced by degree 3).
NurbsSurface saddle(double a);

// Curves with common degree and knot vector (degree elevation and knot
// insertion; geometry unchanged).
std::vector<NurbsCurve3> makeCompatible(const std::vector<NurbsCurve3>& curves);
NurbsCurve3 elevateDegree(const NurbsCurve3& c, int times);

}  // namespace silimp
