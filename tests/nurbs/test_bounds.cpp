// Patch bounds and normal cones: boxes contain the patch, cones contain
// every true normal, and maySilhouette never misses a real silhouette.
#include <gtest/gtest.h>

#include <cmath>

#include "families.hpp"
#include "nurbs/bounds.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/transformed_surface.hpp"

namespace silimp {
namespace {

using test::Family;

double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

class BoundsTest : public testing::TestWithParam<Family> {};

void checkBounds(const ParametricSurface& s, const std::vector<PatchBounds>& bounds, Rng& rng, int* informative,
                 int* total) {
  const double scale = s.bounds().diagonal();
  for (const PatchBounds& b : bounds) {
    ++*total;
    if (b.cone.halfAngle < 0.5 * M_PI) ++*informative;
    EXPECT_NEAR(b.cone.axis.norm(), 1.0, 1e-12);
    // Sample the original surface over the patch's domain, corners included
    // (just inside: across a C0 knot the evaluator takes the next patch's side).
    std::vector<Vec3> normals;
    const double eu = 1e-10 * b.domain.width(), ev = 1e-10 * b.domain.height();
    for (int i = 0; i < 150; ++i) {
      double u = rng.uniform(b.domain.u0, b.domain.u1), v = rng.uniform(b.domain.v0, b.domain.v1);
      if (i < 4) {
        u = (i & 1) ? b.domain.u1 - eu : b.domain.u0 + eu;
        v = (i & 2) ? b.domain.v1 - ev : b.domain.v0 + ev;
        // Next to a degenerate corner (a pole) the computed normal itself is
        // only good to ~1e-6: no test there.
        if (s.evaluate((i & 1) ? b.domain.u1 : b.domain.u0, (i & 2) ? b.domain.v1 : b.domain.v0).f.degenerate)
          continue;
      }
      const SurfacePoint sp = s.evaluate(u, v);
      const Vec3 p = sp.d.p;
      const double slack = 1e-12 * scale;
      EXPECT_TRUE((p.array() >= b.box.lo.array() - slack).all() && (p.array() <= b.box.hi.array() + slack).all())
          << "point " << p.transpose() << " outside its box";
      if (sp.f.degenerate) continue;
      normals.push_back(sp.f.n);
      EXPECT_LE(angleBetween(sp.f.n, b.cone.axis), b.cone.halfAngle + 1e-12)
          << "normal " << sp.f.n.transpose() << " outside the cone at (" << u << ", " << v << ")";
    }
    // A direction with sampled normals on both sides of its great circle
    // sees a silhouette: the cone must admit it.
    for (int k = 0; k < 50; ++k) {
      const Vec3 d = rng.direction();
      bool pos = false, neg = false;
      for (const Vec3& n : normals) {
        pos = pos || n.dot(d) > 0;
        neg = neg || n.dot(d) < 0;
      }
      if (pos && neg) {
        EXPECT_TRUE(b.cone.maySilhouette(d));
      }
    }
  }
}

void checkBounds(const NurbsSurface& s, Rng& rng, int* informative, int* total) {
  const std::vector<PatchBounds> bounds = s.patches();
  ASSERT_EQ(bounds.size(), bezierPatches(s).size());
  checkBounds(s, bounds, rng, informative, total);
}

TEST_P(BoundsTest, BoxesAndConesContainThePatch) {
  const NurbsSurface s = GetParam().make();
  Rng rng(81);
  int informative = 0, total = 0;
  checkBounds(s, rng, &informative, &total);
  // Finer patches: more of them, and the cones should mostly say something.
  const Domain d = s.domain();
  std::vector<double> us, vs;
  for (int k = 0; k < 8; ++k) {  // off the existing knots (k/4 of a turn)
    us.push_back(d.u0 + d.width() * (k + 0.37) / 8.0);
    vs.push_back(d.v0 + d.height() * (k + 0.37) / 8.0);
  }
  const NurbsSurface fine = refineV(refineU(s, us), vs);
  int fineInformative = 0, fineTotal = 0;
  checkBounds(fine, rng, &fineInformative, &fineTotal);
  EXPECT_GT(fineInformative, fineTotal / 2) << fineInformative << " of " << fineTotal;
}

// A moved surface keeps its breaks; its boxes move with it; its cones turn
// with a similarity (a mirror included) and say nothing under a shear.
TEST_P(BoundsTest, MovedSurfacesKeepTheirBounds) {
  const auto inner = std::make_shared<const NurbsSurface>(GetParam().make());
  Eigen::Affine3d similar = Eigen::Affine3d::Identity();
  similar.rotate(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  similar.scale(Vec3(-2.5, 2.5, 2.5));
  similar.translation() = Vec3(3, -1, 2);
  Eigen::Affine3d shear = Eigen::Affine3d::Identity();
  shear.linear() << 1, 0.8, 0, 0, 1, 0, 0.3, 0, 2;
  Rng rng(82);
  int informative = 0, total = 0;
  const TransformedSurface moved(inner, similar);
  EXPECT_EQ(moved.breaksU(), inner->breaksU());
  EXPECT_EQ(moved.breaksV(), inner->breaksV());
  checkBounds(moved, moved.patches(), rng, &informative, &total);
  int innerInformative = 0, innerTotal = 0;
  checkBounds(*inner, rng, &innerInformative, &innerTotal);
  EXPECT_EQ(informative, innerInformative);
  const TransformedSurface sheared(inner, shear);
  int shearedInformative = 0;
  total = 0;
  checkBounds(sheared, sheared.patches(), rng, &shearedInformative, &total);
  EXPECT_EQ(shearedInformative, 0);
  EXPECT_EQ(total, innerTotal);
}

INSTANTIATE_TEST_SUITE_P(Families, BoundsTest, testing::ValuesIn(test::allFamilies()),
                         [](const testing::TestParamInfo<Family>& i) { return i.param.name; });

TEST(NormalCone, FlatPatchIsANarrowCone) {
  const NurbsSurface s = bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0));
  const NormalCone c = normalCone(s);
  EXPECT_NEAR((c.axis - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_LT(c.halfAngle, 1e-6);
  EXPECT_FALSE(c.maySilhouette(Vec3::UnitZ()));
  EXPECT_TRUE(c.maySilhouette(Vec3::UnitX()));
  EXPECT_TRUE(c.maySilhouette(Vec3(1, 0, 1e-9).normalized()));
}

TEST(NormalCone, SphereOctantAndWholeSurfaces) {
  // One octant patch of a sphere: normals span the octant, the cone must
  // contain (1,0,0), (0,1,0), (0,0,1) and exclude (-1,-1,-1).
  const NurbsSurface s = sphere(Vec3::Zero(), 1.0);
  for (const BezierPatch& b : bezierPatches(s)) {
    const NormalCone c = normalCone(b.patch);
    const Vec3 mid = b.patch.evaluate(b.patch.domain().center().x(), b.patch.domain().center().y()).f.n;
    EXPECT_LE(angleBetween(mid, c.axis), c.halfAngle);
    EXPECT_LT(c.halfAngle, 0.5 * M_PI);  // octants are informative
  }
  // A whole sphere (not a Bézier patch): every direction may be a silhouette.
  const NormalCone all = normalCone(s);
  EXPECT_TRUE(all.maySilhouette(Vec3::UnitZ()));
  EXPECT_GE(all.halfAngle, 0.5 * M_PI);
}

TEST(NormalCone, MaySilhouetteGeometry) {
  NormalCone c;
  c.axis = Vec3::UnitZ();
  c.halfAngle = 0.3;
  // The great circle orthogonal to d is at angle asin(|axis . d|) from the axis.
  for (double a : {0.0, 0.2, 0.29, 0.31, 0.6, 1.2, 1.5707}) {
    const Vec3 d(std::sin(a), 0.0, std::cos(a));  // angle(d, axis) = a
    EXPECT_EQ(c.maySilhouette(d), 0.5 * M_PI - a <= 0.3) << a;
  }
}

}  // namespace
}  // namespace silimp
