#include "importance/surface_importance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "importance/spherical.hpp"

namespace silimp {
namespace {

constexpr double kHemisphereEps = 1e-12;

// A direction c with p.c > 0 for every p, or false. The perceptron's
// unnormalised update c += p_worst: when some unit u has p.u >= g > 0 for
// every unit p, it stops after at most about (1 + n) / g^2 updates from the
// normalised sum of n points (the classical bound, c.u growing by g per
// update while |c|^2 grows by at most 1). Normalising c between updates, as
// this once did, breaks that bound and can cycle. Giving up (after kMaxUpdates)
// means g below about 0.01 to 0.03 (4 to 16 points), or no hemisphere at all:
// no cap narrower than 90 degrees - g then holds the set, so its hull's
// perimeter is within about 4 g of 2 pi, and the probability it gives (1)
// within about 0.6 g of the truth.
constexpr int kMaxUpdates = 20000;

bool hemisphereCentre(std::span<const Vec3> p, Vec3& c) {
  c = Vec3::Zero();
  for (const Vec3& q : p) c += q;
  if (!(c.norm() > 1e-300)) c = p[0];
  for (int iter = 0; iter < kMaxUpdates; ++iter) {
    const double len = c.norm();
    if (!(len > 1e-300)) return false;
    std::size_t worst = 0;
    double low = c.dot(p[0]);
    for (std::size_t k = 1; k < p.size(); ++k) {
      const double d = c.dot(p[k]);
      if (d < low) low = d, worst = k;
    }
    if (low > kHemisphereEps * len) {
      c /= len;
      return true;
    }
    c += p[worst];
  }
  return false;
}

double cross2(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain over the points idx refers to; the hull's vertex
// indices, counter-clockwise, collinear points dropped, are written to hull.
template <class IdxVec>
std::size_t convexHull2(const Vec2* q, IdxVec& idx, std::size_t n, IdxVec& hull) {
  std::sort(idx.begin(), idx.begin() + n,
            [q](int a, int b) { return q[a].x() < q[b].x() || (q[a].x() == q[b].x() && q[a].y() < q[b].y()); });
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {  // lower hull
    while (k >= 2 && cross2(q[hull[k - 2]], q[hull[k - 1]], q[idx[i]]) <= 0.0) --k;
    hull[k++] = idx[i];
  }
  for (std::size_t i = n - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross2(q[hull[k - 2]], q[hull[k - 1]], q[idx[i]]) <= 0.0) --k;
    hull[k++] = idx[i];
  }
  if (k > 1) --k;  // the last point repeats the first
  // All points equal: the chain holds copies of one point.
  if (k == 2 && q[hull[0]] == q[hull[1]]) k = 1;
  return k;
}

template <class Vec2Buf, class IdxBuf>
double hullPerimeter(std::span<const Vec3> p, const Vec3& c, Vec2Buf& q, IdxBuf& idx, IdxBuf& hull) {
  const std::size_t n = p.size();
  const Vec3 e1 = anyOrthogonal(c), e2 = c.cross(e1);
  for (std::size_t k = 0; k < n; ++k) {
    const double w = 1.0 / p[k].dot(c);
    q[k] = Vec2(p[k].dot(e1) * w, p[k].dot(e2) * w);
    idx[k] = static_cast<int>(k);
  }
  const std::size_t m = convexHull2(q.data(), idx, n, hull);
  if (m < 2) return 0.0;
  double perimeter = 0.0;
  for (std::size_t i = 0; i < m; ++i) perimeter += arcLength(p[hull[i]], p[hull[(i + 1) % m]]);
  return perimeter;  // m == 2: there and back, twice the segment
}

}  // namespace

namespace {

// Four points in cyclic order (a cell's corners) that form a convex
// spherical quadrilateral: the hull is the quadrilateral itself. Convex iff
// the four turns det(p_k, p_k+1, p_k+2) have one strict sign (the gnomonic
// projection keeps orientation inside the hemisphere of the points' sum).
// False when that does not hold (the general hull decides then).
bool convexQuadPerimeter(std::span<const Vec3> p, double& perimeter) {
  const Vec3 s = p[0] + p[1] + p[2] + p[3];
  for (int k = 0; k < 4; ++k)
    if (!(p[k].dot(s) > 0.0)) return false;
  int positive = 0, negative = 0;
  for (int k = 0; k < 4; ++k) {
    const double d = p[k].cross(p[(k + 1) & 3]).dot(p[(k + 2) & 3]);
    positive += d > 0.0;
    negative += d < 0.0;
  }
  if (positive != 4 && negative != 4) return false;
  perimeter = arcLength(p[0], p[1]) + arcLength(p[1], p[2]) + arcLength(p[2], p[3]) + arcLength(p[3], p[0]);
  return true;
}

}  // namespace

double sphericalHullPerimeter(std::span<const Vec3> p, bool* inHemisphere) {
  if (inHemisphere) *inHemisphere = true;
  if (p.size() < 2) return 0.0;
  double quad = 0.0;
  if (p.size() == 4 && convexQuadPerimeter(p, quad)) return quad;
  Vec3 c;
  if (!hemisphereCentre(p, c)) {
    if (inHemisphere) *inHemisphere = false;
    return 2.0 * M_PI;
  }
  if (p.size() <= 16) {
    std::array<Vec2, 16> q;
    std::array<int, 33> idx, hull;
    return hullPerimeter(p, c, q, idx, hull);
  }
  std::vector<Vec2> q(p.size());
  std::vector<int> idx(p.size()), hull(2 * p.size() + 1);
  return hullPerimeter(p, c, q, idx, hull);
}

double exactCellProbability(std::span<const Vec3> cornerNormals, bool* inHemisphere) {
  bool in = true;
  const double perimeter = sphericalHullPerimeter(cornerNormals, &in);
  if (inHemisphere) *inHemisphere = in;
  if (!in) return 1.0;
  return std::min(1.0, perimeter / (2.0 * M_PI));
}

double intrinsicDensity(double k1, double k2) {
  double a = std::abs(k1), b = std::abs(k2);
  if (a < b) std::swap(a, b);
  if (!(a > 0.0) || !std::isfinite(a)) return 0.0;
  b /= a;                         // semi-axes 1 and b: perimeter 4 E(sqrt(1 - b^2))
  if (b == 0.0) return a / M_PI;  // E(1) = 1 (a cylinder)
  // E(m) = K(m) (1 - sum_n 2^(n-1) c_n^2) with the AGM of (1, b), c_0^2 = m.
  double x = 1.0, y = b, sum = 0.5 * (1.0 - b * b), scale = 0.5;
  for (int n = 0; n < 64; ++n) {
    // Converged (x and y may stay an ulp apart for ever): what is left adds
    // less than 1e-29 to the sum.
    const double c = 0.5 * (x - y);
    if (c <= 1e-15 * x) break;
    scale *= 2.0;
    sum += scale * c * c;
    const double xn = 0.5 * (x + y);
    y = std::sqrt(x * y);
    x = xn;
  }
  const double E = (0.5 * M_PI / x) * (1.0 - sum);
  return a * E / M_PI;
}

double intrinsicDensity(const Curvature& c) { return intrinsicDensity(c.k1, c.k2); }

Vec2 principalCurvatures(const SurfaceDerivs& d, const Vec3& n) {
  const double E = d.su.dot(d.su), F = d.su.dot(d.sv), G = d.sv.dot(d.sv);
  const double L = d.suu.dot(n), M = d.suv.dot(n), N = d.svv.dot(n);
  const double det = E * G - F * F;
  if (!(det > 0.0)) return Vec2::Zero();
  // Shape operator W = I^-1 II; eigenvalues H +- sqrt(((W11 - W22)/2)^2 + W12 W21).
  const double w11 = (G * L - F * M) / det, w12 = (G * M - F * N) / det;
  const double w21 = (E * M - F * L) / det, w22 = (E * N - F * M) / det;
  const double H = 0.5 * (w11 + w22), half = 0.5 * (w11 - w22);
  const double r = std::sqrt(std::max(0.0, half * half + w12 * w21));
  return {H + r, H - r};
}

CellImportance cellImportance(const ParametricSurface& s, const Domain& cell) {
  const std::array<Vec3, 4> corners = {s.evaluate(cell.u0, cell.v0).f.n, s.evaluate(cell.u1, cell.v0).f.n,
                                       s.evaluate(cell.u1, cell.v1).f.n, s.evaluate(cell.u0, cell.v1).f.n};
  const Vec2 m = cell.center();
  const SurfacePoint sp = s.evaluate(m.x(), m.y());
  return cellImportance(s, m.x(), m.y(), sp.d, sp.f, cell.width(), cell.height(), corners,
                        kMapPaper | kMapExact | kMapIntrinsic);
}

}  // namespace silimp
