#include "nurbs/surface.hpp"

#include <algorithm>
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

// S and its derivatives from the homogeneous ones (MATH.md §2):
// S_u = (A_u - w_u S)/w, S_uu = (A_uu - 2 w_u S_u - w_uu S)/w, ...
inline SurfaceDerivs rationalize(const HDerivs& h, int order, bool rational) {
  SurfaceDerivs d;
  if (!rational) {
    d.p = h.a00.head<3>();
    d.su = h.a10.head<3>();
    d.sv = h.a01.head<3>();
    if (order >= 2) {
      d.suu = h.a20.head<3>();
      d.suv = h.a11.head<3>();
      d.svv = h.a02.head<3>();
    }
    return d;
  }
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
  return d;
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

SurfaceDerivs NurbsSurface::derivs(double u, double v, int order) const {
  order = std::clamp(order, 1, 2);
  const Domain dom = domain();
  u = clampTo(u, dom.u0, dom.u1);
  v = clampTo(v, dom.v0, dom.v1);
  BasisDerivs bu, bv;
  basisDerivs(ku_, pu_, findSpan(ku_, pu_, nu_, u), u, order, bu);
  basisDerivs(kv_, pv_, findSpan(kv_, pv_, nv_, v), v, order, bv);
  HDerivs h{Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero()};
  for (int i = 0; i <= pu_; ++i) {
    const Vec4* row = &hp_[static_cast<std::size_t>(bu.span - pu_ + i) * nv_ + (bv.span - pv_)];
    Vec4 t0 = Vec4::Zero(), t1 = Vec4::Zero(), t2 = Vec4::Zero();
    for (int j = 0; j <= pv_; ++j) {
      t0 += bv(0, j) * row[j];
      t1 += bv(1, j) * row[j];
      if (order >= 2) t2 += bv(2, j) * row[j];
    }
    h.a00 += bu(0, i) * t0;
    h.a10 += bu(1, i) * t0;
    h.a01 += bu(0, i) * t1;
    if (order >= 2) {
      h.a20 += bu(2, i) * t0;
      h.a11 += bu(1, i) * t1;
      h.a02 += bu(0, i) * t2;
    }
  }
  return rationalize(h, order, rational_);
}

Vec3 NurbsSurface::point(double u, double v) const {
  const Domain dom = domain();
  u = clampTo(u, dom.u0, dom.u1);
  v = clampTo(v, dom.v0, dom.v1);
  BasisDerivs bu, bv;
  basisDerivs(ku_, pu_, findSpan(ku_, pu_, nu_, u), u, 0, bu);
  basisDerivs(kv_, pv_, findSpan(kv_, pv_, nv_, v), v, 0, bv);
  Vec4 a = Vec4::Zero();
  for (int i = 0; i <= pu_; ++i) {
    const Vec4* row = &hp_[static_cast<std::size_t>(bu.span - pu_ + i) * nv_ + (bv.span - pv_)];
    Vec4 t = Vec4::Zero();
    for (int j = 0; j <= pv_; ++j) t += bv(0, j) * row[j];
    a += bu(0, i) * t;
  }
  return a.head<3>() / a[3];
}

void NurbsSurface::derivsGrid(std::span<const double> us, std::span<const double> vs, std::span<SurfaceDerivs> out,
                              int order) const {
  order = std::clamp(order, 1, 2);
  const std::size_t m = us.size();
  if (out.size() < m * vs.size()) throw std::invalid_argument("derivsGrid: output too small");
  if (m == 0 || vs.empty()) return;
  const Domain dom = domain();
  // Basis rows in u, computed once for the whole grid.
  std::vector<BasisDerivs> bu(m);
  int rowLo = nu_, rowHi = 0;
  for (std::size_t a = 0; a < m; ++a) {
    const double u = clampTo(us[a], dom.u0, dom.u1);
    basisDerivs(ku_, pu_, findSpan(ku_, pu_, nu_, u), u, order, bu[a]);
    rowLo = std::min(rowLo, bu[a].span - pu_);
    rowHi = std::max(rowHi, bu[a].span);
  }
  // For each v, contract every needed row of poles in v once:
  // R_i^(l) = sum_j N_j^(l)(v) P_ij, then per u only (p+1) terms remain.
  const int rows = rowHi - rowLo + 1;
  std::vector<Vec4> r0(rows), r1(rows), r2(order >= 2 ? rows : 0);
  for (std::size_t b = 0; b < vs.size(); ++b) {
    const double v = clampTo(vs[b], dom.v0, dom.v1);
    BasisDerivs bv;
    basisDerivs(kv_, pv_, findSpan(kv_, pv_, nv_, v), v, order, bv);
    for (int i = 0; i < rows; ++i) {
      const Vec4* row = &hp_[static_cast<std::size_t>(rowLo + i) * nv_ + (bv.span - pv_)];
      Vec4 t0 = Vec4::Zero(), t1 = Vec4::Zero(), t2 = Vec4::Zero();
      for (int j = 0; j <= pv_; ++j) {
        t0 += bv(0, j) * row[j];
        t1 += bv(1, j) * row[j];
        if (order >= 2) t2 += bv(2, j) * row[j];
      }
      r0[i] = t0;
      r1[i] = t1;
      if (order >= 2) r2[i] = t2;
    }
    SurfaceDerivs* dst = out.data() + b * m;
    for (std::size_t a = 0; a < m; ++a) {
      const BasisDerivs& B = bu[a];
      const int base = B.span - pu_ - rowLo;
      HDerivs h{Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero(), Vec4::Zero()};
      for (int i = 0; i <= pu_; ++i) {
        const Vec4& t0 = r0[base + i];
        const Vec4& t1 = r1[base + i];
        h.a00 += B(0, i) * t0;
        h.a10 += B(1, i) * t0;
        h.a01 += B(0, i) * t1;
        if (order >= 2) {
          h.a20 += B(2, i) * t0;
          h.a11 += B(1, i) * t1;
          h.a02 += B(0, i) * r2[base + i];
        }
      }
      dst[a] = rationalize(h, order, rational_);
    }
  }
}

Box3 NurbsSurface::bounds() const {
  Box3 b;
  for (const Vec4& h : hp_) b.add(Vec3(h.head<3>() / h[3]));
  return b;
}

NurbsSurface NurbsSurface::transformed(const Eigen::Affine3d& xf) const {
  NurbsSurface s = *this;
  for (Vec4& h : s.hp_) {
    const double w = h[3];
    h.head<3>() = xf.linear() * h.head<3>() + w * xf.translation();
  }
  return s;
}

}  // namespace silimp
