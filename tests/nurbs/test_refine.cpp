// Knot insertion, refinement, clamping, Bézier extraction and degree
// elevation leave the geometry unchanged; unit weights stay polynomial.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "families.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/knots.hpp"
#include "nurbs/refine.hpp"

namespace silimp {
namespace {

using test::Family;

// Max distance between the two surfaces' derivatives (order 2) at random
// points, relative to the bounding box (positions) and derivative sizes.
void expectSameSurface(const NurbsSurface& a, const NurbsSurface& b, Rng& rng, const Domain& dom, double tol,
                       const std::string& what) {
  const double scale = std::max(1.0, a.bounds().diagonal());
  for (int i = 0; i < 150; ++i) {
    const double u = rng.uniform(dom.u0, dom.u1), v = rng.uniform(dom.v0, dom.v1);
    const SurfaceDerivs x = a.derivs(u, v), y = b.derivs(u, v);
    ASSERT_LE((x.p - y.p).norm(), tol * scale) << what << " at " << u << ", " << v;
    const double ds = std::max({x.su.norm(), x.sv.norm(), scale});
    EXPECT_LE((x.su - y.su).norm(), tol * 100 * ds) << what;
    EXPECT_LE((x.sv - y.sv).norm(), tol * 100 * ds) << what;
  }
}

class RefineTest : public testing::TestWithParam<Family> {};

TEST_P(RefineTest, InsertionLeavesTheSurfaceUnchanged) {
  const NurbsSurface s = GetParam().make();
  Rng rng(31);
  const Domain d = s.domain();
  NurbsSurface r = s;
  for (int k = 0; k < 3; ++k) {
    const double u = rng.uniform(d.u0, d.u1);
    r = insertKnotU(r, u, 1 + static_cast<int>(rng.below(r.degreeU())));
    const double v = rng.uniform(d.v0, d.v1);
    r = insertKnotV(r, v, 1);
  }
  // An existing interior knot once more, where allowed.
  for (int i = s.degreeU() + 1; i < s.nU(); ++i)
    if (knotMultiplicity(r.knotsU(), r.knotsU()[i]) < r.degreeU()) {
      r = insertKnotU(r, r.knotsU()[i], 1);
      break;
    }
  EXPECT_GT(r.nU(), s.nU());
  EXPECT_GT(r.nV(), s.nV());
  EXPECT_EQ(r.rational(), s.rational());
  EXPECT_EQ(r.periodicU(), s.periodicU());
  expectSameSurface(s, r, rng, d, 1e-13, "insertKnot");
}

TEST_P(RefineTest, RefinementLeavesTheSurfaceUnchanged) {
  const NurbsSurface s = GetParam().make();
  Rng rng(32);
  const Domain d = s.domain();
  std::vector<double> us, vs;
  for (int k = 0; k < 7; ++k) us.push_back(rng.uniform(d.u0, d.u1));
  for (int k = 0; k < 5; ++k) vs.push_back(rng.uniform(d.v0, d.v1));
  if (s.degreeU() > 1) us.push_back(us[2]);  // a repeated value
  std::sort(us.begin(), us.end());
  std::sort(vs.begin(), vs.end());
  const NurbsSurface r = refineV(refineU(s, us), vs);
  EXPECT_EQ(r.nU(), s.nU() + static_cast<int>(us.size()));
  EXPECT_EQ(r.nV(), s.nV() + static_cast<int>(vs.size()));
  expectSameSurface(s, r, rng, d, 1e-13, "refine");
  // Refining equals inserting one at a time.
  NurbsSurface one = s;
  for (double u : us) one = insertKnotU(one, u, 1);
  ASSERT_EQ(one.knotsU(), refineU(s, us).knotsU());
  const NurbsSurface ru = refineU(s, us);
  for (std::size_t i = 0; i < one.homogeneousPoles().size(); ++i)
    EXPECT_LE((one.homogeneousPoles()[i] - ru.homogeneousPoles()[i]).norm(), 1e-13 * std::max(1.0, s.bounds().diagonal()));
}

TEST_P(RefineTest, BezierPatchesCoverTheSurface) {
  const NurbsSurface s = GetParam().make();
  const std::vector<BezierPatch> patches = bezierPatches(s);
  Rng rng(33);
  const Domain d = s.domain();
  // Patches tile the domain in row-major order.
  double area = 0.0;
  int lastU = -1, lastV = -1;
  for (const BezierPatch& b : patches) {
    EXPECT_TRUE(b.patch.isBezier());
    EXPECT_TRUE(isClamped(b.patch.knotsU(), b.patch.degreeU()));
    EXPECT_TRUE(isClamped(b.patch.knotsV(), b.patch.degreeV()));
    EXPECT_EQ(b.patch.rational(), s.rational());
    EXPECT_TRUE(b.spanU > lastU || (b.spanU == lastU && b.spanV > lastV));
    lastU = b.spanU;
    lastV = b.spanV;
    const Domain pd = b.patch.domain();
    area += pd.width() * pd.height();
    const double scale = std::max(1.0, s.bounds().diagonal());
    for (int i = 0; i < 20; ++i) {
      const double u = rng.uniform(pd.u0, pd.u1), v = rng.uniform(pd.v0, pd.v1);
      EXPECT_LE((b.patch.point(u, v) - s.point(u, v)).norm(), 1e-13 * scale);
    }
  }
  EXPECT_NEAR(area, d.width() * d.height(), 1e-12 * d.width() * d.height());
}

TEST_P(RefineTest, ClampingKeepsTheSurface) {
  const NurbsSurface s = GetParam().make();
  const NurbsSurface c = clampEnds(s);
  EXPECT_TRUE(isClamped(c.knotsU(), c.degreeU()));
  EXPECT_TRUE(isClamped(c.knotsV(), c.degreeV()));
  const Domain a = s.domain(), b = c.domain();
  EXPECT_EQ(a.u0, b.u0);
  EXPECT_EQ(a.u1, b.u1);
  EXPECT_EQ(a.v0, b.v0);
  EXPECT_EQ(a.v1, b.v1);
  Rng rng(34);
  expectSameSurface(s, c, rng, a, 1e-13, "clampEnds");
}

INSTANTIATE_TEST_SUITE_P(Families, RefineTest, testing::ValuesIn(test::allFamilies()),
                         [](const testing::TestParamInfo<Family>& i) { return i.param.name; });

TEST(Refine, UnitWeightsGiveThePolynomialResult) {
  const NurbsSurface s = test::randomSurface(3, 2, 77, false);
  ASSERT_FALSE(s.rational());
  const NurbsSurface r = refineU(insertKnotV(s, 0.5 * (s.domain().v0 + s.domain().v1), 2),
                                 {s.domain().center().x()});
  EXPECT_FALSE(r.rational());
  for (const Vec4& h : r.homogeneousPoles()) EXPECT_EQ(h[3], 1.0);
  for (const BezierPatch& b : bezierPatches(s)) EXPECT_FALSE(b.patch.rational());
  // Equal weights (rational code path) give the same surface as none.
  std::vector<Vec4> h = s.homogeneousPoles();
  for (Vec4& x : h) x *= 2.0;
  const NurbsSurface w =
      NurbsSurface::fromHomogeneous(s.degreeU(), s.degreeV(), s.knotsU(), s.knotsV(), s.nU(), s.nV(), h);
  ASSERT_TRUE(w.rational());
  Rng rng(35);
  for (int i = 0; i < 100; ++i) {
    const double u = rng.uniform(s.domain().u0, s.domain().u1), v = rng.uniform(s.domain().v0, s.domain().v1);
    const SurfaceDerivs a = s.derivs(u, v), b = w.derivs(u, v);
    EXPECT_LE((a.p - b.p).norm(), 1e-14 * 4);
    EXPECT_LE((a.su - b.su).norm(), 1e-13 * std::max(1.0, a.su.norm()));
    EXPECT_LE((a.suv - b.suv).norm(), 1e-12 * std::max(1.0, a.suv.norm()));
  }
}

TEST(Refine, BadInsertionsAreNamed) {
  const NurbsSurface s = sphere(Vec3::Zero(), 1.0);
  EXPECT_THROW(insertKnotU(s, 10.0), InputError);
  EXPECT_THROW(insertKnotU(s, 0.5 * M_PI, 1), InputError);  // already multiplicity 2 = degree
  EXPECT_THROW(refineV(s, {0.5, 0.1}), InputError);          // not sorted
  try {
    insertKnotV(s, 0.3, 3);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("degree"), std::string::npos) << e.what();
  }
}

// ---- curves ----

NurbsCurve3 randomCurve(int p, std::uint64_t seed, test::KnotKind kind, bool rational = true) {
  Rng rng(seed);
  const int n = p + 1 + static_cast<int>(rng.below(5));
  std::vector<Vec3> poles;
  std::vector<double> w;
  for (int i = 0; i < n; ++i) {
    poles.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    w.push_back(rational ? rng.uniform(0.5, 2.0) : 1.0);
  }
  return NurbsCurve3(p, test::randomKnots(rng, p, n, kind, std::max(1, p - 1)), poles, w);
}

void expectSameCurve(const NurbsCurve3& a, const NurbsCurve3& b, int order, Rng& rng) {
  const auto [t0, t1] = a.domain();
  for (int i = 0; i < 100; ++i) {
    const double t = i == 0 ? t0 : i == 1 ? t1 : rng.uniform(t0, t1);
    Vec3 x[3], y[3];
    a.derivs(t, order, x);
    b.derivs(t, order, y);
    for (int k = 0; k <= order; ++k) EXPECT_LE((x[k] - y[k]).norm(), 1e-11 * std::max(1.0, x[k].norm())) << k << " " << t;
  }
}

class CurveDegree : public testing::TestWithParam<int> {};

TEST_P(CurveDegree, ElevationKeepsTheCurveAndContinuity) {
  const int p = GetParam();
  Rng rng(40 + p);
  for (int trial = 0; trial < 4; ++trial) {
    const NurbsCurve3 c = randomCurve(p, 100 * p + trial, trial % 2 ? test::KnotKind::Unclamped : test::KnotKind::Clamped);
    for (int t : {1, 2, 3}) {
      const NurbsCurve3 e = elevateDegree(c, t);
      ASSERT_EQ(e.degree(), p + t);
      expectSameCurve(c, e, 1, rng);
      // Interior multiplicities grow by t.
      const NurbsCurve3 cc = clampEnds(c);
      for (int i = cc.degree() + 1; i < cc.poleCount(); ++i)
        EXPECT_EQ(knotMultiplicity(e.knots(), cc.knots()[i]), knotMultiplicity(cc.knots(), cc.knots()[i]) + t);
    }
  }
}

TEST_P(CurveDegree, InsertionRefinementAndSegments) {
  const int p = GetParam();
  Rng rng(50 + p);
  for (int trial = 0; trial < 4; ++trial) {
    const NurbsCurve3 c = randomCurve(p, 200 * p + trial, trial % 2 ? test::KnotKind::Unclamped : test::KnotKind::Clamped);
    const auto [t0, t1] = c.domain();
    expectSameCurve(c, insertKnot(c, rng.uniform(t0, t1), 1), std::min(p, 2), rng);
    expectSameCurve(c, clampEnds(c), std::min(p, 2), rng);
    std::vector<double> ts;
    for (int k = 0; k < 6; ++k) ts.push_back(rng.uniform(t0, t1));
    std::sort(ts.begin(), ts.end());
    expectSameCurve(c, refine(c, ts), std::min(p, 2), rng);
    for (const NurbsCurve3& seg : bezierSegments(c)) {
      EXPECT_EQ(seg.poleCount(), p + 1);
      const auto [a, b] = seg.domain();
      for (int i = 0; i < 10; ++i) {
        const double t = rng.uniform(a, b);
        EXPECT_LE((seg.point(t) - c.point(t)).norm(), 1e-13);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Degrees, CurveDegree, testing::Values(1, 2, 3, 4, 5));

TEST(Curves, ElevatedCircleStaysExact) {
  const NurbsCurve3 c = circle(Vec3(1, 0, 0), Vec3::UnitZ(), 2.0);
  const NurbsCurve3 e = elevateDegree(c, 2);
  Rng rng(60);
  for (int i = 0; i < 100; ++i) EXPECT_NEAR((e.point(rng.uniform(0, 2 * M_PI)) - Vec3(1, 0, 0)).norm(), 2.0, 1e-14);
}

TEST(Curves, MakeCompatibleGivesCommonDegreeAndKnots) {
  std::vector<NurbsCurve3> in;
  for (int p = 1; p <= 4; ++p) in.push_back(randomCurve(p, 300 + p, p == 3 ? test::KnotKind::Unclamped : test::KnotKind::Clamped));
  const auto [t0, t1] = in[0].domain();
  const std::vector<NurbsCurve3> out = makeCompatible(in);
  ASSERT_EQ(out.size(), in.size());
  Rng rng(61);
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(out[k].degree(), 4);
    EXPECT_EQ(out[k].knots(), out[0].knots());
    // Same curve after mapping its domain onto the first one's.
    const auto [a, b] = in[k].domain();
    for (int i = 0; i < 50; ++i) {
      const double s = rng.uniform(0, 1);
      EXPECT_LE((out[k].point(t0 + s * (t1 - t0)) - in[k].point(a + s * (b - a))).norm(), 1e-12);
    }
  }
}

}  // namespace
}  // namespace silimp
