#include "nurbs/construct.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "nurbs/interpolate.hpp"
#include "nurbs/knots.hpp"

namespace silimp {
namespace {

std::string num(double x) { return std::to_string(x); }

// cos and sin that are exact at multiples of pi/2, so that poles meant to
// lie on an axis (sphere poles, quarter points) lie there exactly.
Vec2 cosSin(double a) {
  const double q = a / (0.5 * M_PI);
  const double k = std::nearbyint(q);
  if (std::abs(q - k) < 1e-14) {
    switch (((static_cast<long long>(k) % 4) + 4) % 4) {
      case 0: return {1.0, 0.0};
      case 1: return {0.0, 1.0};
      case 2: return {-1.0, 0.0};
      default: return {0.0, -1.0};
    }
  }
  return {std::cos(a), std::sin(a)};
}

constexpr double kFullTurnSlack = 1e-12;

bool fullTurn(double a0, double a1) { return std::abs((a1 - a0) - 2.0 * M_PI) <= kFullTurnSlack; }

// The structure shared by every arc: segments of equal angle <= 90 degrees,
// knots at their ends (in angle units, doubled inside), and for each of the
// 2 * segments + 1 poles its angle, its distance factor (1 at segment ends,
// 1 / cos(half angle) at the tangent intersections) and its weight.
struct ArcLayout {
  std::vector<double> knots;
  std::vector<double> angle, factor, weight;
  bool full = false;
};

ArcLayout arcLayout(double a0, double a1, const char* what) {
  if (!std::isfinite(a0) || !std::isfinite(a1) || !(a1 > a0))
    throw InputError(std::string(what) + ": angle range [" + num(a0) + ", " + num(a1) + "] is empty or not finite");
  if (a1 - a0 > 2.0 * M_PI + kFullTurnSlack)
    throw InputError(std::string(what) + ": angle range " + num(a1 - a0) + " exceeds a full turn");
  ArcLayout L;
  L.full = fullTurn(a0, a1);
  const int segs = std::max(1, static_cast<int>(std::ceil((a1 - a0) / (0.5 * M_PI) - 1e-9)));
  const double delta = (a1 - a0) / segs, half = 0.5 * delta;
  const double wm = std::cos(half);
  L.knots.assign(3, a0);
  for (int k = 1; k < segs; ++k) L.knots.insert(L.knots.end(), 2, a0 + k * delta);
  L.knots.insert(L.knots.end(), 3, a1);
  for (int k = 0; k <= segs; ++k) {
    L.angle.push_back(k == segs ? a1 : a0 + k * delta);
    L.factor.push_back(1.0);
    L.weight.push_back(1.0);
    if (k == segs) break;
    L.angle.push_back(a0 + k * delta + half);
    L.factor.push_back(1.0 / wm);
    L.weight.push_back(wm);
  }
  return L;
}

void checkRadius(double r, const char* what) {
  if (!std::isfinite(r) || !(r > 0.0)) throw InputError(std::string(what) + ": radius " + num(r) + " is not positive");
}

void checkFinite(const Vec3& v, const char* what, const char* name) {
  if (!v.allFinite()) throw InputError(std::string(what) + ": " + name + " is not finite");
}

// A unit vector orthogonal to unit n.
Vec3 anyOrthogonal(const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(helper).normalized();
}

// True when the curve closes on itself with matching first derivatives.
bool closedSmooth(const NurbsCurve3& c) {
  const auto [t0, t1] = c.domain();
  Vec3 d0[2], d1[2];
  c.derivs(t0, 1, d0);
  c.derivs(t1, 1, d1);
  double scale = 0.0;
  for (const Vec3& p : c.poles()) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double tol = 1e-12 * std::max(scale, 1.0);
  const double dscale = std::max(d0[1].norm(), d1[1].norm());
  return (d0[0] - d1[0]).norm() <= tol && (d0[1] - d1[1]).norm() <= 1e-9 * std::max(dscale, 1e-300);
}

template <int D>
NurbsCurve<D> arcCurve(const Eigen::Matrix<double, D, 1>& c, const Eigen::Matrix<double, D, 1>& x,
                       const Eigen::Matrix<double, D, 1>& y, double r, double a0, double a1, const char* what) {
  checkRadius(r, what);
  if (!c.allFinite()) throw InputError(std::string(what) + ": center is not finite");
  const ArcLayout L = arcLayout(a0, a1, what);
  std::vector<typename NurbsCurve<D>::HPoint> h(L.angle.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2 cs = cosSin(L.angle[i]);
    const Eigen::Matrix<double, D, 1> p = c + (r * L.factor[i]) * (cs.x() * x + cs.y() * y);
    h[i].template head<D>() = L.weight[i] * p;
    h[i][D] = L.weight[i];
  }
  if (L.full) h.back() = h.front();  // the seam closes exactly
  return NurbsCurve<D>::fromHomogeneous(2, L.knots, std::move(h));
}

}  // namespace

NurbsCurve3 circularArc(const Vec3& center, const Vec3& xAxis, const Vec3& yAxis, double radius, double a0,
                        double a1) {
  checkFinite(xAxis, "circularArc", "x axis");
  checkFinite(yAxis, "circularArc", "y axis");
  if (std::abs(xAxis.norm() - 1.0) > 1e-9 || std::abs(yAxis.norm() - 1.0) > 1e-9 || std::abs(xAxis.dot(yAxis)) > 1e-9)
    throw InputError("circularArc: the axes are not orthonormal");
  return arcCurve<3>(center, xAxis, yAxis, radius, a0, a1, "circularArc");
}

NurbsCurve2 circularArc2(const Vec2& center, double radius, double a0, double a1) {
  return arcCurve<2>(center, Vec2::UnitX(), Vec2::UnitY(), radius, a0, a1, "circularArc2");
}

NurbsCurve3 circle(const Vec3& center, const Vec3& normal, double radius) {
  checkFinite(normal, "circle", "normal");
  if (!(normal.norm() > 0.0)) throw InputError("circle: zero normal");
  const Vec3 n = normal.normalized();
  const Vec3 x = anyOrthogonal(n);
  return arcCurve<3>(center, x, Vec3(n.cross(x)), radius, 0.0, 2.0 * M_PI, "circle");
}

double arcAngleAt(double a0, double a1, double t) {
  const ArcLayout L = arcLayout(a0, a1, "arcAngleAt");
  const int segs = static_cast<int>(L.angle.size() / 2);
  const double delta = (a1 - a0) / segs;
  const int k = std::clamp(static_cast<int>(std::floor((t - a0) / delta)), 0, segs - 1);
  const double s = (t - (a0 + k * delta)) / delta;
  // A rational quadratic arc of angle delta with middle weight cos(delta/2)
  // is the stereographic parametrisation: tan(phi/2) is linear in s.
  return a0 + k * delta + 0.5 * delta + 2.0 * std::atan(std::tan(0.25 * delta) * (2.0 * s - 1.0));
}

double arcParameterAt(double a0, double a1, double angle) {
  const ArcLayout L = arcLayout(a0, a1, "arcParameterAt");
  const int segs = static_cast<int>(L.angle.size() / 2);
  const double delta = (a1 - a0) / segs;
  const int k = std::clamp(static_cast<int>(std::floor((angle - a0) / delta)), 0, segs - 1);
  const double phi = angle - (a0 + k * delta + 0.5 * delta);
  const double s = 0.5 * (1.0 + std::tan(0.5 * phi) / std::tan(0.25 * delta));
  return a0 + (k + s) * delta;
}

NurbsCurve3 lineSegment(const Vec3& a, const Vec3& b) {
  return NurbsCurve3(1, {0.0, 0.0, 1.0, 1.0}, {a, b});
}

NurbsCurve2 lineSegment2(const Vec2& a, const Vec2& b) {
  return NurbsCurve2(1, {0.0, 0.0, 1.0, 1.0}, {a, b});
}

NurbsSurface revolve(const NurbsCurve3& profile, const Vec3& origin, const Vec3& axis, double a0, double a1) {
  if (profile.empty()) throw InputError("revolve: empty profile");
  checkFinite(origin, "revolve", "origin");
  checkFinite(axis, "revolve", "axis");
  if (!(axis.norm() > 0.0)) throw InputError("revolve: zero axis");
  const Vec3 z = axis.normalized();
  const ArcLayout L = arcLayout(a0, a1, "revolve");
  const int nU = static_cast<int>(L.angle.size()), nV = profile.poleCount();
  std::vector<Vec2> cs(nU);
  for (int i = 0; i < nU; ++i) cs[i] = cosSin(L.angle[i]);
  std::vector<Vec4> h(static_cast<std::size_t>(nU) * nV);
  for (int j = 0; j < nV; ++j) {
    const Vec3 p = profile.pole(j);
    const double wj = profile.weight(j);
    const Vec3 o = origin + (p - origin).dot(z) * z;  // foot on the axis
    const Vec3 x = p - o;
    const double r = x.norm();
    const Vec3 xh = r > 0.0 ? Vec3(x / r) : anyOrthogonal(z);
    const Vec3 yh = z.cross(xh);
    for (int i = 0; i < nU; ++i) {
      const Vec3 q = o + (r * L.factor[i]) * (cs[i].x() * xh + cs[i].y() * yh);
      const double w = wj * L.weight[i];
      h[static_cast<std::size_t>(i) * nV + j] << w * q, w;
    }
    if (L.full) h[static_cast<std::size_t>(nU - 1) * nV + j] = h[j];  // the seam closes exactly
  }
  NurbsSurface s =
      NurbsSurface::fromHomogeneous(2, profile.degree(), L.knots, profile.knots(), nU, nV, std::move(h));
  s.setPeriodic(L.full, closedSmooth(profile));
  return s;
}

NurbsSurface sphere(const Vec3& center, double r) {
  checkRadius(r, "sphere");
  const NurbsCurve3 meridian = circularArc(center, Vec3::UnitX(), Vec3::UnitZ(), r, -0.5 * M_PI, 0.5 * M_PI);
  return revolve(meridian, center, Vec3::UnitZ());
}

NurbsSurface torus(const Vec3& center, double R, double r) {
  checkRadius(r, "torus");
  if (!std::isfinite(R) || !(R > r))
    throw InputError("torus: major radius " + num(R) + " must exceed the minor radius " + num(r));
  const NurbsCurve3 section = circularArc(center + R * Vec3::UnitX(), Vec3::UnitX(), Vec3::UnitZ(), r, 0.0, 2.0 * M_PI);
  return revolve(section, center, Vec3::UnitZ());
}

NurbsSurface cylinder(const Vec3& base, double r, double z0, double z1) {
  checkRadius(r, "cylinder");
  if (!std::isfinite(z0) || !std::isfinite(z1) || !(z1 > z0))
    throw InputError("cylinder: height range [" + num(z0) + ", " + num(z1) + "] is empty");
  return cone(base, r, r, z0, z1);
}

NurbsSurface cone(const Vec3& base, double r0, double r1, double z0, double z1) {
  checkFinite(base, "cone", "base");
  if (!std::isfinite(r0) || !std::isfinite(r1) || r0 < 0.0 || r1 < 0.0 || !(r0 + r1 > 0.0))
    throw InputError("cone: radii " + num(r0) + ", " + num(r1) + " must be >= 0 and not both 0");
  if (!std::isfinite(z0) || !std::isfinite(z1) || !(z1 > z0))
    throw InputError("cone: height range [" + num(z0) + ", " + num(z1) + "] is empty");
  const NurbsCurve3 line =
      lineSegment(base + Vec3(r0, 0.0, z0), base + Vec3(r1, 0.0, z1)).reparametrized(z0, z1);
  return revolve(line, base, Vec3::UnitZ());
}

NurbsSurface extrude(const NurbsCurve3& curve, const Vec3& direction) {
  if (curve.empty()) throw InputError("extrude: empty curve");
  checkFinite(direction, "extrude", "direction");
  if (!(direction.norm() > 0.0)) throw InputError("extrude: zero direction");
  const int nU = curve.poleCount();
  std::vector<Vec4> h(static_cast<std::size_t>(nU) * 2);
  for (int i = 0; i < nU; ++i) {
    const Vec4& c = curve.homogeneousPoles()[i];
    h[2 * i] = c;
    h[2 * i + 1] << c.head<3>() + c[3] * direction, c[3];
  }
  return NurbsSurface::fromHomogeneous(curve.degree(), 1, curve.knots(), {0.0, 0.0, 1.0, 1.0}, nU, 2, std::move(h));
}

NurbsSurface ruled(const NurbsCurve3& a, const NurbsCurve3& b) {
  if (a.empty() || b.empty()) throw InputError("ruled: empty curve");
  const std::vector<NurbsCurve3> c = makeCompatible({a, b});
  const int nU = c[0].poleCount();
  std::vector<Vec4> h(static_cast<std::size_t>(nU) * 2);
  for (int i = 0; i < nU; ++i) {
    h[2 * i] = c[0].homogeneousPoles()[i];
    h[2 * i + 1] = c[1].homogeneousPoles()[i];
  }
  return NurbsSurface::fromHomogeneous(c[0].degree(), 1, c[0].knots(), {0.0, 0.0, 1.0, 1.0}, nU, 2, std::move(h));
}

NurbsSurface loft(const std::vector<NurbsCurve3>& sections, int degreeV) {
  const int K = static_cast<int>(sections.size());
  if (K < 2) throw InputError("loft: needs at least two sections, got " + std::to_string(K));
  if (degreeV < 1 || degreeV > K - 1)
    throw InputError("loft: degree " + std::to_string(degreeV) + " outside 1.." + std::to_string(K - 1) + " for " +
                     std::to_string(K) + " sections");
  for (int k = 0; k < K; ++k)
    if (sections[k].empty()) throw InputError("loft: section " + std::to_string(k) + " is empty");
  const std::vector<NurbsCurve3> c = makeCompatible(sections);
  const int nU = c[0].poleCount();
  std::vector<double> t(K);
  for (int k = 0; k < K; ++k) t[k] = double(k) / double(K - 1);
  const std::vector<double> kv = averagedKnots(t, degreeV);
  // Each pole column (all four homogeneous coordinates) interpolated at once.
  Eigen::MatrixXd Q(K, 4 * nU);
  for (int k = 0; k < K; ++k)
    for (int i = 0; i < nU; ++i) Q.block<1, 4>(k, 4 * i) = c[k].homogeneousPoles()[i].transpose();
  const Eigen::MatrixXd P = interpolatePoles(kv, degreeV, t, Q);
  std::vector<Vec4> h(static_cast<std::size_t>(nU) * K);
  for (int i = 0; i < nU; ++i)
    for (int l = 0; l < K; ++l) {
      const Vec4 v = P.block<1, 4>(l, 4 * i).transpose();
      if (!v.allFinite() || !(v[3] > 0.0))
        throw InputError("loft: interpolated weight " + num(v[3]) + " at pole (" + std::to_string(i) + ", " +
                         std::to_string(l) + ") is not positive (the sections' weights differ too much)");
      h[static_cast<std::size_t>(i) * K + l] = v;
    }
  return NurbsSurface::fromHomogeneous(c[0].degree(), degreeV, c[0].knots(), kv, nU, K, std::move(h));
}

NurbsSurface bilinear(const Vec3& p00, const Vec3& p10, const Vec3& p01, const Vec3& p11) {
  return NurbsSurface(1, 1, {0.0, 0.0, 1.0, 1.0}, {0.0, 0.0, 1.0, 1.0}, 2, 2, {p00, p01, p10, p11});
}

NurbsSurface saddle(double a) {
  if (!std::isfinite(a)) throw InputError("saddle: coefficient is not finite");
  // Cubic Bernstein coefficients on [-1, 1] of x (-1, -1/3, 1/3, 1) and of
  // x^2 (1, -1/3, -1/3, 1), from the blossoms of t -> 2t - 1 and its square.
  const double X[4] = {-1.0, -1.0 / 3.0, 1.0 / 3.0, 1.0};
  const double Q[4] = {1.0, -1.0 / 3.0, -1.0 / 3.0, 1.0};
  std::vector<Vec3> poles;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) poles.emplace_back(X[i], X[j], a * (Q[i] - Q[j]));
  const std::vector<double> k = {-1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0, 1.0};
  return NurbsSurface(3, 3, k, k, 4, 4, poles);
}

std::vector<NurbsCurve3> makeCompatible(const std::vector<NurbsCurve3>& curves) {
  if (curves.empty()) return {};
  const auto [lo, hi] = curves.front().domain();
  int degree = 0;
  std::vector<NurbsCurve3> c;
  c.reserve(curves.size());
  for (std::size_t k = 0; k < curves.size(); ++k) {
    if (curves[k].empty()) throw InputError("makeCompatible: curve " + std::to_string(k) + " is empty");
    NurbsCurve3 x = clampEnds(curves[k]);
    const auto [a, b] = x.domain();
    if (a != lo || b != hi) x = x.reparametrized(lo, hi);
    degree = std::max(degree, x.degree());
    c.push_back(std::move(x));
  }
  for (NurbsCurve3& x : c) x = elevateDegree(x, degree - x.degree());
  // The union of the interior knots, each with its largest multiplicity.
  std::vector<double> merged;
  for (const NurbsCurve3& x : c) {
    std::vector<double> want;
    for (double t : x.knots())
      if (t > lo && t < hi) want.push_back(t);
    std::vector<double> u;
    std::set_union(merged.begin(), merged.end(), want.begin(), want.end(), std::back_inserter(u));
    merged = std::move(u);
  }
  for (NurbsCurve3& x : c) {
    std::vector<double> have;
    for (double t : x.knots())
      if (t > lo && t < hi) have.push_back(t);
    std::vector<double> missing;
    std::set_difference(merged.begin(), merged.end(), have.begin(), have.end(), std::back_inserter(missing));
    x = refine(x, missing);
  }
  return c;
}

}  // namespace silimp
