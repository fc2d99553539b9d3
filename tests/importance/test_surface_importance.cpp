// Closed forms of Eq. 3, the exact cell value and the intrinsic density on
// spheres, planes, cylinders and tori (docs/importance.md), their behaviour under
// knot insertion and reparametrisation, and orientation independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_surfaces.hpp"
#include "core/rng.hpp"
#include "importance/surface_importance.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/refine.hpp"

namespace silimp {
namespace {

Domain cellAround(double u, double v, double du, double dv) { return {u - du / 2, u + du / 2, v - dv / 2, v + dv / 2}; }

class UnitSphereEq3 : public ::testing::TestWithParam<double> {};

TEST_P(UnitSphereEq3, MatchesCosVClosedForm) {
  const test::TrigSphere s(1.0);
  const double v = GetParam();
  for (double du : {0.3, 0.01})
    for (double dv : {0.2, 0.005}) {
      const CellImportance c = cellImportance(s, cellAround(1.0, v, du, dv));
      EXPECT_NEAR(c.paper, std::min(1.0, (std::cos(v) * du + dv) / M_PI), 1e-12) << "v " << v;
    }
}

INSTANTIATE_TEST_SUITE_P(Latitudes, UnitSphereEq3, ::testing::Values(-1.4, -0.6, 0.0, 0.5, 1.2, 1.5));

// sigma = 1 / (2 r) on spheres of any radius, NURBS or trigonometric, at any point.
class SphereDensity : public ::testing::TestWithParam<double> {};

TEST_P(SphereDensity, IsHalfTheInverseRadiusEverywhere) {
  const double r = GetParam();
  const NurbsSurface ns = sphere(Vec3(1, -2, 0.5), r);
  const test::TrigSphere ts(r);
  Rng rng(21);
  for (int i = 0; i < 20; ++i) {
    const double u = rng.uniform(0.0, 2 * M_PI), f = rng.uniform(0.02, 0.98);
    for (const ParametricSurface* s :
         {static_cast<const ParametricSurface*>(&ns), static_cast<const ParametricSurface*>(&ts)}) {
      const Domain D = s->domain();
      const double v = D.v0 + f * D.height();
      EXPECT_NEAR(cellImportance(*s, cellAround(u, v, 1e-3, 1e-3)).intrinsic, 0.5 / r, 1e-9 / r);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Radii, SphereDensity, ::testing::Values(0.25, 1.0, 7.5));

TEST(SurfaceImportance, NurbsSphereEq3FollowsTheChainRule) {
  // The NURBS sphere's u is not the longitude: |N_u| = cos(lat) dlon/du with
  // lon = arcAngleAt(0, 2pi, u); the derivative by a central difference of
  // arcAngleAt (a different code path from the surface evaluator).
  const NurbsSurface s = sphere(Vec3::Zero(), 3.0);
  Rng rng(22);
  for (int i = 0; i < 20; ++i) {
    const double u = rng.uniform(0.1, 6.1), v = rng.uniform(-1.4, 1.4), h = 1e-6;
    const double dlon = (arcAngleAt(0, 2 * M_PI, u + h) - arcAngleAt(0, 2 * M_PI, u - h)) / (2 * h);
    const double dlat = (arcAngleAt(-M_PI / 2, M_PI / 2, v + h) - arcAngleAt(-M_PI / 2, M_PI / 2, v - h)) / (2 * h);
    const double lat = arcAngleAt(-M_PI / 2, M_PI / 2, v);
    const double du = 1e-3, dv = 2e-3;
    EXPECT_NEAR(cellImportance(s, cellAround(u, v, du, dv)).paper, (std::cos(lat) * dlon * du + dlat * dv) / M_PI,
                1e-8);
  }
}

// sigma by the trapezoid rule in long double. The integrand is periodic and
// analytic within about the axis ratio of the real line, so 20000 points are
// exact to rounding for ratios >= 0.01.
double sigmaByQuadrature(double k1, double k2) {
  constexpr int n = 20000;
  static const std::vector<std::pair<long double, long double>> cs = [] {
    std::vector<std::pair<long double, long double>> t(n);
    for (int i = 0; i < n; ++i) {
      const long double a = 2.0L * M_PIl * (i + 0.5L) / n;
      t[i] = {cosl(a) * cosl(a), sinl(a) * sinl(a)};
    }
    return t;
  }();
  long double sum = 0.0L;
  for (const auto& [c2, s2] : cs) sum += sqrtl((long double)k1 * k1 * c2 + (long double)k2 * k2 * s2);
  return static_cast<double>(sum / n / 2.0L);
}

// Thin ellipses: sigma = (a/pi) E(m), E = 1 + (r^2/2)(ln(4/r) - 1/2) + O(r^4 ln r), r = b/a.
double sigmaThin(double a, double r) { return a / M_PI * (1.0 + 0.5 * r * r * (std::log(4.0 / r) - 0.5)); }

// The closed form through the standard library: a E(sqrt(1 - b^2/a^2)) / pi
// with a >= b the |k|s. std::comp_ellint_2 drifts to ~3e-13 on thin
// ellipses, so it is only the coarse reference.
double sigmaByEllipticIntegral(double k1, double k2) {
  const double a = std::max(std::abs(k1), std::abs(k2)), b = std::min(std::abs(k1), std::abs(k2));
  if (!(a > 0.0)) return 0.0;
  return a * std::comp_ellint_2(std::sqrt(std::max(0.0, 1.0 - (b / a) * (b / a)))) / M_PI;
}

TEST(SurfaceImportance, AgmDensityMatchesClosedFormsAndQuadrature) {
  Rng rng(25);
  for (double k : {0.3, 2.0, 7.0}) {
    EXPECT_NEAR(intrinsicDensity(k, 0.0), k / M_PI, 1e-16 * k);  // cylinder
    EXPECT_NEAR(intrinsicDensity(k, -k), k / 2.0, 1e-16 * k);    // sphere
    // Thin ellipses: E = K (1 - sum) cancels about ln(4/r) in 1 - sum, so a
    // few ulp more than elsewhere (and rounding differs where FMA contracts).
    for (double r : {1e-12, 1e-6, 1e-4}) EXPECT_NEAR(intrinsicDensity(-k, r * k), sigmaThin(k, r), 1e-14 * k) << r;
    for (double r : {0.01, 0.5, 0.999999}) {
      const double want = sigmaByQuadrature(k, r * k);
      EXPECT_NEAR(intrinsicDensity(k, r * k), want, 1e-15 * k) << r;
      EXPECT_NEAR(intrinsicDensity(-r * k, k), want, 1e-15 * k) << r;
      EXPECT_NEAR(intrinsicDensity(k, r * k), sigmaByEllipticIntegral(k, r * k), 1e-12 * k) << r;
    }
  }
  for (int i = 0; i < 200; ++i) {
    const double k1 = rng.uniform(-5.0, 5.0), k2 = rng.uniform(-5.0, 5.0), scale = std::abs(k1) + std::abs(k2);
    if (std::min(std::abs(k1), std::abs(k2)) >= 0.01 * std::max(std::abs(k1), std::abs(k2))) {
      EXPECT_NEAR(intrinsicDensity(k1, k2), sigmaByQuadrature(k1, k2), 1e-15 * scale) << k1 << " " << k2;
    }
    EXPECT_NEAR(intrinsicDensity(k1, k2), sigmaByEllipticIntegral(k1, k2), 1e-12 * scale);
  }
  EXPECT_EQ(intrinsicDensity(0.0, 0.0), 0.0);
}

TEST(SurfaceImportance, PrincipalCurvaturesMatchTheFullCurvature) {
  for (int id = 0; id < 4; ++id) {
    const auto s = test::randomRationalPatch(650 + id);
    Rng rng(26, id);
    for (int i = 0; i < 50; ++i) {
      const double u = rng.uniform(), v = rng.uniform();
      const SurfacePoint sp = s->evaluate(u, v);
      const Curvature c = curvature(sp.d, sp.f.n);
      const Vec2 k = principalCurvatures(sp.d, sp.f.n);
      const double scale = std::max(1.0, std::abs(c.k1) + std::abs(c.k2));
      EXPECT_NEAR(k.x(), c.k1, 1e-10 * scale);
      EXPECT_NEAR(k.y(), c.k2, 1e-10 * scale);
    }
  }
}

TEST(SurfaceImportance, PlaneHasNone) {
  const NurbsSurface s = bilinear(Vec3(0, 0, 0), Vec3(2, 0, 1), Vec3(0, 3, 0), Vec3(2, 3, 1));
  for (const Domain& cell : {Domain{0, 1, 0, 1}, Domain{0.2, 0.3, 0.5, 0.55}}) {
    const CellImportance c = cellImportance(s, cell);
    EXPECT_EQ(c.paper, 0.0);
    EXPECT_NEAR(c.exact, 0.0, 1e-15);
    EXPECT_EQ(c.intrinsic, 0.0);
  }
}

TEST(SurfaceImportance, CylinderDensityIsOneOverPiR) {
  for (double r : {0.5, 2.0}) {
    const NurbsSurface ns = cylinder(Vec3::Zero(), r, -1.0, 3.0);
    const test::TrigCylinder ts(r, 2.0);
    EXPECT_NEAR(cellImportance(ns, cellAround(2.0, 0.3, 0.01, 0.01)).intrinsic, 1.0 / (M_PI * r), 1e-10);
    EXPECT_NEAR(cellImportance(ts, cellAround(5.0, 1.0, 0.01, 0.01)).intrinsic, 1.0 / (M_PI * r), 1e-10);
    // Eq. 3: only the angular direction turns the normal, by du.
    EXPECT_NEAR(cellImportance(ts, cellAround(5.0, 1.0, 0.02, 0.3)).paper, 0.02 / M_PI, 1e-12);
  }
}

// The worked torus values of docs/importance.md: cells of half-width 0.05 at v0, and
// |N_u| = |cos v|, |N_v| = 1.
struct TorusValue {
  double v0, paper, exact;  // exact: Monte Carlo (4 x 10^6 directions, ~1e-4)
};

class WorkedTorus : public ::testing::TestWithParam<TorusValue> {};

TEST_P(WorkedTorus, MatchesTheNotes) {
  const TorusValue& t = GetParam();
  const test::TrigTorus s(2.0, 1.0);
  const CellImportance c = cellImportance(s, cellAround(0.7, t.v0, 0.1, 0.1));
  EXPECT_NEAR(c.paper, t.paper, 5e-6);
  EXPECT_NEAR(c.paper, 0.1 * (std::abs(std::cos(t.v0)) + 1.0) / M_PI, 1e-12);
  EXPECT_NEAR(c.exact, t.exact, 3e-4);
}

INSTANTIATE_TEST_SUITE_P(Notes, WorkedTorus,
                         ::testing::Values(TorusValue{0.0, 0.06366, 0.0636}, TorusValue{1.2, 0.04337, 0.0433}));

TEST(SurfaceImportance, TorusOnTheTopCircleNeedsTheExactForm) {
  // docs/importance.md: at v0 = pi/2 the first-order form drifts (|cos v| has a kink
  // there; Eq. 3 sees |N_u| = 0 at the centre): 0.1 / pi = 0.0318 against
  // the exact (Monte Carlo) 0.0334.
  const test::TrigTorus s(2.0, 1.0);
  const CellImportance c = cellImportance(s, cellAround(0.7, M_PI / 2, 0.1, 0.1));
  EXPECT_NEAR(c.paper, 0.1 / M_PI, 1e-12);
  EXPECT_NEAR(c.exact, 0.0334, 2e-4);
}

// Eq. 3 is the first-order expansion of the exact value: the ratio tends to
// 1 as cells shrink, at least linearly in the cell size.
class Eq3Limit : public ::testing::TestWithParam<int> {};

TEST_P(Eq3Limit, RatioToExactTendsToOne) {
  const int id = GetParam();
  const auto s = test::randomRationalPatch(500 + id);
  Rng rng(23, id);
  const double u = rng.uniform(0.2, 0.8), v = rng.uniform(0.2, 0.8), aspect = rng.uniform(0.5, 2.0);
  double prev = 0.0;
  for (double h : {0.08, 0.04, 0.02, 0.01, 0.005}) {
    const CellImportance c = cellImportance(*s, cellAround(u, v, h, h * aspect));
    const double dev = std::abs(c.paper / c.exact - 1.0);
    if (prev > 1e-6) {
      EXPECT_LT(dev, 0.6 * prev) << "h " << h;
    }
    prev = dev;
  }
  EXPECT_LT(prev, 0.02);
}

INSTANTIATE_TEST_SUITE_P(RandomPatches, Eq3Limit, ::testing::Range(0, 6));

// A rescaled copy of a surface: u' = a u + b in the knots, same poles.
NurbsSurface rescaledU(const NurbsSurface& s, double a, double b) {
  std::vector<double> k = s.knotsU();
  for (double& t : k) t = a * t + b;
  return NurbsSurface::fromHomogeneous(s.degreeU(), s.degreeV(), k, s.knotsV(), s.nU(), s.nV(), s.homogeneousPoles());
}

class Reparametrisation : public ::testing::TestWithParam<int> {};

TEST_P(Reparametrisation, SigmaIsInvariantWhileEq3FollowsTheCellSize) {
  const int id = GetParam();
  const NurbsSurface s = *test::randomRationalPatch(600 + id);
  Rng rng(24, id);
  const double a = rng.uniform(0.2, 5.0), b = rng.uniform(-3.0, 3.0);
  const NurbsSurface r = rescaledU(s, a, b);
  const NurbsSurface k = insertKnotV(insertKnotU(s, 0.37, 2), 0.61, 1);
  for (int i = 0; i < 10; ++i) {
    const double u = rng.uniform(0.05, 0.95), v = rng.uniform(0.05, 0.95), h = 1e-3;
    const CellImportance c = cellImportance(s, cellAround(u, v, h, h));
    // The same parameter size in the rescaled surface is 1/a as much of u.
    const CellImportance cr = cellImportance(r, cellAround(a * u + b, v, h, h));
    const SurfacePoint sp = s.evaluate(u, v);
    EXPECT_NEAR(cr.intrinsic, c.intrinsic, 1e-9 * std::max(1.0, c.intrinsic));
    EXPECT_NEAR(cr.paper, (sp.f.nu.norm() / a * h + sp.f.nv.norm() * h) / M_PI, 1e-9);
    // The same physical cell gives the same Eq. 3 value.
    EXPECT_NEAR(cellImportance(r, cellAround(a * u + b, v, a * h, h)).paper, c.paper, 1e-9);
    // Knot insertion changes nothing at all.
    const CellImportance ck = cellImportance(k, cellAround(u, v, h, h));
    EXPECT_NEAR(ck.intrinsic, c.intrinsic, 1e-9 * std::max(1.0, c.intrinsic));
    EXPECT_NEAR(ck.paper, c.paper, 1e-12);
    EXPECT_NEAR(ck.exact, c.exact, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(RandomPatches, Reparametrisation, ::testing::Range(0, 4));

TEST(SurfaceImportance, OrientationDoesNotMatter) {
  // Swapping u and v reverses S_u x S_v; every method must give the same value.
  const NurbsSurface s = *test::randomRationalPatch(700);
  std::vector<Vec4> swapped(s.homogeneousPoles().size());
  for (int i = 0; i < s.nU(); ++i)
    for (int j = 0; j < s.nV(); ++j) swapped[j * s.nU() + i] = s.hpole(i, j);
  const NurbsSurface t =
      NurbsSurface::fromHomogeneous(s.degreeV(), s.degreeU(), s.knotsV(), s.knotsU(), s.nV(), s.nU(), swapped);
  for (const Domain& cell : {Domain{0.1, 0.3, 0.4, 0.45}, Domain{0.6, 0.9, 0.0, 0.3}}) {
    const CellImportance a = cellImportance(s, cell);
    const CellImportance b = cellImportance(t, Domain{cell.v0, cell.v1, cell.u0, cell.u1});
    EXPECT_NEAR(a.exact, b.exact, 1e-12);
    EXPECT_NEAR(a.paper, b.paper, 1e-12);
    EXPECT_NEAR(a.intrinsic, b.intrinsic, 1e-9);
  }
}

TEST(SurfaceImportance, PolesGiveFiniteValues) {
  // Cells touching the poles of a NURBS sphere and the apex of a cone.
  const NurbsSurface sp = sphere(Vec3::Zero(), 1.0);
  const NurbsSurface cn = cone(Vec3::Zero(), 1.0, 0.0, 0.0, 1.0);
  for (const auto& [s, cell] :
       {std::pair{&sp, Domain{0.0, 0.1, -M_PI / 2, -M_PI / 2 + 0.05}},
        std::pair{&sp, Domain{1.0, 1.2, M_PI / 2 - 0.01, M_PI / 2}}, std::pair{&cn, Domain{0.5, 0.6, 0.9, 1.0}}}) {
    const CellImportance c = cellImportance(*s, cell);
    EXPECT_TRUE(std::isfinite(c.paper) && std::isfinite(c.exact) && std::isfinite(c.intrinsic));
    EXPECT_GT(c.exact, 0.0);
    EXPECT_LE(c.exact, 1.0);
  }
}

}  // namespace
}  // namespace silimp
