#include "nurbs/bounds.hpp"

#include <algorithm>
#include <cmath>

#include "nurbs/knots.hpp"

namespace silimp {
namespace {

// Coefficients of a tensor-product Bernstein polynomial of bidegree (m, n):
// c[i * (n + 1) + j].
template <class T>
struct Bernstein {
  int m = 0, n = 0;
  std::vector<T> c;
  Bernstein(int m_, int n_, const T& zero) : m(m_), n(n_), c(static_cast<std::size_t>(m_ + 1) * (n_ + 1), zero) {}
  T& at(int i, int j) { return c[static_cast<std::size_t>(i) * (n + 1) + j]; }
  const T& at(int i, int j) const { return c[static_cast<std::size_t>(i) * (n + 1) + j]; }
};

double binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * double(n - k + i) / double(i);
  return b;
}

// Product of two Bernstein polynomials: degrees add, and
// B_i^m B_k^p = [C(m,i) C(p,k) / C(m+p,i+k)] B_{i+k}^{m+p} (in each
// variable). `op` multiplies coefficients (cross product, scalar times
// vector); the result is accumulated into `out`.
template <class A, class B, class R, class Op>
void addProduct(const Bernstein<A>& a, const Bernstein<B>& b, Bernstein<R>& out, Op op) {
  const int M = a.m + b.m, N = a.n + b.n;
  // The v factors once (they do not depend on i, k).
  std::vector<double> cvs(static_cast<std::size_t>(a.n + 1) * (b.n + 1));
  for (int j = 0; j <= a.n; ++j)
    for (int l = 0; l <= b.n; ++l) cvs[j * (b.n + 1) + l] = binomial(a.n, j) * binomial(b.n, l) / binomial(N, j + l);
  for (int i = 0; i <= a.m; ++i)
    for (int k = 0; k <= b.m; ++k) {
      const double cu = binomial(a.m, i) * binomial(b.m, k) / binomial(M, i + k);
      for (int j = 0; j <= a.n; ++j)
        for (int l = 0; l <= b.n; ++l)
          out.at(i + k, j + l) += (cu * cvs[j * (b.n + 1) + l]) * op(a.at(i, j), b.at(k, l));
    }
}

// Hodographs of a Bernstein polynomial (up to the positive factor
// degree / domain length, common to every term below).
template <class T>
Bernstein<T> diffU(const Bernstein<T>& a, const T& zero) {
  Bernstein<T> d(a.m - 1, a.n, zero);
  for (int i = 0; i < a.m; ++i)
    for (int j = 0; j <= a.n; ++j) d.at(i, j) = a.at(i + 1, j) - a.at(i, j);
  return d;
}
template <class T>
Bernstein<T> diffV(const Bernstein<T>& a, const T& zero) {
  Bernstein<T> d(a.m, a.n - 1, zero);
  for (int i = 0; i <= a.m; ++i)
    for (int j = 0; j < a.n; ++j) d.at(i, j) = a.at(i, j + 1) - a.at(i, j);
  return d;
}

// Control vectors of a polynomial multiple of S_u x S_v with a positive
// factor: the normal at every point is a non-negative combination of them.
// Polynomial patch: S_u x S_v itself, bidegree (2p-1, 2q-1). Rational patch
// S = A / w: w^3 S_u x S_v = w A_u x A_v + w_v A x A_u + w_u A_v x A,
// bidegree (3p-1, 3q-1). (The scale factors p/du, q/dv of the hodographs
// are the same in every term and positive, so they are dropped.)
std::vector<Vec3> normalControlVectors(const NurbsSurface& b) {
  const int p = b.degreeU(), q = b.degreeV();
  const Vec3 z3 = Vec3::Zero();
  Bernstein<Vec3> A(p, q, z3);
  Bernstein<double> w(p, q, 0.0);
  for (int i = 0; i <= p; ++i)
    for (int j = 0; j <= q; ++j) {
      A.at(i, j) = b.hpole(i, j).head<3>();
      w.at(i, j) = b.hpole(i, j)[3];
    }
  const auto cross = [](const Vec3& x, const Vec3& y) -> Vec3 { return x.cross(y); };
  const auto scale = [](double s, const Vec3& y) -> Vec3 { return s * y; };
  if (!b.rational()) {
    Bernstein<Vec3> n(2 * p - 1, 2 * q - 1, z3);
    addProduct(diffU(A, z3), diffV(A, z3), n, cross);
    return n.c;
  }
  const Bernstein<Vec3> Au = diffU(A, z3), Av = diffV(A, z3);
  const Bernstein<double> wu = diffU(w, 0.0), wv = diffV(w, 0.0);
  Bernstein<Vec3> AuAv(2 * p - 1, 2 * q - 1, z3), AAu(2 * p - 1, 2 * q, z3), AvA(2 * p, 2 * q - 1, z3);
  addProduct(Au, Av, AuAv, cross);
  addProduct(A, Au, AAu, cross);
  addProduct(Av, A, AvA, cross);
  Bernstein<Vec3> n(3 * p - 1, 3 * q - 1, z3);
  addProduct(w, AuAv, n, scale);
  addProduct(wv, AAu, n, scale);
  addProduct(wu, AvA, n, scale);
  return n.c;
}

// The smallest of a few candidate cones around non-negative combinations of
// `vs`: a cone of half-angle < 90 degrees is convex, so containing every
// control vector means containing every combination.
NormalCone coneAround(const std::vector<Vec3>& vs) {
  double maxLen = 0.0;
  for (const Vec3& v : vs) maxLen = std::max(maxLen, v.norm());
  NormalCone none;
  if (!(maxLen > 0.0) || !std::isfinite(maxLen)) return none;
  // Vectors that vanish to rounding add no direction (their share of the
  // combination is below rounding too).
  std::vector<Vec3> dirs;
  for (const Vec3& v : vs)
    if (v.norm() > 1e-14 * maxLen) dirs.push_back(v.normalized());
  Vec3 axis = Vec3::Zero();
  for (const Vec3& d : dirs) axis += d;
  if (!(axis.norm() > 1e-12 * double(dirs.size()))) return none;
  axis.normalize();
  // The smallest cosine to `ax` (at most 1) and the first direction at it.
  const Vec3* far = nullptr;
  auto spread = [&](const Vec3& ax) {
    double worst = ax.dot(dirs.front());
    far = &dirs.front();
    for (const Vec3& d : dirs)
      if (const double c = ax.dot(d); c < worst) worst = c, far = &d;
    return std::min(1.0, worst);
  };
  // Pull the axis towards the worst direction (a few Badoiu-Clarkson steps
  // on the sphere); keep the best axis seen.
  double best = spread(axis);
  Vec3 bestAxis = axis;
  for (int it = 1; it <= 24 && best > 0.0; ++it) {
    axis = (axis + (*far - axis) / double(it + 1)).normalized();
    const double s = spread(axis);
    if (s > best) {
      best = s;
      bestAxis = axis;
    }
  }
  if (!(best > 0.0)) return none;
  NormalCone cone;
  cone.axis = bestAxis;
  // A small margin for the rounding in the Bernstein products.
  cone.halfAngle = std::acos(std::min(1.0, best)) + 1e-9;
  if (cone.halfAngle >= 0.5 * M_PI) cone.halfAngle = M_PI;
  return cone;
}

bool clampedBezier(const NurbsSurface& s) {
  return s.isBezier() && isClamped(s.knotsU(), s.degreeU()) && isClamped(s.knotsV(), s.degreeV());
}

}  // namespace

bool NormalCone::maySilhouette(const Vec3& d) const {
  if (halfAngle >= 0.5 * M_PI) return true;
  const double len = d.norm();
  if (!(len > 0.0)) return true;
  // The great circle orthogonal to d lies at angle asin(|axis.d|) from the axis.
  const double toPlane = std::asin(std::min(1.0, std::abs(axis.dot(d)) / len));
  return toPlane <= halfAngle;
}

NormalCone normalCone(const NurbsSurface& bezierPatch) {
  if (clampedBezier(bezierPatch)) return coneAround(normalControlVectors(bezierPatch));
  // Not in Bézier form: one cone around the control vectors of all pieces.
  std::vector<Vec3> all;
  for (const BezierPatch& b : bezierPatches(bezierPatch)) {
    std::vector<Vec3> v = normalControlVectors(b.patch);
    double len = 0.0;  // each piece on its own scale, so that small pieces count
    for (const Vec3& x : v) len = std::max(len, x.norm());
    if (len > 0.0)
      for (Vec3& x : v) x /= len;
    all.insert(all.end(), v.begin(), v.end());
  }
  return coneAround(all);
}

std::vector<PatchBounds> NurbsSurface::patches() const { return patchBounds(*this); }

std::vector<PatchBounds> patchBounds(const NurbsSurface& s) {
  std::vector<PatchBounds> out;
  for (const BezierPatch& b : bezierPatches(s)) {
    PatchBounds pb;
    pb.domain = b.patch.domain();
    pb.box = b.patch.bounds();
    pb.cone = normalCone(b.patch);
    out.push_back(pb);
  }
  return out;
}

}  // namespace silimp
