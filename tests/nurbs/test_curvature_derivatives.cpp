// Curvature derivatives (feature lines) against independent truth: Euler's
// formula for the radial curvature, closed forms on the torus, and central
// differences of the principal and radial curvatures over surface families.
#include <gtest/gtest.h>

#include <cmath>

#include "families.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/curvature_derivatives.hpp"

namespace silimp {
namespace {

using test::Family;

// k_r at (u, v) from curvature() alone: Euler's formula with the angle
// between w and the first principal direction.
double eulerRadial(const NurbsSurface& s, double u, double v, const Vec3& towards, const std::optional<Vec3>& eye) {
  const SurfaceDerivs d = s.derivs(u, v);
  const Vec3 n = normalFrame(d).n;
  const Vec3 view = eye ? Vec3((*eye - d.p).normalized()) : towards;
  const Vec3 w = view - view.dot(n) * n;
  const Curvature c = curvature(d, n);
  const double cs = w.normalized().dot(c.t1.normalized());
  return c.k1 * cs * cs + c.k2 * (1.0 - cs * cs);
}

class CurvatureDerivativesTest : public testing::TestWithParam<Family> {};

TEST_P(CurvatureDerivativesTest, PrincipalGradientsMatchDifferences) {
  const NurbsSurface s = GetParam().make();
  const Domain d = s.domain();
  Rng rng(5);
  int compared = 0;
  for (int k = 0; k < 200 && compared < 60; ++k) {
    const double u = rng.uniform(d.u0 + 0.05 * d.width(), d.u1 - 0.05 * d.width());
    const double v = rng.uniform(d.v0 + 0.05 * d.height(), d.v1 - 0.05 * d.height());
    const CurvatureDerivatives cd = curvatureDerivatives(s.jet3(u, v));
    if (!cd.valid) continue;
    // Away from near-umbilics, where the curvatures bend too sharply for differences.
    const double ks = std::max({std::abs(cd.c.k1), std::abs(cd.c.k2), 1e-3 / s.bounds().diagonal()});
    if (cd.c.k1 - cd.c.k2 < 1e-2 * ks) continue;
    const double h = 1e-6;
    const auto at = [&](double a, double b) { return curvature(s.derivs(a, b), normalFrame(s.derivs(a, b)).n); };
    const Curvature pu = at(u + h * d.width(), v), mu = at(u - h * d.width(), v);
    const Curvature pv = at(u, v + h * d.height()), mv = at(u, v - h * d.height());
    const Vec2 g1((pu.k1 - mu.k1) / (2 * h * d.width()), (pv.k1 - mv.k1) / (2 * h * d.height()));
    const Vec2 g2((pu.k2 - mu.k2) / (2 * h * d.width()), (pv.k2 - mv.k2) / (2 * h * d.height()));
    const double gs = std::max({g1.norm(), g2.norm(), ks / std::max(d.width(), d.height())});
    EXPECT_LE((cd.gradK1 - g1).norm(), 1e-4 * gs) << u << " " << v;
    EXPECT_LE((cd.gradK2 - g2).norm(), 1e-4 * gs) << u << " " << v;
    EXPECT_NEAR(cd.dk1, cd.gradK1.dot(cd.c.dir1), 1e-12 * gs);
    ++compared;
  }
  // The sphere is umbilic everywhere: its principal curvatures have no gradient.
  if (GetParam().name == "sphere")
    EXPECT_EQ(compared, 0);
  else
    EXPECT_GT(compared, 10);
}

TEST_P(CurvatureDerivativesTest, RadialCurvatureMatchesEulerAndDifferences) {
  const NurbsSurface s = GetParam().make();
  const Domain d = s.domain();
  const Box3 box = s.bounds();
  const Vec3 towards = Vec3(0.3, -0.5, 0.8).normalized();
  const std::optional<Vec3> eyes[2] = {std::nullopt, box.center() + 3.0 * box.diagonal() * Vec3(0.6, 0.2, 0.77)};
  Rng rng(9);
  int compared = 0;
  for (const std::optional<Vec3>& eye : eyes)
    for (int k = 0; k < 200; ++k) {
      const double u = rng.uniform(d.u0 + 0.05 * d.width(), d.u1 - 0.05 * d.width());
      const double v = rng.uniform(d.v0 + 0.05 * d.height(), d.v1 - 0.05 * d.height());
      const RadialCurvature r = radialCurvature(s.jet3(u, v), towards, eye);
      if (!r.valid || r.wNorm < 0.1) continue;
      const double ks = std::max(std::abs(r.kr), 1.0 / box.diagonal());
      EXPECT_NEAR(r.kr, eulerRadial(s, u, v, towards, eye), 1e-9 * ks) << u << " " << v;
      // D_w k_r: k_r differenced along w in parameters, the viewer fixed.
      const double h = 1e-6 * std::max(d.width(), d.height()) / r.w.norm();
      const double kp = eulerRadial(s, u + h * r.w.x(), v + h * r.w.y(), towards, eye);
      const double km = eulerRadial(s, u - h * r.w.x(), v - h * r.w.y(), towards, eye);
      const double fd = (kp - km) / (2.0 * h);
      EXPECT_NEAR(r.dwkr, fd, 1e-4 * std::max(std::abs(fd), ks / box.diagonal())) << u << " " << v;
      // Its gradient, both ways.
      const double hu = 1e-6 * d.width(), hv = 1e-6 * d.height();
      const Vec2 grad((eulerRadial(s, u + hu, v, towards, eye) - eulerRadial(s, u - hu, v, towards, eye)) / (2 * hu),
                      (eulerRadial(s, u, v + hv, towards, eye) - eulerRadial(s, u, v - hv, towards, eye)) / (2 * hv));
      EXPECT_LE((r.gradKr - grad).norm(), 1e-4 * std::max(grad.norm(), ks / std::max(d.width(), d.height())));
      ++compared;
    }
  EXPECT_GT(compared, 40);
}

INSTANTIATE_TEST_SUITE_P(Families, CurvatureDerivativesTest, testing::ValuesIn(test::allFamilies()),
                         [](const testing::TestParamInfo<Family>& i) { return i.param.name; });

// A torus (R, r) about z: along the meridian k = -1/r (outward normal, so
// negative) is constant; along the parallel k = -cos(lat) / (R + r cos lat)
// varies with latitude only, so its derivative along its own direction (the
// parallel) is zero, and the meridian curvature's along the meridian too.
TEST(CurvatureDerivatives, TorusClosedForm) {
  const double R = 3.0, r = 1.0;
  const NurbsSurface s = torus(Vec3::Zero(), R, r);
  Rng rng(3);
  for (int k = 0; k < 100; ++k) {
    const double u = rng.uniform(0.1, 6.2), v = rng.uniform(0.1, 6.2);
    const CurvatureDerivatives cd = curvatureDerivatives(s.jet3(u, v));
    ASSERT_TRUE(cd.valid);
    EXPECT_NEAR(cd.dk1, 0.0, 1e-9);
    EXPECT_NEAR(cd.dk2, 0.0, 1e-9);
    const double lat = arcAngleAt(0.0, 2.0 * M_PI, v);
    const double kp = -std::cos(lat) / (R + r * std::cos(lat));
    const double lo = std::min(kp, -1.0 / r), hi = std::max(kp, -1.0 / r);
    EXPECT_NEAR(cd.c.k1, hi, 1e-10);
    EXPECT_NEAR(cd.c.k2, lo, 1e-10);
  }
}

}  // namespace
}  // namespace silimp
