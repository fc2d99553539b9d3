#include "io/irit_nets.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "nurbs/knots.hpp"

namespace silimp {
namespace {

// The flat KVP vector continues the spacing of its domain's knots past both
// ends (periodicToFlatKnots of those knots gives it back): only then do the
// wrapped poles close the direction smoothly.
bool periodicSpacing(const std::vector<double>& flat, int degree, int distinctPoles) {
  const std::vector<double> period(flat.begin() + degree, flat.begin() + degree + distinctPoles + 1);
  const std::vector<double> expected = periodicToFlatKnots(period, degree);
  const double tol = 1e-12 * std::max(1.0, std::abs(period.back()) + std::abs(period.front()));
  for (std::size_t i = 0; i < flat.size(); ++i)
    if (std::abs(flat[i] - expected[i]) > tol) return false;
  return true;
}

// The first and last pole rows across direction u (alongU) or v coincide
// and S_u (S_v) agrees on both sides of that seam, to 1e-5 of its largest
// value there.
bool closesSmoothly(const NurbsSurface& s, bool alongU) {
  const int n = alongU ? s.nU() : s.nV(), m = alongU ? s.nV() : s.nU();
  double scale = 0.0;
  for (const Vec4& h : s.homogeneousPoles()) scale = std::max(scale, h.cwiseAbs().maxCoeff());
  for (int k = 0; k < m; ++k) {
    const Vec4& a = alongU ? s.hpole(0, k) : s.hpole(k, 0);
    const Vec4& b = alongU ? s.hpole(n - 1, k) : s.hpole(k, n - 1);
    if ((a - b).cwiseAbs().maxCoeff() > 1e-12 * scale) return false;
  }
  const Domain d = s.domain();
  const double lo = alongU ? d.u0 : d.v0, hi = alongU ? d.u1 : d.v1;
  const double a0 = alongU ? d.v0 : d.u0, a1 = alongU ? d.v1 : d.u1;
  const int samples = 4 * m + 1;
  std::vector<std::pair<Vec3, Vec3>> across;
  double largest = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double t = a0 + (a1 - a0) * k / (samples - 1);
    const SurfaceDerivs e0 = alongU ? s.derivs(lo, t, 1) : s.derivs(t, lo, 1);
    const SurfaceDerivs e1 = alongU ? s.derivs(hi, t, 1) : s.derivs(t, hi, 1);
    across.emplace_back(alongU ? e0.su : e0.sv, alongU ? e1.su : e1.sv);
    largest = std::max({largest, across.back().first.norm(), across.back().second.norm()});
  }
  for (const auto& [d0, d1] : across)
    if (!((d0 - d1).norm() <= 1e-5 * largest)) return false;
  return true;
}

}  // namespace

Vec4 IritNet::homogeneous(std::size_t k) const {
  const double* p = numbers.data() + k * static_cast<std::size_t>(type.numbers());
  Vec4 h(0.0, 0.0, 0.0, 1.0);
  if (type.rational) {
    h[3] = p[0];
    for (int c = 0; c < type.dims; ++c) h[c] = p[1 + c];
  } else {
    for (int c = 0; c < type.dims; ++c) h[c] = p[c];
  }
  return h;
}

std::vector<double> IritNet::flatKnots(int d) const {
  return knots[d].empty() ? clampedUniformKnots(degree(d), poles(d), 0.0, 1.0) : knots[d];
}

NurbsSurface buildSurface(const IritNet& net) {
  const int nu = net.poles(0), nv = net.poles(1);
  std::vector<Vec4> h(static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv));
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
      h[static_cast<std::size_t>(i) * nv + j] =
          net.homogeneous(static_cast<std::size_t>(j % net.count[1]) * net.count[0] + i % net.count[0]);
  NurbsSurface s = NurbsSurface::fromHomogeneous(net.degree(0), net.degree(1), net.flatKnots(0), net.flatKnots(1), nu,
                                                 nv, std::move(h));
  bool periodic[2];
  for (int d = 0; d < 2; ++d)
    periodic[d] =
        net.periodic[d] ? periodicSpacing(net.knots[d], net.degree(d), net.count[d]) : closesSmoothly(s, d == 0);
  s.setPeriodic(periodic[0], periodic[1]);
  return s;
}

NurbsCurve2 buildCurve(const IritNet& net) {
  const int n = net.poles(0);
  std::vector<Vec3> h(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec4 p = net.homogeneous(static_cast<std::size_t>(i % net.count[0]));
    h[static_cast<std::size_t>(i)] = Vec3(p[0], p[1], p[3]);  // (w u, w v, w)
  }
  return NurbsCurve2::fromHomogeneous(net.degree(0), net.flatKnots(0), std::move(h));
}

}  // namespace silimp
