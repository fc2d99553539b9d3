// Exact NURBS constructions (rational quadratic circles, surfaces of
// revolution, quadrics, extrusions, ruled surfaces, lofts) for scenes and
// tests; the closed forms the importance tests of paper §2.2 compare against.
#pragma once

#include <vector>

#include "nurbs/curve.hpp"
#include "nurbs/refine.hpp"
#include "nurbs/surface.hpp"

namespace silimp {

// Circular arc of `radius` about `center` in the plane spanned by the unit
// vectors xAxis, yAxis, from angle a0 to a1 (radians, a1 > a0, at most 2pi):
// rational quadratic, ceil((a1 - a0) / 90deg) equal segments with middle
// weights cos(half the segment angle), domain [a0, a1]. The parameter equals
// the angle at segment ends and middles only (no rational parametrisation of
// a circle is by arc length); arcAngleAt / arcParameterAt convert exactly.
NurbsCurve3 circularArc(const Vec3& center, const Vec3& xAxis, const Vec3& yAxis, double radius, double a0,
                        double a1);
NurbsCurve2 circularArc2(const Vec2& center, double radius, double a0, double a1);
// Full circle about unit `normal`, domain [0, 2pi], starting on some unit
// vector orthogonal to the normal.
NurbsCurve3 circle(const Vec3& center, const Vec3& normal, double radius);

// The angle reached at parameter t by an arc built over [a0, a1] (the
// arcs above, and the angular directions of revolve, sphere, torus,
// cylinder and cone), and its inverse. Within a segment of angle D
// starting at b: tan((angle - b - D/2) / 2) = tan(D/4) (2s - 1), s = (t - b)/D.
double arcAngleAt(double a0, double a1, double t);
double arcParameterAt(double a0, double a1, double angle);

// Straight segment as a degree-1 curve over [0, 1].
NurbsCurve3 lineSegment(const Vec3& a, const Vec3& b);
NurbsCurve2 lineSegment2(const Vec2& a, const Vec2& b);

// Profile curve C(v) swept about the axis through `origin` along `axis`
// by angles [a0, a1]: u is the angle (rational quadratic in u, exact at
// segment ends and middles, see arcAngleAt), v the profile's parameter.
// Full turns are marked periodic in u; a closed profile whose ends meet
// with equal first derivatives makes it periodic in v too.
NurbsSurface revolve(const NurbsCurve3& profile, const Vec3& origin, const Vec3& axis, double a0 = 0.0,
                     double a1 = 2.0 * M_PI);

// In the four surfaces below the angles are lon = arcAngleAt(0, 2pi, u)
// and (sphere, torus) lat = arcAngleAt(v0, v1, v); S_u x S_v points outwards.
// Sphere of radius r: u in [0, 2pi] longitude, v in [-pi/2, pi/2] latitude,
// S(u,v) = c + r (cos lat cos lon, cos lat sin lon, sin lat). Poles at v = +-pi/2.
NurbsSurface sphere(const Vec3& center, double r);
// Torus about z: major radius R > minor r > 0; u, v in [0, 2pi] (periodic both),
// S = c + ((R + r cos lat) cos lon, (R + r cos lat) sin lon, r sin lat).
NurbsSurface torus(const Vec3& center, double R, double r);
// Cylinder about z of radius r from z0 to z1: u angle, v = z,
// S = base + (r cos lon, r sin lon, v).
NurbsSurface cylinder(const Vec3& base, double r, double z0, double z1);
// Cone about z: radius r0 at z0 to r1 at z1 (either may be 0: an apex),
// S = base + (rho cos lon, rho sin lon, v), rho = r0 + (r1 - r0)(v - z0)/(z1 - z0).
NurbsSurface cone(const Vec3& base, double r0, double r1, double z0, double z1);

// Translational sweep: S(u, v) = C(u) + v * direction, v in [0, 1].
NurbsSurface extrude(const NurbsCurve3& curve, const Vec3& direction);
// Ruled surface between two curves: each u-line is the segment from A(u)
// to B(u); S(u, v) = (1 - v) A(u) + v B(u) exactly when A and B have the
// same weight function (polynomial curves, say), otherwise v runs along the
// segment non-uniformly (linear in homogeneous space). The curves are
// brought to common degree and knots first.
NurbsSurface ruled(const NurbsCurve3& a, const NurbsCurve3& b);
// Loft (skinning) through section curves C_k at v = k / (K - 1), with
// degree `degreeV` in v (<= K - 1): the curves are made compatible and the
// poles interpolated column by column.
NurbsSurface loft(const std::vector<NurbsCurve3>& sections, int degreeV);

// Bilinear patch through four corners: S(0,0)=p00, S(1,0)=p10, ...
NurbsSurface bilinear(const Vec3& p00, const Vec3& p10, const Vec3& p01, const Vec3& p11);
// Bicubic Bezier saddle z = a (x^2 - y^2) over [-1,1]^2 (exact: degree 2
// reproduced by degree 3): domain [-1,1]^2, S(u, v) = (u, v, a (u^2 - v^2)).
NurbsSurface saddle(double a);

// Curves with common degree, domain and knot vector (clamping, degree
// elevation and knot insertion; geometry unchanged). Curves whose domain
// differs from the first curve's are affinely reparametrised onto it.
std::vector<NurbsCurve3> makeCompatible(const std::vector<NurbsCurve3>& curves);
// (elevateDegree is declared in nurbs/refine.hpp.)

}  // namespace silimp
