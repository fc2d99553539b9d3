// Analytic derivatives S_u .. S_vv and normal partials N_u, N_v against
// 6th-order central finite differences of point() and of the unit normal,
// and grid evaluation against point evaluation, on every family.
#include <gtest/gtest.h>

#include <cmath>

#include "families.hpp"
#include "nurbs/differential.hpp"

namespace silimp {
namespace {

using test::Family;

// f'(0) ~ sum c_k f(k h) / h, k = -3..3 (error O(h^6)).
constexpr double kD1[7] = {-1.0 / 60, 9.0 / 60, -45.0 / 60, 0.0, 45.0 / 60, -9.0 / 60, 1.0 / 60};
// f''(0) ~ sum c_k f(k h) / h^2.
constexpr double kD2[7] = {2.0 / 180, -27.0 / 180, 270.0 / 180, -490.0 / 180, 270.0 / 180, -27.0 / 180, 2.0 / 180};

template <class F>
Vec3 d1(F f, double h) {
  Vec3 s = Vec3::Zero();
  for (int k = -3; k <= 3; ++k)
    if (k != 0) s += kD1[k + 3] * f(k * h);
  return s / h;
}

template <class F>
Vec3 d2(F f, double h) {
  Vec3 s = Vec3::Zero();
  for (int k = -3; k <= 3; ++k) s += kD2[k + 3] * f(k * h);
  return s / (h * h);
}

class DerivativeTest : public testing::TestWithParam<Family> {};

// A sample point inside a span in both directions, with steps that keep the
// stencils inside the span (the surface is polynomial there).
struct Sample {
  double u, v, hu, hv;
};

std::vector<Sample> interiorSamples(const NurbsSurface& s, Rng& rng, int count) {
  std::vector<Sample> out;
  for (int i = 0; i < count; ++i) {
    const auto [u, lu] = test::insideSpan(rng, s.knotsU(), s.degreeU(), s.nU(), 0.2);
    const auto [v, lv] = test::insideSpan(rng, s.knotsV(), s.degreeV(), s.nV(), 0.2);
    out.push_back({u, v, 0.01 * lu, 0.01 * lv});
  }
  return out;
}

void expectClose(const Vec3& got, const Vec3& fd, double scale, const char* what, const Sample& p) {
  EXPECT_LE((got - fd).norm(), 1e-7 * std::max(got.norm(), scale))
      << what << " at (" << p.u << ", " << p.v << "): " << got.transpose() << " vs FD " << fd.transpose();
}

TEST_P(DerivativeTest, SurfaceDerivativesMatchFiniteDifferences) {
  const NurbsSurface s = GetParam().make();
  Rng rng(21);
  for (const Sample& p : interiorSamples(s, rng, 60)) {
    const SurfaceDerivs d = s.derivs(p.u, p.v, 2);
    auto P = [&](double du, double dv) { return s.point(p.u + du, p.v + dv); };
    const Vec3 su = d1([&](double h) { return P(h, 0); }, p.hu);
    const Vec3 sv = d1([&](double h) { return P(0, h); }, p.hv);
    const Vec3 suu = d2([&](double h) { return P(h, 0); }, p.hu);
    const Vec3 svv = d2([&](double h) { return P(0, h); }, p.hv);
    const Vec3 suv = d1([&](double a) { return d1([&](double b) { return P(a, b); }, p.hv); }, p.hu);
    // Scales: first and second derivatives in span-relative units.
    const double s1 = std::max(d.su.norm(), d.sv.norm());
    const double s2 = std::max({d.suu.norm(), d.svv.norm(), d.suv.norm(), s1 / (100 * std::min(p.hu, p.hv))});
    EXPECT_LE((d.p - P(0, 0)).norm(), 1e-14 * std::max(1.0, d.p.norm()));
    expectClose(d.su, su, s1, "S_u", p);
    expectClose(d.sv, sv, s1, "S_v", p);
    expectClose(d.suu, suu, s2, "S_uu", p);
    expectClose(d.svv, svv, s2, "S_vv", p);
    expectClose(d.suv, suv, s2, "S_uv", p);
    // Order 1 gives the same first derivatives and zero second ones.
    const SurfaceDerivs d1only = s.derivs(p.u, p.v, 1);
    EXPECT_LE((d1only.su - d.su).norm(), 1e-14 * s1);
    EXPECT_LE((d1only.sv - d.sv).norm(), 1e-14 * s1);
    EXPECT_EQ(d1only.suu, Vec3::Zero());
  }
}

TEST_P(DerivativeTest, NormalPartialsMatchFiniteDifferences) {
  const NurbsSurface s = GetParam().make();
  Rng rng(22);
  for (const Sample& p : interiorSamples(s, rng, 60)) {
    const SurfacePoint sp = s.evaluate(p.u, p.v);
    if (sp.f.degenerate) continue;
    // The normal from first derivatives only: a different code path.
    auto N = [&](double du, double dv) {
      const SurfaceDerivs d = s.derivs(p.u + du, p.v + dv, 1);
      return Vec3(d.su.cross(d.sv).normalized());
    };
    EXPECT_LE((sp.f.n - N(0, 0)).norm(), 1e-14);
    // N is not polynomial: smaller steps than for S keep the truncation error
    // (~h^6) well below the tolerance where N turns quickly.
    const Vec3 nu = d1([&](double h) { return N(h, 0); }, 0.2 * p.hu);
    const Vec3 nv = d1([&](double h) { return N(0, h); }, 0.2 * p.hv);
    const double scale = std::max({sp.f.nu.norm(), sp.f.nv.norm(), 1e-2 / std::max(p.hu, p.hv)});
    expectClose(sp.f.nu, nu, scale, "N_u", p);
    expectClose(sp.f.nv, nv, scale, "N_v", p);
    // N_u, N_v are tangent (N is unit).
    EXPECT_NEAR(sp.f.nu.dot(sp.f.n), 0.0, 1e-12 * std::max(1.0, sp.f.nu.norm()));
    EXPECT_NEAR(sp.f.nv.dot(sp.f.n), 0.0, 1e-12 * std::max(1.0, sp.f.nv.norm()));
  }
}

TEST_P(DerivativeTest, GridEqualsPointEvaluation) {
  const NurbsSurface s = GetParam().make();
  const Domain d = s.domain();
  Rng rng(23);
  // Ends, knots and random values, unsorted, some outside (clamped).
  std::vector<double> us = {d.u0, d.u1, d.u0 - 0.1, d.u1 + 0.1}, vs = {d.v1, d.v0};
  for (double k : s.knotsU()) us.push_back(k);
  for (double k : s.knotsV()) vs.push_back(k);
  for (int i = 0; i < 20; ++i) {
    us.push_back(rng.uniform(d.u0, d.u1));
    vs.push_back(rng.uniform(d.v0, d.v1));
  }
  for (int order : {1, 2}) {
    std::vector<SurfaceDerivs> grid(us.size() * vs.size());
    s.derivsGrid(us, vs, grid, order);
    for (std::size_t b = 0; b < vs.size(); ++b)
      for (std::size_t a = 0; a < us.size(); ++a) {
        const SurfaceDerivs& g = grid[b * us.size() + a];
        const SurfaceDerivs e = s.derivs(us[a], vs[b], order);
        const double scale = std::max({1.0, e.p.norm(), e.su.norm(), e.sv.norm(), e.suu.norm(), e.suv.norm(),
                                       e.svv.norm()});
        for (const auto& [x, y] : {std::pair{g.p, e.p}, {g.su, e.su}, {g.sv, e.sv}, {g.suu, e.suu}, {g.suv, e.suv},
                                   {g.svv, e.svv}})
          EXPECT_LE((x - y).norm(), 1e-14 * scale) << us[a] << " " << vs[b];
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Families, DerivativeTest, testing::ValuesIn(test::allFamilies()),
                         [](const testing::TestParamInfo<Family>& i) { return i.param.name; });

}  // namespace
}  // namespace silimp

namespace silimp {
namespace {

// Random first and second derivatives: tangents of length in [lo, hi],
// second derivatives of length in [0, hi].
SurfaceDerivs randomDerivs(Rng& rng, double lo, double hi) {
  SurfaceDerivs d;
  d.su = rng.direction() * rng.uniform(lo, hi);
  d.sv = rng.direction() * rng.uniform(lo, hi);
  d.suu = rng.direction() * rng.uniform(0, hi);
  d.suv = rng.direction() * rng.uniform(0, hi);
  d.svv = rng.direction() * rng.uniform(0, hi);
  return d;
}

// normalFrame is written out in scalars for speed: it must equal the
// vector formulas of docs/geometry.md to rounding.
TEST(NormalFrame, EqualsTheVectorFormulas) {
  Rng rng(24);
  for (int i = 0; i < 2000; ++i) {
    const SurfaceDerivs d = randomDerivs(rng, 0.1, 10);
    const NormalFrame f = normalFrame(d);
    const Vec3 n = d.su.cross(d.sv);
    if (isDegenerate(n.norm(), d.su.norm(), d.sv.norm())) {
      EXPECT_TRUE(f.degenerate);
      continue;
    }
    const Vec3 N = n.normalized();
    const Vec3 nu = d.suu.cross(d.sv) + d.su.cross(d.suv), nv = d.suv.cross(d.sv) + d.su.cross(d.svv);
    const Vec3 Nu = (nu - N.dot(nu) * N) / n.norm(), Nv = (nv - N.dot(nv) * N) / n.norm();
    ASSERT_FALSE(f.degenerate);
    EXPECT_NEAR(f.area, n.norm(), 1e-14 * n.norm());
    EXPECT_LE((f.n - N).norm(), 1e-15 * 4);
    EXPECT_LE((f.nu - Nu).norm(), 1e-13 * std::max(1.0, Nu.norm()));
    EXPECT_LE((f.nv - Nv).norm(), 1e-13 * std::max(1.0, Nv.norm()));
  }
  // Scaling S scales n by c^2 but leaves N, N_u, N_v alone: also where |n|^2
  // would under- or overflow (|n| ~ 1e-150, 1e150: the guarded branch).
  for (int i = 0; i < 200; ++i) {
    const SurfaceDerivs d = randomDerivs(rng, 0.5, 2);
    const NormalFrame f = normalFrame(d);
    if (f.degenerate) continue;
    for (double c : {1e-75, 1e75}) {
      SurfaceDerivs e = d;
      for (Vec3* x : {&e.su, &e.sv, &e.suu, &e.suv, &e.svv}) *x *= c;
      const NormalFrame g = normalFrame(e);
      ASSERT_FALSE(g.degenerate) << c;
      EXPECT_NEAR(g.area / (c * c), f.area, 1e-14 * f.area);
      EXPECT_LE((g.n - f.n).norm(), 1e-14);
      EXPECT_LE((g.nu - f.nu).norm(), 1e-13 * std::max(1.0, f.nu.norm()));
      EXPECT_LE((g.nv - f.nv).norm(), 1e-13 * std::max(1.0, f.nv.norm()));
    }
  }
  // Parallel tangents: degenerate, defaults kept, no NaN.
  SurfaceDerivs d;
  d.su = Vec3(1, 2, 3);
  d.sv = Vec3(2, 4, 6);
  const NormalFrame f = normalFrame(d);
  EXPECT_TRUE(f.degenerate);
  EXPECT_TRUE(f.n.allFinite() && f.nu.allFinite() && f.nv.allFinite());
}

}  // namespace
}  // namespace silimp
