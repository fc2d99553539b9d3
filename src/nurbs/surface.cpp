#include "nurbs/surface.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>

#include "core/error.hpp"
#include "nurbs/basis.hpp"
#include "nurbs/knots.hpp"

namespace silimp {
namespace {

// Homogeneous derivatives A^(k,l) = d^(k+l) A / du^k dv^l, k + l <= 2.
struct HDerivs {
  Vec4 a00, a10, a01, a20, a11, a02;
};

// S and its derivatives from the homogeneous ones (docs/geometry.md):
// S_u = (A_u - w_u S)/w, S_uu = (A_uu - 2 w_u S_u - w_uu S)/w, ...
// Always inlined, so that the grid kernel keeps everything in registers.
[[gnu::always_inline]] inline void rationalize(const HDerivs& h, int order, bool rational, SurfaceDerivs& d) {
  if (!rational) {
    d.p = h.a00.head<3>();
    d.su = h.a10.head<3>();
    d.sv = h.a01.head<3>();
    if (order >= 2) {
      d.suu = h.a20.head<3>();
      d.suv = h.a11.head<3>();
      d.svv = h.a02.head<3>();
    }
  } else {
    const double iw = 1.0 / h.a00[3];
    const double wu = h.a10[3], wv = h.a01[3];
    d.p = h.a00.head<3>() * iw;
    d.su = (h.a10.head<3>() - wu * d.p) * iw;
    d.sv = (h.a01.head<3>() - wv * d.p) * iw;
    if (order >= 2) {
      d.suu = (h.a20.head<3>() - 2.0 * wu * d.su - h.a20[3] * d.p) * iw;
      d.suv = (h.a11.head<3>() - wu * d.sv - wv * d.su - h.a11[3] * d.p) * iw;
      d.svv = (h.a02.head<3>() - 2.0 * wv * d.sv - h.a02[3] * d.p) * iw;
    }
  }
  if (order < 2) d.suu = d.suv = d.svv = Vec3::Zero();
}

inline double clampTo(double t, double a, double b) { return std::min(std::max(t, a), b); }

}  // namespace

NurbsSurface::NurbsSurface(int degreeU, int degreeV, std::vector<double> knotsU, std::vector<double> knotsV, int nU,
                           int nV, const std::vector<Vec3>& poles, const std::vector<double>& weights) {
  const std::size_t count = static_cast<std::size_t>(std::max(nU, 0)) * static_cast<std::size_t>(std::max(nV, 0));
  if (poles.size() != count)
    throw InputError("surface: " + std::to_string(poles.size()) + " poles, expected " + std::to_string(nU) + " x " +
                     std::to_string(nV));
  if (!weights.empty() && weights.size() != count)
    throw InputError("surface: " + std::to_string(weights.size()) + " weights for " + std::to_string(count) +
                     " poles");
  std::vector<Vec4> h(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    h[i] << poles[i] * w, w;
  }
  *this = fromHomogeneous(degreeU, degreeV, std::move(knotsU), std::move(knotsV), nU, nV, std::move(h));
}

NurbsSurface NurbsSurface::fromHomogeneous(int degreeU, int degreeV, std::vector<double> knotsU,
                                           std::vector<double> knotsV, int nU, int nV, std::vector<Vec4> hpoles) {
  validateKnots(knotsU, degreeU, nU, "surface u knots");
  validateKnots(knotsV, degreeV, nV, "surface v knots");
  if (hpoles.size() != static_cast<std::size_t>(nU) * static_cast<std::size_t>(nV))
    throw InputError("surface: pole count does not match " + std::to_string(nU) + " x " + std::to_string(nV));
  NurbsSurface s;
  s.pu_ = degreeU;
  s.pv_ = degreeV;
  s.nu_ = nU;
  s.nv_ = nV;
  s.ku_ = std::move(knotsU);
  s.kv_ = std::move(knotsV);
  for (std::size_t i = 0; i < hpoles.size(); ++i) {
    const double w = hpoles[i][3];
    const auto where = [&] { return " at pole (" + std::to_string(i / nV) + ", " + std::to_string(i % nV) + ")"; };
    if (!std::isfinite(w) || !(w > 0.0)) throw InputError("surface: weight " + std::to_string(w) + " <= 0" + where());
    if (!hpoles[i].allFinite()) throw InputError("surface: non-finite coordinate" + where());
    if (w != 1.0) s.rational_ = true;
  }
  s.hp_ = std::move(hpoles);
  return s;
}

namespace {

// A^(k,l) = sum_i N_i^(k)(u) sum_j N_j^(l)(v) P_ij over the (pu+1) x (pv+1)
// poles from (su - pu, sv - pv), the v sums per pole row first, with the
// basis entries from bu(k, i) and bv(k, j); the sums run in gridRow's order
// (so that grid and point agree to rounding). Accumulates in locals: the
// output could alias the poles as far as the compiler knows.
template <int PU, int PV, int ORDER, class BU, class BV>
[[gnu::always_inline]] inline void contract(const Vec4* hp, int nv, int pu, int pv, int su, int sv, BU bu, BV bv,
                                            HDerivs& out) {
  if constexpr (PU > 0) pu = PU;
  if constexpr (PV > 0) pv = PV;
  Vec4 a00 = Vec4::Zero(), a10 = Vec4::Zero(), a01 = Vec4::Zero();
  Vec4 a20 = Vec4::Zero(), a11 = Vec4::Zero(), a02 = Vec4::Zero();
  for (int i = 0; i <= pu; ++i) {
    const Vec4* row = hp + static_cast<std::size_t>(su - pu + i) * nv + (sv - pv);
    Vec4 t0 = Vec4::Zero(), t1 = Vec4::Zero(), t2 = Vec4::Zero();
    for (int j = 0; j <= pv; ++j) {
      t0 += bv(0, j) * row[j];
      if constexpr (ORDER >= 1) t1 += bv(1, j) * row[j];
      if constexpr (ORDER >= 2) t2 += bv(2, j) * row[j];
    }
    a00 += bu(0, i) * t0;
    if constexpr (ORDER >= 1) {
      a10 += bu(1, i) * t0;
      a01 += bu(0, i) * t1;
    }
    if constexpr (ORDER >= 2) {
      a20 += bu(2, i) * t0;
      a11 += bu(1, i) * t1;
      a02 += bu(0, i) * t2;
    }
  }
  out = HDerivs{a00, a10, a01, a20, a11, a02};
}

// One point for degrees known at compile time (PU, PV <= kFixedDegreeMax)
// or at run time (0): both bases on the stack (in paired lanes when the
// degrees agree), the contraction and the rational quotients (ORDER 0: the
// position only). With ORDER and the degrees fixed everything unrolls and
// stays in registers.
template <int PU, int PV, int ORDER>
void evalAt(const Vec4* hp, int nv, const double* ku, const double* kv, int pudyn, int pvdyn, int su, int sv,
            double u, double v, bool rational, SurfaceDerivs& out) {
  HDerivs h;
  if constexpr (PU > 0 && PU == PV) {
    constexpr int S = PU + 1;
    Lanes2 d[3 * S];
    basisFastPair<PU, ORDER>(ku, su, u, kv, sv, v, d);
    contract<PU, PV, ORDER>(
        hp, nv, PU, PV, su, sv, [&](int k, int i) { return d[k * S + i][0]; },
        [&](int k, int j) { return d[k * S + j][1]; }, h);
  } else {
    constexpr int SU = (PU > 0 ? PU : kMaxDegree) + 1, SV = (PV > 0 ? PV : kMaxDegree) + 1;
    double bu[3 * SU], bv[3 * SV];
    basisFast<PU, ORDER>(ku, pudyn, su, u, bu, SU);
    basisFast<PV, ORDER>(kv, pvdyn, sv, v, bv, SV);
    contract<PU, PV, ORDER>(
        hp, nv, pudyn, pvdyn, su, sv, [&](int k, int i) { return bu[k * SU + i]; },
        [&](int k, int j) { return bv[k * SV + j]; }, h);
  }
  if constexpr (ORDER == 0) {
    out.p = h.a00.head<3>() / h.a00[3];
  } else {
    rationalize(h, ORDER, rational, out);
  }
}

using EvalFn = void (*)(const Vec4*, int, const double*, const double*, int, int, int, int, double, double, bool,
                        SurfaceDerivs&);

// evalAt for the degrees (pu, pv): fixed where both are small.
template <int ORDER>
EvalFn evalFor(int pu, int pv) {
  constexpr int M = kFixedDegreeMax;
  static constexpr auto table = [] {
    std::array<EvalFn, M * M> t{};
    [&]<int... I>(std::integer_sequence<int, I...>) {
      ((t[I] = evalAt<I / M + 1, I % M + 1, ORDER>), ...);
    }(std::make_integer_sequence<int, M * M>{});
    return t;
  }();
  if (pu <= M && pv <= M) return table[(pu - 1) * M + (pv - 1)];
  return evalAt<0, 0, ORDER>;
}

}  // namespace

SurfaceDerivs NurbsSurface::derivs(double u, double v, int order) const {
  const Domain dom = domain();
  u = clampTo(u, dom.u0, dom.u1);
  v = clampTo(v, dom.v0, dom.v1);
  const int su = findSpan(ku_, pu_, nu_, u), sv = findSpan(kv_, pv_, nv_, v);
  SurfaceDerivs d;
  (order >= 2 ? evalFor<2>(pu_, pv_) : evalFor<1>(pu_, pv_))(hp_.data(), nv_, ku_.data(), kv_.data(), pu_, pv_, su,
                                                               sv, u, v, rational_, d);
  return d;
}

Vec3 NurbsSurface::point(double u, double v) const {
  const Domain dom = domain();
  u = clampTo(u, dom.u0, dom.u1);
  v = clampTo(v, dom.v0, dom.v1);
  const int su = findSpan(ku_, pu_, nu_, u), sv = findSpan(kv_, pv_, nv_, v);
  SurfaceDerivs d;
  evalFor<0>(pu_, pv_)(hp_.data(), nv_, ku_.data(), kv_.data(), pu_, pv_, su, sv, u, v, rational_, d);
  return d.p;
}

SurfaceJet3 NurbsSurface::jet3(double u, double v) const {
  const Domain dom = domain();
  u = clampTo(u, dom.u0, dom.u1);
  v = clampTo(v, dom.v0, dom.v1);
  const int su = findSpan(ku_, pu_, nu_, u), sv = findSpan(kv_, pv_, nv_, v);
  // Basis derivatives to order 3 (orders above the degree are zero).
  const int P = pu_ + 1, Q = pv_ + 1;
  double bu[4 * (kMaxDegree + 1)] = {}, bv[4 * (kMaxDegree + 1)] = {};
  basisDerivsAny(ku_, pu_, su, u, std::min(3, pu_), bu);
  basisDerivsAny(kv_, pv_, sv, v, std::min(3, pv_), bv);
  // Homogeneous A^(k,l) for k + l <= 3: a[k][l], of S - o with o the span's
  // first pole. The third-derivative sums cancel strongly (basis entries
  // ~ 1/span^3); on the poles' differences from o, each rounded once, their
  // rounding scales with the span's extent, not with the distance from the
  // origin.
  const Vec4& h0 = hp_[static_cast<std::size_t>(su - pu_) * nv_ + (sv - pv_)];
  const Vec3 o = h0.head<3>() / h0[3];
  Vec4 a[4][4];
  for (auto& row : a)
    for (Vec4& x : row) x = Vec4::Zero();
  for (int i = 0; i < P; ++i) {
    const Vec4* row = &hp_[static_cast<std::size_t>(su - pu_ + i) * nv_ + (sv - pv_)];
    Vec4 t[4] = {Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero()};
    for (int j = 0; j < Q; ++j) {
      const Vec4& h = row[j];
      Vec4 q;
      if (rational_)  // w P - w o in one rounding
        q << std::fma(-h[3], o.x(), h[0]), std::fma(-h[3], o.y(), h[1]), std::fma(-h[3], o.z(), h[2]), h[3];
      else
        q << h[0] - o.x(), h[1] - o.y(), h[2] - o.z(), 1.0;
      for (int l = 0; l < 4; ++l) t[l] += bv[l * Q + j] * q;
    }
    for (int k = 0; k < 4; ++k)
      for (int l = 0; k + l < 4; ++l) a[k][l] += bu[k * P + i] * t[l];
  }
  // S^(k,l) = (A^(k,l) - sum over (i,j) != (0,0) of C(k,i) C(l,j) w^(i,j) S^(k-i,l-j)) / w,
  // in increasing total order so that every S on the right is known.
  // Polynomial surfaces take A directly, as derivs() does: their w^(i,j) are
  // rounding noise, which the quotient would multiply by |S|.
  static constexpr double C[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  Vec3 S[4][4];
  const double w = a[0][0][3];
  for (int order = 0; order <= 3; ++order)
    for (int k = order; k >= 0; --k) {
      const int l = order - k;
      Vec3 x = a[k][l].head<3>();
      if (rational_) {
        for (int i = 0; i <= k; ++i)
          for (int j = 0; j <= l; ++j)
            if (i + j > 0) x -= C[k][i] * C[l][j] * a[i][j][3] * S[k - i][l - j];
        x /= w;
      }
      S[k][l] = x;
    }
  SurfaceJet3 r;
  r.d = {S[0][0] + o, S[1][0], S[0][1], S[2][0], S[1][1], S[0][2]};
  r.suuu = S[3][0];
  r.suuv = S[2][1];
  r.suvv = S[1][2];
  r.svvv = S[0][3];
  return r;
}

namespace {

// The per-point half of derivsGrid: with the v-contracted rows R (three
// Vec4 per pole row: orders 0, 1, 2 in v) and the packed u-basis B (orders
// 0..2, P values each), sum over the P pole rows. P, ORDER and RATIONAL are
// compile-time for the common cases so the loop unrolls and nothing leaves
// the registers before the final stores. The sums run in the same order as
// derivs(), so both agree to rounding.
template <int PC, int ORDER, bool RATIONAL>
void gridRow(int Pdyn, std::size_t m, const double* basis, const int* base, const Vec4* R, SurfaceDerivs* dst) {
  const int P = PC > 0 ? PC : Pdyn;
  for (std::size_t a = 0; a < m; ++a) {
    const double* B = basis + a * 3 * P;
    const Vec4* r = R + 3 * static_cast<std::size_t>(base[a]);
    HDerivs h{Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero()};
    for (int i = 0; i < P; ++i) {
      const Vec4& t0 = r[3 * i];
      const Vec4& t1 = r[3 * i + 1];
      h.a00 += B[i] * t0;
      h.a10 += B[P + i] * t0;
      h.a01 += B[i] * t1;
      if constexpr (ORDER >= 2) {
        h.a20 += B[2 * P + i] * t0;
        h.a11 += B[P + i] * t1;
        h.a02 += B[i] * r[3 * i + 2];
      }
    }
    rationalize(h, ORDER, RATIONAL, dst[a]);
  }
}

using GridRowFn = void (*)(int, std::size_t, const double*, const int*, const Vec4*, SurfaceDerivs*);

template <int ORDER, bool RATIONAL>
GridRowFn gridRowFor(int P) {
  switch (P) {
    case 2: return gridRow<2, ORDER, RATIONAL>;
    case 3: return gridRow<3, ORDER, RATIONAL>;
    case 4: return gridRow<4, ORDER, RATIONAL>;
    case 5: return gridRow<5, ORDER, RATIONAL>;
    case 6: return gridRow<6, ORDER, RATIONAL>;
    default: return gridRow<0, ORDER, RATIONAL>;
  }
}

}  // namespace

void NurbsSurface::derivsGrid(std::span<const double> us, std::span<const double> vs, std::span<SurfaceDerivs> out,
                              int order) const {
  order = std::clamp(order, 1, 2);
  const std::size_t m = us.size();
  if (out.size() < m * vs.size()) throw std::invalid_argument("derivsGrid: output too small");
  if (m == 0 || vs.empty()) return;
  const Domain dom = domain();
  const int P = pu_ + 1;
  // Basis rows in u, computed once for the whole grid and packed
  // (orders 0..2, P values each) so that a row of points reads them from L1.
  std::vector<double> basis(m * 3 * P);
  std::vector<int> base(m);
  int rowLo = nu_, rowHi = 0;
  {
    std::vector<int> spans(m);
    for (std::size_t a = 0; a < m; ++a) {
      const double u = clampTo(us[a], dom.u0, dom.u1);
      BasisDerivs bu;
      spans[a] = findSpan(ku_, pu_, nu_, u);
      basisDerivs(ku_, pu_, spans[a], u, order, bu);
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < P; ++i) basis[(a * 3 + k) * P + i] = k <= order ? bu(k, i) : 0.0;
      rowLo = std::min(rowLo, spans[a] - pu_);
      rowHi = std::max(rowHi, spans[a]);
    }
    for (std::size_t a = 0; a < m; ++a) base[a] = spans[a] - pu_ - rowLo;
  }
  // For each v, contract every needed row of poles in v once:
  // R_i^(l) = sum_j N_j^(l)(v) P_ij, then per u only P terms remain.
  const int rows = rowHi - rowLo + 1;
  std::vector<Vec4> R(3 * static_cast<std::size_t>(rows), Vec4::Zero());
  const GridRowFn row = order >= 2 ? (rational_ ? gridRowFor<2, true>(P) : gridRowFor<2, false>(P))
                                   : (rational_ ? gridRowFor<1, true>(P) : gridRowFor<1, false>(P));
  for (std::size_t b = 0; b < vs.size(); ++b) {
    const double v = clampTo(vs[b], dom.v0, dom.v1);
    BasisDerivs bv;
    basisDerivs(kv_, pv_, findSpan(kv_, pv_, nv_, v), v, order, bv);
    for (int i = 0; i < rows; ++i) {
      const Vec4* poles = &hp_[static_cast<std::size_t>(rowLo + i) * nv_ + (bv.span - pv_)];
      Vec4 t0 = Vec4::Zero(), t1 = Vec4::Zero(), t2 = Vec4::Zero();
      for (int j = 0; j <= pv_; ++j) {
        t0 += bv(0, j) * poles[j];
        t1 += bv(1, j) * poles[j];
        if (order >= 2) t2 += bv(2, j) * poles[j];
      }
      R[3 * i] = t0;
      R[3 * i + 1] = t1;
      R[3 * i + 2] = t2;
    }
    row(P, m, basis.data(), base.data(), R.data(), out.data() + b * m);
  }
}

Box3 NurbsSurface::bounds() const {
  Box3 b;
  for (const Vec4& h : hp_) b.add(Vec3(h.head<3>() / h[3]));
  return b;
}

namespace {

// The distinct knots strictly inside [lo, hi].
std::vector<double> innerKnots(const std::vector<double>& knots, double lo, double hi) {
  std::vector<double> out;
  for (double k : knots)
    if (k > lo && k < hi && (out.empty() || k > out.back())) out.push_back(k);
  return out;
}

// The distinct knots strictly inside [lo, hi] repeated at least `mult` times.
std::vector<double> multipleKnots(const std::vector<double>& knots, double lo, double hi, int mult) {
  std::vector<double> out;
  for (double k : innerKnots(knots, lo, hi))
    if (knotMultiplicity(knots, k) >= mult) out.push_back(k);
  return out;
}

}  // namespace

std::vector<double> NurbsSurface::breaksU() const { return innerKnots(ku_, ku_[pu_], ku_[nu_]); }
std::vector<double> NurbsSurface::breaksV() const { return innerKnots(kv_, kv_[pv_], kv_[nv_]); }
std::vector<double> NurbsSurface::kinksU() const { return multipleKnots(ku_, ku_[pu_], ku_[nu_], pu_); }
std::vector<double> NurbsSurface::kinksV() const { return multipleKnots(kv_, kv_[pv_], kv_[nv_], pv_); }

NurbsSurface NurbsSurface::transformed(const Eigen::Affine3d& xf) const {
  NurbsSurface s = *this;
  for (Vec4& h : s.hp_) {
    const double w = h[3];
    h.head<3>() = xf.linear() * h.head<3>() + w * xf.translation();
  }
  return s;
}

}  // namespace silimp
