// Exact constructions against closed forms: arcs, quadrics of revolution,
// the saddle, extrusions, ruled surfaces, lofts; degenerate points.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "families.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/differential.hpp"
#include "nurbs/knots.hpp"

namespace silimp {
namespace {

using test::Family;

class AnalyticFamily : public testing::TestWithParam<Family> {};

// Parameters on a grid including the domain's edges, the seams and every
// knot, plus random interior points.
std::vector<Vec2> samples(const NurbsSurface& s, Rng& rng, int random) {
  std::vector<double> us, vs;
  const Domain d = s.domain();
  for (double k : s.knotsU())
    if (k >= d.u0 && k <= d.u1) us.push_back(k);
  for (double k : s.knotsV())
    if (k >= d.v0 && k <= d.v1) vs.push_back(k);
  for (int i = 0; i < 5; ++i) {
    us.push_back(rng.uniform(d.u0, d.u1));
    vs.push_back(rng.uniform(d.v0, d.v1));
  }
  std::vector<Vec2> out;
  for (double u : us)
    for (double v : vs) out.emplace_back(u, v);
  for (int i = 0; i < random; ++i) out.emplace_back(rng.uniform(d.u0, d.u1), rng.uniform(d.v0, d.v1));
  return out;
}

TEST_P(AnalyticFamily, PositionsMatchClosedForm) {
  const NurbsSurface s = GetParam().make();
  Rng rng(3);
  const double scale = s.bounds().diagonal();
  for (const Vec2& p : samples(s, rng, 200)) {
    const Vec3 want = GetParam().position(p.x(), p.y());
    EXPECT_LE((s.point(p.x(), p.y()) - want).norm(), 1e-12 * scale) << p.transpose();
    EXPECT_LE((s.derivs(p.x(), p.y()).p - want).norm(), 1e-12 * scale) << p.transpose();
  }
}

TEST_P(AnalyticFamily, CurvaturesMatchClosedForm) {
  const NurbsSurface s = GetParam().make();
  Rng rng(4);
  Domain d = s.domain();
  d.v0 += GetParam().poleMargin;
  d.v1 -= GetParam().poleMargin;
  for (int i = 0; i < 300; ++i) {
    const double u = rng.uniform(d.u0, d.u1), v = rng.uniform(d.v0, d.v1);
    const SurfacePoint sp = s.evaluate(u, v);
    ASSERT_FALSE(sp.f.degenerate);
    const Curvature c = curvature(sp.d, sp.f.n);
    const auto [k1, k2] = GetParam().curvatures(u, v);
    const double scale = std::max(std::abs(k1), std::abs(k2));
    EXPECT_NEAR(c.k1, k1, 1e-12 * scale) << "u=" << u << " v=" << v;
    EXPECT_NEAR(c.k2, k2, 1e-12 * scale) << "u=" << u << " v=" << v;
  }
}

INSTANTIATE_TEST_SUITE_P(Families, AnalyticFamily, testing::ValuesIn(test::analyticFamilies()),
                         [](const testing::TestParamInfo<Family>& i) { return i.param.name; });

TEST(AnalyticFamily, SaddleAtTheOrigin) {
  const double a = 0.7;
  const SurfacePoint sp = saddle(a).evaluate(0.0, 0.0);
  EXPECT_NEAR((sp.f.n - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  const Curvature c = curvature(sp.d, sp.f.n);
  EXPECT_NEAR(c.k1, 2 * a, 1e-14);
  EXPECT_NEAR(c.k2, -2 * a, 1e-14);
  EXPECT_EQ(saddle(a).degreeU(), 3);
  EXPECT_EQ(saddle(a).degreeV(), 3);
}

TEST(AnalyticFamily, OutwardNormalsAndPeriodicity) {
  const Vec3 c(0.3, -0.2, 0.1);
  const NurbsSurface s = sphere(c, 2.0);
  Rng rng(5);
  for (int i = 0; i < 50; ++i) {
    const double u = rng.uniform(0, 2 * M_PI), v = rng.uniform(-1.4, 1.4);
    const SurfacePoint sp = s.evaluate(u, v);
    EXPECT_NEAR((sp.f.n - (sp.d.p - c) / 2.0).norm(), 0.0, 1e-13);
  }
  EXPECT_TRUE(s.periodicU());
  EXPECT_FALSE(s.periodicV());
  EXPECT_TRUE(torus(Vec3::Zero(), 3, 1).periodicU());
  EXPECT_TRUE(torus(Vec3::Zero(), 3, 1).periodicV());
  EXPECT_TRUE(cylinder(Vec3::Zero(), 1, 0, 1).periodicU());
  EXPECT_FALSE(cylinder(Vec3::Zero(), 1, 0, 1).periodicV());
  const NurbsSurface part = revolve(lineSegment(Vec3(1, 0, 0), Vec3(2, 0, 1)), Vec3::Zero(), Vec3::UnitZ(), 0.2, 2.0);
  EXPECT_FALSE(part.periodicU());
  // Seams close exactly: the first and last pole columns coincide.
  for (int j = 0; j < s.nV(); ++j) EXPECT_EQ(s.hpole(0, j), s.hpole(s.nU() - 1, j));
}

// ---- arcs ----

TEST(Arc, RationalQuadraticWithCosHalfAngleWeights) {
  const Vec3 c(1, 2, 3);
  const Vec3 x = Vec3(1, 1, 0).normalized(), y = Vec3(0, 0, 1);
  for (const auto& [a0, a1, segs] : std::vector<std::tuple<double, double, int>>{
           {0.0, 0.5, 1}, {-1.0, 0.5 * M_PI - 1.0, 1}, {0.0, 2.0, 2}, {0.3, 0.3 + 1.5 * M_PI, 3}, {0.0, 2 * M_PI, 4}}) {
    const NurbsCurve3 arc = circularArc(c, x, y, 1.5, a0, a1);
    ASSERT_EQ(arc.degree(), 2);
    ASSERT_EQ(arc.poleCount(), 2 * segs + 1);
    const double half = 0.5 * (a1 - a0) / segs;
    for (int k = 0; k < segs; ++k) {
      EXPECT_DOUBLE_EQ(arc.weight(2 * k), 1.0);
      EXPECT_NEAR(arc.weight(2 * k + 1), std::cos(half), 1e-15);
    }
    EXPECT_EQ(arc.domain().first, a0);
    EXPECT_EQ(arc.domain().second, a1);
    Rng rng(6);
    for (int i = 0; i < 100; ++i) {
      const double t = i == 0 ? a0 : i == 1 ? a1 : rng.uniform(a0, a1);
      const Vec3 p = arc.point(t);
      const double ang = arcAngleAt(a0, a1, t);
      const Vec3 want = c + 1.5 * (std::cos(ang) * x + std::sin(ang) * y);
      EXPECT_LE((p - want).norm(), 1e-14 * 5) << t;
      // The angle from the point itself (atan2) is the same.
      const Vec3 r = p - c;
      double seen = std::atan2(r.dot(y), r.dot(x));
      seen += 2 * M_PI * std::round((ang - seen) / (2 * M_PI));
      EXPECT_NEAR(seen, ang, 1e-13);
      EXPECT_NEAR(arcParameterAt(a0, a1, ang), t, 1e-12);
      // The derivative is tangent.
      Vec3 d[2];
      arc.derivs(t, 1, d);
      EXPECT_NEAR(d[1].normalized().dot(r.normalized()), 0.0, 1e-13);
    }
  }
  // Parameter = angle at segment ends and middles.
  EXPECT_NEAR(arcAngleAt(0, 2 * M_PI, 0.25 * M_PI), 0.25 * M_PI, 1e-15);
  EXPECT_NEAR(arcAngleAt(0, 2 * M_PI, M_PI), M_PI, 1e-15);
}

TEST(Arc, CircleAndPlanarArc) {
  const Vec3 n = Vec3(1, -2, 0.5).normalized();
  const NurbsCurve3 c = circle(Vec3(0, 1, 0), n, 2.0);
  EXPECT_EQ(c.homogeneousPoles().front(), c.homogeneousPoles().back());
  Rng rng(8);
  for (int i = 0; i < 50; ++i) {
    const Vec3 p = c.point(rng.uniform(0, 2 * M_PI)) - Vec3(0, 1, 0);
    EXPECT_NEAR(p.norm(), 2.0, 1e-14);
    EXPECT_NEAR(p.dot(n), 0.0, 1e-14);
  }
  const NurbsCurve2 a = circularArc2(Vec2(1, -1), 0.5, -0.5, 2.5);
  for (int i = 0; i < 50; ++i) {
    const double t = rng.uniform(-0.5, 2.5), ang = arcAngleAt(-0.5, 2.5, t);
    EXPECT_LE((a.point(t) - Vec2(1 + 0.5 * std::cos(ang), -1 + 0.5 * std::sin(ang))).norm(), 1e-15 * 4);
  }
}

TEST(Arc, BadInputIsNamed) {
  EXPECT_THROW(circularArc2(Vec2::Zero(), 1.0, 0.0, 7.0), InputError);
  EXPECT_THROW(circularArc2(Vec2::Zero(), 1.0, 1.0, 1.0), InputError);
  EXPECT_THROW(circularArc2(Vec2::Zero(), -1.0, 0.0, 1.0), InputError);
  EXPECT_THROW(circularArc(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitX(), 1.0, 0.0, 1.0), InputError);
  EXPECT_THROW(circle(Vec3::Zero(), Vec3::Zero(), 1.0), InputError);
  EXPECT_THROW(sphere(Vec3::Zero(), 0.0), InputError);
  EXPECT_THROW(torus(Vec3::Zero(), 1.0, 2.0), InputError);
  EXPECT_THROW(cone(Vec3::Zero(), 0.0, 0.0, 0.0, 1.0), InputError);
  EXPECT_THROW(cone(Vec3::Zero(), 1.0, 0.0, 1.0, 1.0), InputError);
  EXPECT_THROW(cylinder(Vec3::Zero(), 1.0, 2.0, 1.0), InputError);
  try {
    torus(Vec3::Zero(), 1.0, 2.0);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("major radius"), std::string::npos);
  }
}

// ---- revolve, extrude, ruled, loft, bilinear ----

TEST(Revolve, PointsAreTheRotatedProfile) {
  Rng rng(9);
  const NurbsCurve3 profile(3, {0, 0, 0, 0, 0.4, 1, 1, 1, 1},
                            {Vec3(1, 0, 0), Vec3(1.5, 0.2, 0.5), Vec3(0.8, -0.3, 1.0), Vec3(1.2, 0.1, 1.6),
                             Vec3(0.5, 0.0, 2.0)},
                            {1.0, 0.7, 1.3, 0.9, 1.0});
  const Vec3 origin(0.2, -0.1, 0.3), axis = Vec3(0.1, 0.2, 1.0).normalized();
  const double a0 = -0.4, a1 = 2.9;
  const NurbsSurface s = revolve(profile, origin, axis * 3.0, a0, a1);
  for (int i = 0; i < 200; ++i) {
    const double u = rng.uniform(a0, a1), v = rng.uniform(0, 1);
    const double ang = arcAngleAt(a0, a1, u);
    const Vec3 want = origin + Eigen::AngleAxisd(ang, axis) * (profile.point(v) - origin);
    EXPECT_LE((s.point(u, v) - want).norm(), 1e-13) << u << " " << v;
  }
}

TEST(Extrude, IsATranslationalSweep) {
  const NurbsCurve3 c = circularArc(Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 1.0, 0.0, 2.0);
  const Vec3 d(0.3, -0.2, 1.5);
  const NurbsSurface s = extrude(c, d);
  Rng rng(10);
  for (int i = 0; i < 100; ++i) {
    const double u = rng.uniform(0, 2), v = rng.uniform(0, 1);
    EXPECT_LE((s.point(u, v) - (c.point(u) + v * d)).norm(), 1e-15 * 8);
  }
}

TEST(Ruled, SegmentsBetweenTheCurves) {
  // Different degrees and knots: made compatible first.
  const NurbsCurve3 a(2, {0, 0, 0, 0.5, 1, 1, 1}, {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, -1, 0), Vec3(3, 0, 0)});
  const NurbsCurve3 b(3, {0, 0, 0, 0, 0.3, 1, 1, 1, 1},
                      {Vec3(0, 0, 2), Vec3(1, 0, 2.5), Vec3(1.5, 1, 2), Vec3(2.5, 0, 3), Vec3(3, 1, 2)});
  const NurbsSurface s = ruled(a, b);
  Rng rng(11);
  for (int i = 0; i < 100; ++i) {
    const double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
    EXPECT_LE((s.point(u, v) - ((1 - v) * a.point(u) + v * b.point(u))).norm(), 1e-14);
  }
  // Rational curves: u-lines are still the straight segments A(u)B(u).
  const NurbsCurve3 c = circularArc(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1.0, 0.0, 1.0);
  const NurbsSurface r = ruled(c, a.reparametrized(0.0, 1.0));
  for (int i = 0; i < 50; ++i) {
    const double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
    const Vec3 p = r.point(u, v), A = c.point(u), B = a.point(u);
    EXPECT_LE((p - A).cross(B - A).norm(), 1e-13);
    EXPECT_GE((p - A).dot(B - A), -1e-14);
    EXPECT_LE((p - A).norm(), (B - A).norm() + 1e-14);
  }
}

TEST(Loft, PassesThroughEverySection) {
  Rng rng(12);
  std::vector<NurbsCurve3> sections;
  // Circles and random curves of different degrees and knots.
  sections.push_back(circle(Vec3(0, 0, 0), Vec3::UnitZ(), 1.0).reparametrized(0, 1));
  for (int k = 1; k < 5; ++k) {
    const int p = 1 + k % 3;
    const int n = p + 2 + k;
    std::vector<Vec3> poles;
    std::vector<double> w;
    for (int i = 0; i < n; ++i) {
      poles.emplace_back(std::cos(2 * M_PI * i / n) + rng.uniform(-0.1, 0.1), std::sin(2 * M_PI * i / n), k);
      w.push_back(rng.uniform(0.95, 1.05));  // mild: interpolated weights must stay > 0
    }
    sections.emplace_back(p, clampedUniformKnots(p, n), poles, w);
  }
  for (int q : {1, 2, 3, 4}) {
    const NurbsSurface s = loft(sections, q);
    EXPECT_EQ(s.degreeV(), q);
    for (std::size_t k = 0; k < sections.size(); ++k) {
      const double v = double(k) / double(sections.size() - 1);
      for (int i = 0; i < 40; ++i) {
        const double u = rng.uniform(0, 1);
        EXPECT_LE((s.point(u, v) - sections[k].point(u)).norm(), 1e-12) << "q=" << q << " k=" << k;
      }
    }
  }
  EXPECT_THROW(loft(sections, 5), InputError);
  EXPECT_THROW(loft({sections[0]}, 1), InputError);
}

TEST(Loft, TwoCirclesMakeAFrustum) {
  const NurbsSurface s =
      loft({circle(Vec3(0, 0, 0), Vec3::UnitZ(), 2.0), circle(Vec3(0, 0, 1), Vec3::UnitZ(), 1.0)}, 1);
  Rng rng(13);
  for (int i = 0; i < 100; ++i) {
    const Vec3 p = s.point(rng.uniform(0, 2 * M_PI), rng.uniform(0, 1));
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 2.0 - p.z(), 1e-13);
  }
}

TEST(Bilinear, CornersAndHyperbolicParaboloid) {
  const Vec3 p00(0, 0, 0), p10(1, 0, 0), p01(0, 1, 0), p11(1, 1, 1);
  const NurbsSurface s = bilinear(p00, p10, p01, p11);
  EXPECT_EQ(s.point(0, 0), p00);
  EXPECT_EQ(s.point(1, 0), p10);
  EXPECT_EQ(s.point(0, 1), p01);
  EXPECT_EQ(s.point(1, 1), p11);
  Rng rng(14);
  for (int i = 0; i < 50; ++i) {
    const double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
    EXPECT_LE((s.point(u, v) - Vec3(u, v, u * v)).norm(), 1e-15);
  }
}

// ---- degenerate points ----

TEST(Degenerate, SpherePolesHaveTheLimitNormal) {
  const NurbsSurface s = sphere(Vec3(1, 1, 1), 2.0);
  for (double u : {0.0, 0.3, 1.0, M_PI, 5.0, 2 * M_PI})
    for (double sign : {-1.0, 1.0}) {
      const SurfacePoint sp = s.evaluate(u, sign * 0.5 * M_PI);
      EXPECT_TRUE(sp.f.degenerate);
      EXPECT_TRUE(sp.f.n.allFinite() && sp.f.nu.allFinite() && sp.f.nv.allFinite());
      EXPECT_NEAR((sp.f.n - sign * Vec3::UnitZ()).norm(), 0.0, 1e-12) << u;
      EXPECT_LE((sp.d.p - (Vec3(1, 1, 1) + sign * 2.0 * Vec3::UnitZ())).norm(), 1e-15 * 4);
      EXPECT_LE(sp.d.su.norm(), 1e-14);  // the whole u-line is the pole
    }
}

TEST(Degenerate, ConeApexHasTheGeneratorNormal) {
  const double r0 = 1.0, z0 = 0.0, z1 = 2.0;
  const NurbsSurface s = cone(Vec3::Zero(), r0, 0.0, z0, z1);
  const double k = -r0 / (z1 - z0);
  for (double u : {0.1, 1.0, 2.5, 4.0}) {
    const SurfacePoint sp = s.evaluate(u, z1);
    EXPECT_TRUE(sp.f.degenerate);
    EXPECT_TRUE(sp.f.n.allFinite() && sp.f.nu.allFinite() && sp.f.nv.allFinite());
    const double lon = arcAngleAt(0, 2 * M_PI, u);
    const Vec3 want = Vec3(std::cos(lon), std::sin(lon), -k).normalized();
    EXPECT_NEAR((sp.f.n - want).norm(), 0.0, 1e-10) << u;
  }
  // Apex at the start of v.
  const NurbsSurface t = cone(Vec3::Zero(), 0.0, 1.0, 0.0, 1.0);
  const SurfacePoint sp = t.evaluate(1.0, 0.0);
  EXPECT_TRUE(sp.f.degenerate);
  const double lon = arcAngleAt(0, 2 * M_PI, 1.0);
  EXPECT_NEAR((sp.f.n - Vec3(std::cos(lon), std::sin(lon), -1.0).normalized()).norm(), 0.0, 1e-10);
}

}  // namespace
}  // namespace silimp
