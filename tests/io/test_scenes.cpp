// The scenes/ folder: the dinner scene has about forty faces whatever copy
// is read (STEP or IGES), its round things are exact surfaces of
// revolution, and every scene file loads.
#include <gtest/gtest.h>

#include <cmath>

#include "io/load.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

using test::sourcePath;

std::vector<Face> allFaces(const Scene& s) {
  std::vector<Face> f;
  for (const auto& o : s.objects) f.insert(f.end(), o.faces.begin(), o.faces.end());
  return f;
}

TEST(Scenes, DinnerStepAndIgesHoldTheSameFortySurfaces) {
  const Scene step = loadScene(sourcePath("scenes/dinner/dinner.json"));
  const Scene iges = loadScene(sourcePath("scenes/dinner/dinner-iges.json"));
  const auto a = allFaces(step), b = allFaces(iges);
  ASSERT_GE(a.size(), 35u);
  ASSERT_LE(a.size(), 45u);
  ASSERT_EQ(a.size(), b.size());
  int transparent = 0;
  for (const auto& o : step.objects) transparent += o.transparent ? int(o.faces.size()) : 0;
  EXPECT_EQ(transparent, 4);  // two wine glasses, two tumblers
  const double scale = step.bounds().diagonal();
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, b[k].name);
    const Domain da = a[k].surface->domain(), db = b[k].surface->domain();
    // Both copies keep their own parametrisation; IGES may store a face's
    // surface with u or v reversed (it has no face orientation of its own),
    // so a point must match under one of the four flips, with the outward
    // normals agreeing.
    // IGES writes reals with 9 significant digits: compare to 1e-7 of the scene.
    const double tol = 1e-7;
    if (std::abs(da.width() - db.width()) > tol * da.width() || std::abs(da.height() - db.height()) > tol * da.height()) {
      ADD_FAILURE() << a[k].name << ": parameter domains differ";
      continue;
    }
    int matched = 0;
    for (double s : {0.13, 0.5, 0.91})
      for (double t : {0.07, 0.5, 0.77}) {
        const SurfacePoint pa = a[k].surface->evaluate(da.u0 + s * da.width(), da.v0 + t * da.height());
        for (int flip = 0; flip < 4; ++flip) {
          const double sb = flip & 1 ? 1 - s : s, tb = flip & 2 ? 1 - t : t;
          const SurfacePoint pb = b[k].surface->evaluate(db.u0 + sb * db.width(), db.v0 + tb * db.height());
          if ((pa.d.p - pb.d.p).norm() < tol * scale && a[k].outward(pa.f.n).dot(b[k].outward(pb.f.n)) > 1 - 1e-6) {
            ++matched;
            break;
          }
        }
      }
    EXPECT_EQ(matched, 9) << a[k].name;
  }
}

// Points of one v-line of a revolved surface lie on one circle: the
// circumcircle of three of them passes through the rest.
TEST(Scenes, RoundThingsAreExactRevolutions) {
  const Scene step = loadScene(sourcePath("scenes/dinner/dinner.json"));
  int checked = 0;
  for (const Face& f : allFaces(step)) {
    const NurbsSurface* s = f.nurbs();
    ASSERT_TRUE(s);
    bool closedU = s->rational() && s->degreeU() == 2 && s->degreeV() >= 2;  // not the extruded table edge
    for (int j = 0; closedU && j < s->nV(); ++j) closedU = (s->pole(0, j) - s->pole(s->nU() - 1, j)).norm() < 1e-9;
    if (!closedU) continue;
    const Domain d = s->domain();
    for (double t : {0.2, 0.5, 0.8}) {
      const double v = d.v0 + t * d.height();
      const Vec3 A = s->point(d.u0 + 0.1 * d.width(), v), B = s->point(d.u0 + 0.4 * d.width(), v),
                 C = s->point(d.u0 + 0.75 * d.width(), v);
      const Vec3 ab = B - A, ac = C - A, n = ab.cross(ac);
      if (n.norm() < 1e-9 * ab.norm() * ac.norm()) continue;  // collapsed (a pole)
      const Vec3 centre = A + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2 * n.squaredNorm());
      const double r = (A - centre).norm();
      for (double q = 0.0; q < 1.0; q += 0.037) {
        const Vec3 p = s->point(d.u0 + q * d.width(), v);
        EXPECT_NEAR((p - centre).norm(), r, 1e-9 * (1 + r)) << f.name;
        EXPECT_NEAR((p - centre).dot(n.normalized()), 0.0, 1e-9 * (1 + r)) << f.name;
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(Scenes, MaskIsOneTrimmedBicubicWithFiftyByFiftyPoles) {
  const Scene s = loadScene(sourcePath("scenes/mask/mask.json"));
  const auto f = allFaces(s);
  ASSERT_EQ(f.size(), 1u);
  const NurbsSurface* n = f[0].nurbs();
  ASSERT_TRUE(n);
  EXPECT_EQ(n->degreeU(), 3);
  EXPECT_EQ(n->degreeV(), 3);
  EXPECT_EQ(n->nU(), 50);
  EXPECT_EQ(n->nV(), 50);
  ASSERT_TRUE(f[0].trim);
  EXPECT_GE(f[0].trim->loops().size(), 3u);  // outline and two eye holes
}

TEST(Scenes, EverySceneFileLoads) {
  for (const char* p : {"scenes/mask/mask-silhouettes.json", "scenes/wineglass/wineglass.json",
                        "scenes/wineglass/wineglass-isoclines.json", "scenes/wineglass/wineglass-orthoclines.json",
                        "scenes/wineglass/wineglass-curvature.json"}) {
    const Scene s = loadScene(sourcePath(p));
    EXPECT_GE(s.faceCount(), 1) << p;
  }
}

TEST(Scenes, TeapotFromSharedData) {
  SILIMP_NEED_SHARED_DATA();
  const Scene s = loadScene(sourcePath("scenes/teapot/teapot.json"));
  EXPECT_EQ(s.faceCount(), 32);
  EXPECT_EQ(s.unit, "in");
}

}  // namespace
}  // namespace silimp
