#include "nurbs/refine.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "nurbs/knots.hpp"

namespace silimp {
namespace {

// Every algorithm below works on a B-spline in one direction whose "control
// points" are the rows of a matrix: (D+1)-vectors for a curve, whole rows or
// columns of a surface's homogeneous net for a surface. One code path for
// curves and both surface directions.
using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Spline1 {
  int p = 1;
  std::vector<double> U;
  Rows P;
};

std::string num(double x) { return std::to_string(x); }

// Last index k with U[k] <= t (t inside [U[p], U[n]]), so that t lies in
// [U[k], U[k+1]) or is the vector's end.
int spanAtOrBelow(const std::vector<double>& U, double t) {
  return static_cast<int>(std::upper_bound(U.begin(), U.end(), t) - U.begin()) - 1;
}

// Piegl & Tiller A5.1: insert t r times (multiplicity s before).
Spline1 insertKernel(const Spline1& in, double t, int r, const char* what) {
  const int p = in.p;
  const int np = static_cast<int>(in.P.rows()) - 1;
  const int mp = np + p + 1;
  const std::vector<double>& UP = in.U;
  if (!(t >= UP[p] && t <= UP[np + 1]))
    throw InputError(std::string(what) + ": knot " + num(t) + " outside the domain [" + num(UP[p]) + ", " +
                     num(UP[np + 1]) + "]");
  const int s = knotMultiplicity(UP, t);
  if (r < 0) throw InputError(std::string(what) + ": negative insertion count " + std::to_string(r));
  if (r == 0) return in;
  if (r + s > p)
    throw InputError(std::string(what) + ": inserting knot " + num(t) + " " + std::to_string(r) +
                     " times would exceed the degree " + std::to_string(p) + " (multiplicity now " +
                     std::to_string(s) + ")");
  const int k = spanAtOrBelow(UP, t);
  if (k >= mp) throw InputError(std::string(what) + ": knot " + num(t) + " at the end of the knot vector");
  Spline1 out;
  out.p = p;
  out.U.resize(UP.size() + r);
  for (int i = 0; i <= k; ++i) out.U[i] = UP[i];
  for (int i = 1; i <= r; ++i) out.U[k + i] = t;
  for (int i = k + 1; i <= mp; ++i) out.U[i + r] = UP[i];
  out.P.resize(np + 1 + r, in.P.cols());
  for (int i = 0; i <= k - p; ++i) out.P.row(i) = in.P.row(i);
  for (int i = k - s; i <= np; ++i) out.P.row(i + r) = in.P.row(i);
  Rows R(p - s + 1, in.P.cols());
  for (int i = 0; i <= p - s; ++i) R.row(i) = in.P.row(k - p + i);
  int L = 0;
  for (int j = 1; j <= r; ++j) {
    L = k - p + j;
    for (int i = 0; i <= p - j - s; ++i) {
      const double alpha = (t - UP[L + i]) / (UP[i + k + 1] - UP[L + i]);
      R.row(i) = alpha * R.row(i + 1) + (1.0 - alpha) * R.row(i);
    }
    out.P.row(L) = R.row(0);
    out.P.row(k + r - j - s) = R.row(p - j - s);
  }
  for (int i = L + 1; i < k - s; ++i) out.P.row(i) = R.row(i - L);
  return out;
}

// Piegl & Tiller A5.4: insert all of X (sorted, inside the domain) at once.
// (With the published erratum fixed in the alpha denominator.)
Spline1 refineKernel(const Spline1& in, const std::vector<double>& X, const char* what) {
  if (X.empty()) return in;
  const int p = in.p;
  const int n = static_cast<int>(in.P.rows()) - 1;
  const int m = n + p + 1;
  const std::vector<double>& U = in.U;
  for (std::size_t j = 0; j < X.size(); ++j) {
    if (!(X[j] >= U[p] && X[j] <= U[n + 1]))
      throw InputError(std::string(what) + ": knot " + num(X[j]) + " outside the domain [" + num(U[p]) + ", " +
                       num(U[n + 1]) + "]");
    if (j > 0 && X[j] < X[j - 1]) throw InputError(std::string(what) + ": knots to insert are not sorted");
  }
  const int r = static_cast<int>(X.size()) - 1;
  // a: span of X[0]; b: first index past the span of X[r] (A2.1 semantics,
  // the last non-empty span for the domain's end).
  const int a = findSpan(U, p, n + 1, X[0]);
  const int b = findSpan(U, p, n + 1, X[r]) + 1;
  Spline1 out;
  out.p = p;
  out.U.assign(U.size() + X.size(), 0.0);
  out.P.resize(n + 1 + r + 1, in.P.cols());
  for (int j = 0; j <= a - p; ++j) out.P.row(j) = in.P.row(j);
  for (int j = b - 1; j <= n; ++j) out.P.row(j + r + 1) = in.P.row(j);
  for (int j = 0; j <= a; ++j) out.U[j] = U[j];
  for (int j = b + p; j <= m; ++j) out.U[j + r + 1] = U[j];
  int i = b + p - 1, k = b + p + r;
  for (int j = r; j >= 0; --j) {
    while (X[j] <= U[i] && i > a) {
      out.P.row(k - p - 1) = in.P.row(i - p - 1);
      out.U[k] = U[i];
      --k;
      --i;
    }
    out.P.row(k - p - 1) = out.P.row(k - p);
    for (int l = 1; l <= p; ++l) {
      const int ind = k - p + l;
      double alfa = out.U[k + l] - X[j];
      if (alfa == 0.0) {
        out.P.row(ind - 1) = out.P.row(ind);
      } else {
        alfa /= out.U[k + l] - U[i - p + l];  // the book's U[i-l+1] is a known erratum
        out.P.row(ind - 1) = alfa * out.P.row(ind - 1) + (1.0 - alfa) * out.P.row(ind);
      }
    }
    out.U[k] = X[j];
    --k;
  }
  return out;
}

// Raises both end knots to multiplicity p + 1 and drops what lies outside.
Spline1 clampKernel(const Spline1& in, const char* what) {
  const int p = in.p;
  if (isClamped(in.U, p)) return in;
  const int n = static_cast<int>(in.P.rows());
  const double lo = in.U[p], hi = in.U[n];
  Spline1 s = in;
  // Start: raise lo to multiplicity >= p. With exactly p copies from index f,
  // only basis function f - 1 is alive at lo: drop what comes before it and
  // make its first knot lo. With p + 1 copies, drop everything before f.
  {
    int mult = knotMultiplicity(s.U, lo);
    if (mult < p) s = insertKernel(s, lo, p - mult, what);
    mult = std::max(mult, p);
    const int f = static_cast<int>(std::lower_bound(s.U.begin(), s.U.end(), lo) - s.U.begin());
    const int drop = mult == p ? f - 1 : f;
    if (drop > 0) {
      s.U.erase(s.U.begin(), s.U.begin() + drop);
      s.P = Rows(s.P.bottomRows(s.P.rows() - drop));
    }
    s.U[0] = lo;
  }
  // End, mirrored.
  {
    int mult = knotMultiplicity(s.U, hi);
    if (mult < p) s = insertKernel(s, hi, p - mult, what);
    mult = std::max(mult, p);
    const int e = static_cast<int>(std::upper_bound(s.U.begin(), s.U.end(), hi) - s.U.begin()) - 1;
    const int after = static_cast<int>(s.U.size()) - 1 - e;  // knots after the last hi
    const int drop = mult == p ? after - 1 : after;
    if (drop > 0) {
      s.U.erase(s.U.end() - drop, s.U.end());
      s.P = Rows(s.P.topRows(s.P.rows() - drop));
    }
    s.U.back() = hi;
  }
  return s;
}

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * double(n - k + i) / double(i);
  return b;
}

// Piegl & Tiller A5.9 (clamped input): Bézier segments are extracted on the
// fly, elevated, and the interior knots removed again down to their
// original multiplicity plus t.
Spline1 elevateKernel(const Spline1& in, int t) {
  const int p = in.p;
  if (t == 0) return in;
  const int n = static_cast<int>(in.P.rows()) - 1;
  const int m = n + p + 1;
  const int ph = p + t, ph2 = ph / 2;
  const int dim = static_cast<int>(in.P.cols());
  const std::vector<double>& U = in.U;
  // Distinct interior knots bound the output size.
  int interior = 0;
  for (int i = p + 1; i <= n; ++i)
    if (U[i] != U[i - 1]) ++interior;
  const std::size_t maxPoles = static_cast<std::size_t>(n + 1 + t * (interior + 1));
  Rows Qw = Rows::Zero(static_cast<Eigen::Index>(maxPoles), dim);
  std::vector<double> Uh(maxPoles + ph + 1, 0.0);

  std::vector<std::vector<double>> bezalfs(ph + 1, std::vector<double>(p + 1, 0.0));
  bezalfs[0][0] = bezalfs[ph][p] = 1.0;
  for (int i = 1; i <= ph2; ++i) {
    const double inv = 1.0 / binomial(ph, i);
    const int mpi = std::min(p, i);
    for (int j = std::max(0, i - t); j <= mpi; ++j) bezalfs[i][j] = inv * binomial(p, j) * binomial(t, i - j);
  }
  for (int i = ph2 + 1; i <= ph - 1; ++i) {
    const int mpi = std::min(p, i);
    for (int j = std::max(0, i - t); j <= mpi; ++j) bezalfs[i][j] = bezalfs[ph - i][p - j];
  }
  Rows bpts(p + 1, dim), ebpts(ph + 1, dim), Nextbpts(std::max(p - 1, 1), dim);
  std::vector<double> alfs(std::max(p - 1, 1));
  int mh = ph, kind = ph + 1, r = -1, a = p, b = p + 1, cind = 1;
  double ua = U[0];
  Qw.row(0) = in.P.row(0);
  for (int i = 0; i <= ph; ++i) Uh[i] = ua;
  for (int i = 0; i <= p; ++i) bpts.row(i) = in.P.row(i);
  while (b < m) {
    int i = b;
    while (b < m && U[b] == U[b + 1]) ++b;
    const int mul = b - i + 1;
    mh += mul + t;
    const double ub = U[b];
    const int oldr = r;
    r = p - mul;
    const int lbz = oldr > 0 ? (oldr + 2) / 2 : 1;
    const int rbz = r > 0 ? ph - (r + 1) / 2 : ph;
    if (r > 0) {  // insert ub r times: the Bézier segment [ua, ub]
      const double numer = ub - ua;
      for (int k = p; k > mul; --k) alfs[k - mul - 1] = numer / (U[a + k] - ua);
      for (int j = 1; j <= r; ++j) {
        const int save = r - j, s = mul + j;
        for (int k = p; k >= s; --k) bpts.row(k) = alfs[k - s] * bpts.row(k) + (1.0 - alfs[k - s]) * bpts.row(k - 1);
        Nextbpts.row(save) = bpts.row(p);
      }
    }
    for (int ii = lbz; ii <= ph; ++ii) {  // degree-elevate the segment
      ebpts.row(ii).setZero();
      const int mpi = std::min(p, ii);
      for (int j = std::max(0, ii - t); j <= mpi; ++j) ebpts.row(ii) += bezalfs[ii][j] * bpts.row(j);
    }
    if (oldr > 1) {  // remove knot ua oldr - 1 times
      int first = kind - 2, last = kind;
      const double den = ub - ua;
      const double bet = (ub - Uh[kind - 1]) / den;
      for (int tr = 1; tr < oldr; ++tr) {
        int ii = first, j = last, kj = j - kind + 1;
        while (j - ii > tr) {
          if (ii < cind) {
            const double alf = (ub - Uh[ii]) / (ua - Uh[ii]);
            Qw.row(ii) = alf * Qw.row(ii) + (1.0 - alf) * Qw.row(ii - 1);
          }
          if (j >= lbz) {
            if (j - tr <= kind - ph + oldr) {
              const double gam = (ub - Uh[j - tr]) / den;
              ebpts.row(kj) = gam * ebpts.row(kj) + (1.0 - gam) * ebpts.row(kj + 1);
            } else {
              ebpts.row(kj) = bet * ebpts.row(kj) + (1.0 - bet) * ebpts.row(kj + 1);
            }
          }
          ++ii;
          --j;
          --kj;
        }
        --first;
        ++last;
      }
    }
    if (a != p)
      for (int ii = 0; ii < ph - oldr; ++ii) Uh[kind++] = ua;
    for (int j = lbz; j <= rbz; ++j) Qw.row(cind++) = ebpts.row(j);
    if (b < m) {
      for (int j = 0; j < r; ++j) bpts.row(j) = Nextbpts.row(j);
      for (int j = r; j <= p; ++j) bpts.row(j) = in.P.row(b - p + j);
      a = b;
      ++b;
      ua = ub;
    } else {
      for (int ii = 0; ii <= ph; ++ii) Uh[kind + ii] = ub;
    }
  }
  const int nh = mh - ph - 1;
  Spline1 out;
  out.p = ph;
  out.U.assign(Uh.begin(), Uh.begin() + (nh + ph + 2));
  out.P = Qw.topRows(nh + 1);
  return out;
}

// Knots to insert so that every interior knot reaches multiplicity p
// (Bézier form; the ends must be clamped already).
std::vector<double> bezierInsertions(const std::vector<double>& U, int p, int poles) {
  std::vector<double> X;
  const double lo = U[p], hi = U[poles];
  for (std::size_t i = p + 1; i < static_cast<std::size_t>(poles);) {
    std::size_t j = i;
    while (j < U.size() && U[j] == U[i]) ++j;
    if (U[i] > lo && U[i] < hi)
      for (int k = static_cast<int>(j - i); k < p; ++k) X.push_back(U[i]);
    i = j;
  }
  return X;
}

// Distinct breakpoints of a clamped Bézier-form knot vector.
std::vector<double> breaks(const std::vector<double>& U) {
  std::vector<double> b(U.begin(), U.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

// ---- conversions between splines and the row form ----

template <int D>
Spline1 fromCurve(const NurbsCurve<D>& c) {
  Spline1 s;
  s.p = c.degree();
  s.U = c.knots();
  s.P.resize(c.poleCount(), D + 1);
  for (int i = 0; i < c.poleCount(); ++i) s.P.row(i) = c.homogeneousPoles()[i].transpose();
  return s;
}

// `polynomial`: the source had unit weights, which stay exactly 1 (convex
// combinations of ones may round to 1 - ulp).
template <int D>
NurbsCurve<D> toCurve(const Spline1& s, bool polynomial) {
  std::vector<typename NurbsCurve<D>::HPoint> h(s.P.rows());
  for (Eigen::Index i = 0; i < s.P.rows(); ++i) {
    h[i] = s.P.row(i).transpose();
    if (polynomial) h[i][D] = 1.0;
  }
  return NurbsCurve<D>::fromHomogeneous(s.p, s.U, std::move(h));
}

// Along u: row i holds hp(i, 0..nV-1); along v: row j holds hp(0..nU-1, j).
Spline1 fromSurface(const NurbsSurface& s, bool alongU) {
  Spline1 r;
  const int nU = s.nU(), nV = s.nV();
  r.p = alongU ? s.degreeU() : s.degreeV();
  r.U = alongU ? s.knotsU() : s.knotsV();
  r.P.resize(alongU ? nU : nV, 4 * (alongU ? nV : nU));
  for (int i = 0; i < nU; ++i)
    for (int j = 0; j < nV; ++j) {
      const Vec4& h = s.hpole(i, j);
      if (alongU)
        r.P.block<1, 4>(i, 4 * j) = h.transpose();
      else
        r.P.block<1, 4>(j, 4 * i) = h.transpose();
    }
  return r;
}

NurbsSurface toSurface(const NurbsSurface& like, const Spline1& r, bool alongU) {
  const int nU = alongU ? static_cast<int>(r.P.rows()) : like.nU();
  const int nV = alongU ? like.nV() : static_cast<int>(r.P.rows());
  std::vector<Vec4> h(static_cast<std::size_t>(nU) * nV);
  for (int i = 0; i < nU; ++i)
    for (int j = 0; j < nV; ++j) {
      Vec4& x = h[static_cast<std::size_t>(i) * nV + j];
      x = alongU ? Vec4(r.P.block<1, 4>(i, 4 * j).transpose()) : Vec4(r.P.block<1, 4>(j, 4 * i).transpose());
      if (!like.rational()) x[3] = 1.0;  // unit weights stay exactly 1 (see toCurve)
    }
  NurbsSurface out = NurbsSurface::fromHomogeneous(alongU ? r.p : like.degreeU(), alongU ? like.degreeV() : r.p,
                                                   alongU ? r.U : like.knotsU(), alongU ? like.knotsV() : r.U, nU,
                                                   nV, std::move(h));
  out.setPeriodic(like.periodicU(), like.periodicV());
  return out;
}

// A piece of a Bézier-form spline: poles k*p .. k*p+p, knots of span k.
Spline1 bezierPiece(const Spline1& s, int k, double a, double b) {
  Spline1 piece;
  piece.p = s.p;
  piece.U.assign(s.p + 1, a);
  piece.U.insert(piece.U.end(), s.p + 1, b);
  piece.P = s.P.middleRows(static_cast<Eigen::Index>(k) * s.p, s.p + 1);
  return piece;
}

Spline1 toBezierForm(const Spline1& s, const char* what) {
  Spline1 c = clampKernel(s, what);
  return refineKernel(c, bezierInsertions(c.U, c.p, static_cast<int>(c.P.rows())), what);
}

}  // namespace

template <int D>
NurbsCurve<D> insertKnot(const NurbsCurve<D>& c, double t, int times) {
  return toCurve<D>(insertKernel(fromCurve(c), t, times, "insertKnot"), !c.rational());
}

NurbsSurface insertKnotU(const NurbsSurface& s, double u, int times) {
  return toSurface(s, insertKernel(fromSurface(s, true), u, times, "insertKnotU"), true);
}

NurbsSurface insertKnotV(const NurbsSurface& s, double v, int times) {
  return toSurface(s, insertKernel(fromSurface(s, false), v, times, "insertKnotV"), false);
}

template <int D>
NurbsCurve<D> refine(const NurbsCurve<D>& c, const std::vector<double>& ts) {
  return toCurve<D>(refineKernel(fromCurve(c), ts, "refine"), !c.rational());
}

NurbsSurface refineU(const NurbsSurface& s, const std::vector<double>& us) {
  return toSurface(s, refineKernel(fromSurface(s, true), us, "refineU"), true);
}

NurbsSurface refineV(const NurbsSurface& s, const std::vector<double>& vs) {
  return toSurface(s, refineKernel(fromSurface(s, false), vs, "refineV"), false);
}

template <int D>
NurbsCurve<D> clampEnds(const NurbsCurve<D>& c) {
  if (isClamped(c.knots(), c.degree())) return c;
  return toCurve<D>(clampKernel(fromCurve(c), "clampEnds"), !c.rational());
}

NurbsSurface clampEnds(const NurbsSurface& s) {
  NurbsSurface out = s;
  if (!isClamped(out.knotsU(), out.degreeU()))
    out = toSurface(out, clampKernel(fromSurface(out, true), "clampEnds"), true);
  if (!isClamped(out.knotsV(), out.degreeV()))
    out = toSurface(out, clampKernel(fromSurface(out, false), "clampEnds"), false);
  return out;
}

template <int D>
NurbsCurve<D> elevateDegree(const NurbsCurve<D>& c, int times) {
  if (times < 0) throw InputError("elevateDegree: negative count " + std::to_string(times));
  if (c.degree() + times > kMaxDegree)
    throw InputError("elevateDegree: degree " + std::to_string(c.degree() + times) + " above " +
                     std::to_string(kMaxDegree));
  if (times == 0) return c;
  return toCurve<D>(elevateKernel(clampKernel(fromCurve(c), "elevateDegree"), times), !c.rational());
}

std::vector<BezierPatch> bezierPatches(const NurbsSurface& s) {
  NurbsSurface b = toSurface(s, toBezierForm(fromSurface(s, true), "bezierPatches"), true);
  b = toSurface(b, toBezierForm(fromSurface(b, false), "bezierPatches"), false);
  const std::vector<double> bu = breaks(b.knotsU()), bv = breaks(b.knotsV());
  const int pu = b.degreeU(), pv = b.degreeV();
  std::vector<BezierPatch> out;
  out.reserve((bu.size() - 1) * (bv.size() - 1));
  for (std::size_t i = 0; i + 1 < bu.size(); ++i)
    for (std::size_t j = 0; j + 1 < bv.size(); ++j) {
      std::vector<Vec4> h(static_cast<std::size_t>(pu + 1) * (pv + 1));
      for (int a = 0; a <= pu; ++a)
        for (int c = 0; c <= pv; ++c)
          h[static_cast<std::size_t>(a) * (pv + 1) + c] = b.hpole(static_cast<int>(i) * pu + a, static_cast<int>(j) * pv + c);
      std::vector<double> ku(pu + 1, bu[i]), kv(pv + 1, bv[j]);
      ku.insert(ku.end(), pu + 1, bu[i + 1]);
      kv.insert(kv.end(), pv + 1, bv[j + 1]);
      BezierPatch patch;
      patch.patch = NurbsSurface::fromHomogeneous(pu, pv, std::move(ku), std::move(kv), pu + 1, pv + 1, std::move(h));
      patch.spanU = static_cast<int>(i);
      patch.spanV = static_cast<int>(j);
      out.push_back(std::move(patch));
    }
  return out;
}

template <int D>
std::vector<NurbsCurve<D>> bezierSegments(const NurbsCurve<D>& c) {
  const Spline1 b = toBezierForm(fromCurve(c), "bezierSegments");
  const std::vector<double> br = breaks(b.U);
  std::vector<NurbsCurve<D>> out;
  for (std::size_t k = 0; k + 1 < br.size(); ++k)
    out.push_back(toCurve<D>(bezierPiece(b, static_cast<int>(k), br[k], br[k + 1]), !c.rational()));
  return out;
}

template NurbsCurve<2> insertKnot(const NurbsCurve<2>&, double, int);
template NurbsCurve<3> insertKnot(const NurbsCurve<3>&, double, int);
template NurbsCurve<2> refine(const NurbsCurve<2>&, const std::vector<double>&);
template NurbsCurve<3> refine(const NurbsCurve<3>&, const std::vector<double>&);
template NurbsCurve<2> clampEnds(const NurbsCurve<2>&);
template NurbsCurve<3> clampEnds(const NurbsCurve<3>&);
template NurbsCurve<2> elevateDegree(const NurbsCurve<2>&, int);
template NurbsCurve<3> elevateDegree(const NurbsCurve<3>&, int);
template std::vector<NurbsCurve<2>> bezierSegments(const NurbsCurve<2>&);
template std::vector<NurbsCurve<3>> bezierSegments(const NurbsCurve<3>&);

}  // namespace silimp
