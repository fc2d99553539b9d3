// generateStrokes (paper Algorithm 1 for a scene): every kind the style asks
// for, per-vertex data, thresholds, separation, importance: false, and the
// same strokes on one thread as on two.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "nurbs/construct.hpp"
#include "strokes/generate.hpp"
#include "strokes/shading.hpp"
#include "stroke_test_support.hpp"

namespace silimp {
namespace {

SceneObject surfaceObject(std::string name, std::vector<Face> faces) {
  SceneObject o;
  o.name = std::move(name);
  o.faces = std::move(faces);
  return o;
}

Scene testScene() {
  SceneObject mesh;
  mesh.name = "ball";
  mesh.mesh = std::make_shared<const TriMesh>(test::sphereMesh(Vec3(0, 4, 0), 1.0, 16));
  Scene s = test::sceneOf({surfaceObject("sphere", {test::makeFace(sphere(Vec3(0, 0, 0), 1.0))}),
                           surfaceObject("torus", {test::makeFace(torus(Vec3(4, 0, 0), 1.5, 0.5))}),
                           surfaceObject("patch", {test::makeFace(test::randomRationalSurface(7))}), mesh});
  s.style.isoclines = 300;
  s.style.orthoclines = 300;
  s.style.curvatureLines = 100;
  s.style.isoparametric = 60;
  return s;
}

ViewSpec view() {
  ViewSpec v;
  v.direction = Vec3(0.3, -0.4, -1).normalized();
  return v;
}

// The strokes of a scene with hand-made importance.
std::vector<Stroke> strokesOf(const Scene& scene, const SceneImportance& imp, const ViewSpec& v) {
  return generateStrokes(PreparedScene(scene, imp), v);
}

TEST(Generate, EveryKindWithConsistentVertices) {
  const Scene scene = testScene();
  const SceneImportance imp = test::handMadeImportance(scene);
  const PreparedScene prepared(scene, imp);
  const auto strokes = generateStrokes(prepared, view());
  std::set<StrokeKind> kinds;
  for (const Stroke& s : strokes) {
    kinds.insert(s.kind);
    ASSERT_GE(s.points.size(), 2u);
    const int object = prepared.objectOf(s.part);
    const SceneObject& obj = scene.objects[object];
    for (const StrokeVertex& v : s.points) {
      EXPECT_TRUE(v.p.allFinite());
      EXPECT_NEAR(v.n.norm(), 1.0, 1e-9);
      EXPECT_GE(v.importance, 0.0f);
      EXPECT_LE(v.importance, 1.0f);
      EXPECT_NEAR(v.tone, shadingTone(v.n, scene.lights), 1e-6);
      if (obj.mesh) {
        EXPECT_EQ(prepared.kind(s.part), PartKind::Mesh);
        ASSERT_GE(v.mesh.triangle, 0);
      } else {
        ASSERT_EQ(prepared.kind(s.part), PartKind::Surface);
        EXPECT_EQ(v.mesh.triangle, -1);
        const int face = prepared.surface(s.part).faceIndex;
        const Face& f = obj.faces[face];
        const SurfacePoint sp = f.surface->evaluate(v.uv.x(), v.uv.y());
        EXPECT_LT((sp.d.p - v.p).norm(), 1e-9);
        EXPECT_NEAR(v.n.dot(f.outward(sp.f.n)), 1.0, 1e-9);
        EXPECT_NEAR(v.importance, imp.objects[object].faces[face].sample(v.uv.x(), v.uv.y()), 1e-6);
      }
    }
  }
  for (StrokeKind k : {StrokeKind::Silhouette, StrokeKind::Boundary, StrokeKind::Isocline, StrokeKind::Orthocline,
                       StrokeKind::Curvature, StrokeKind::Isoparametric})
    EXPECT_TRUE(kinds.count(k)) << strokeKindName(k);
  // Sorted by (kind, part).
  for (std::size_t i = 1; i < strokes.size(); ++i)
    EXPECT_LE(std::tuple(int(strokes[i - 1].kind), strokes[i - 1].part), std::tuple(int(strokes[i].kind), strokes[i].part));
}

TEST(Generate, SameStrokesOnOneAndTwoThreads) {
  const Scene scene = testScene();
  const SceneImportance imp = test::handMadeImportance(scene);
  std::vector<Stroke> a, b;
  {
    ThreadLimit one(1);
    a = strokesOf(scene, imp, view());
  }
  {
    ThreadLimit two(2);
    b = strokesOf(scene, imp, view());
  }
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].kind, b[i].kind);
    ASSERT_EQ(a[i].points.size(), b[i].points.size());
    for (std::size_t k = 0; k < a[i].points.size(); ++k) ASSERT_EQ(a[i].points[k].p, b[i].points[k].p);
  }
  // Another seed moves the seeded strokes.
  Scene other = scene;
  other.style.seed = 2;
  const auto c = strokesOf(other, imp, view());
  bool differ = c.size() != a.size();
  for (std::size_t i = 0; !differ && i < a.size(); ++i)
    differ = a[i].points.size() != c[i].points.size() || a[i].points[0].p != c[i].points[0].p;
  EXPECT_TRUE(differ);
}

TEST(Generate, ObjectsWithoutImportanceGetOnlyLines) {
  Scene scene = testScene();
  scene.objects[1].importance = false;
  scene.objects[3].importance = false;
  const SceneImportance imp = test::handMadeImportance(scene);
  bool silhouette = false;
  const PreparedScene prepared(scene, imp);
  for (const Stroke& s : generateStrokes(prepared, view())) {
    const int object = prepared.objectOf(s.part);
    if (object != 1 && object != 3) continue;
    EXPECT_TRUE(s.kind == StrokeKind::Silhouette || s.kind == StrokeKind::Boundary || s.kind == StrokeKind::Crease)
        << strokeKindName(s.kind);
    silhouette |= s.kind == StrokeKind::Silhouette;
  }
  EXPECT_TRUE(silhouette);
}

TEST(Generate, ThresholdKeepsImportanceStrokesInImportantParts) {
  Scene scene = testScene();
  scene.style.threshold = 0.6;
  const SceneImportance imp = test::handMadeImportance(scene);
  int n = 0;
  for (const Stroke& s : strokesOf(scene, imp, view())) {
    if (s.kind != StrokeKind::Isocline && s.kind != StrokeKind::Curvature) continue;
    ++n;
    for (const StrokeVertex& v : s.points) EXPECT_GE(v.importance, 0.6f - 1e-6f);
  }
  EXPECT_GT(n, 50);
}

TEST(Generate, SeparationKeepsStrokesApart) {
  Scene scene = testScene();
  scene.style.orthoclines = scene.style.curvatureLines = scene.style.isoparametric = 0;
  scene.style.isoclines = 2000;
  scene.style.separation = 0.01;
  scene.style.silhouettes = scene.style.boundaries = scene.style.creases = false;
  const SceneImportance imp = test::handMadeImportance(scene);
  const auto strokes = strokesOf(scene, imp, view());
  const double r = 0.01 * scene.bounds().diagonal();
  ASSERT_GT(strokes.size(), 20u);
  for (std::size_t i = 0; i < strokes.size(); ++i)
    for (std::size_t j = i + 1; j < strokes.size(); ++j)
      for (const StrokeVertex& a : strokes[i].points)
        for (const StrokeVertex& b : strokes[j].points) ASSERT_GT((a.p - b.p).norm(), 0.9 * r);
  // Without separation there are more strokes, and some come closer.
  scene.style.separation = 0.0;
  EXPECT_GT(strokesOf(scene, imp, view()).size(), strokes.size());
}

TEST(Generate, PerspectiveIsoclinesUseTheDirectionToTheEyeAtTheSeed) {
  Scene scene = test::sceneOf({surfaceObject("torus", {test::makeFace(torus(Vec3(0, 0, 0), 2.0, 0.8))})});
  scene.style.isoclines = 60;
  scene.style.orthoclines = 0;
  scene.style.silhouettes = scene.style.boundaries = scene.style.creases = false;
  const SceneImportance imp = test::handMadeImportance(scene);
  ViewSpec v;
  v.projection = Projection::Perspective;
  v.eye = Vec3(3, -8, 5);
  v.direction = -v.eye.normalized();
  const auto strokes = strokesOf(scene, imp, v);
  ASSERT_GT(strokes.size(), 30u);
  const Face& f = scene.objects[0].faces[0];
  for (const Stroke& s : strokes) {
    // Some vertex is the seed: N.d is constant for d from one of them.
    double best = 1e300;
    for (const StrokeVertex& seed : s.points) {
      const Vec3 d = (seed.p - v.eye).normalized();
      const double f0 = f.surface->evaluate(seed.uv.x(), seed.uv.y()).f.n.dot(d);
      double worst = 0;
      for (const StrokeVertex& x : s.points)
        worst = std::max(worst, std::abs(f.surface->evaluate(x.uv.x(), x.uv.y()).f.n.dot(d) - f0));
      best = std::min(best, worst);
    }
    EXPECT_LT(best, 1e-6);
  }
}

TEST(Generate, ShadingStrokesGoWhereItIsDark) {
  Scene scene = test::sceneOf({surfaceObject("sphere", {test::makeFace(sphere(Vec3(0, 0, 0), 1.0))})});
  scene.style.isoclines = 0;
  scene.style.orthoclines = 400;
  scene.style.strokeLength = 0.01;
  const SceneImportance imp = test::handMadeImportance(scene);
  double dark = 0, light = 0;
  for (bool inverse : {false, true}) {
    scene.style.inverseShading = inverse;
    double sum = 0;
    int n = 0;
    for (const Stroke& s : strokesOf(scene, imp, view()))
      if (s.kind == StrokeKind::Orthocline) sum += s.points[s.points.size() / 2].tone, ++n;
    ASSERT_GT(n, 100);
    (inverse ? light : dark) = sum / n;
  }
  // On a sphere lit by one light the tone t has area mean 3/4 and E[t^2] =
  // 2/3; seeds by t x area see mean E[t^2]/E[t] = 8/9, seeds by (1 - t) x
  // area see (E[t] - E[t^2]) / (1 - E[t]) = 1/3.
  EXPECT_GT(dark, 0.8);
  EXPECT_LT(light, 0.6);
}

// The view-independent strokes are made once: every view's strokes hold
// them unchanged (and only them of their kinds), the rest is traced per
// view, and the two halves give what one call gives.
TEST(Generate, FixedStrokesAreSharedByEveryView) {
  const Scene scene = testScene();
  const PreparedScene prepared(scene, test::handMadeImportance(scene));
  const FixedStrokes fixed = fixedStrokes(prepared);
  ASSERT_FALSE(fixed.strokes.empty());
  ASSERT_EQ(static_cast<int>(fixed.isoclineSeeds.size()), scene.style.isoclines);
  ViewSpec other;
  other.direction = Vec3(-0.7, 0.2, -0.5).normalized();
  std::vector<std::vector<Stroke>> views;
  for (const ViewSpec& v : {view(), other}) {
    const auto all = generateStrokes(prepared, fixed, v);
    const auto once = generateStrokes(prepared, v);
    ASSERT_EQ(all.size(), once.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
      ASSERT_EQ(all[i].kind, once[i].kind);
      ASSERT_EQ(all[i].part, once[i].part);
      ASSERT_EQ(all[i].points.size(), once[i].points.size());
      for (std::size_t k = 0; k < all[i].points.size(); ++k) ASSERT_EQ(all[i].points[k].p, once[i].points[k].p);
    }
    std::vector<const Stroke*> kept;
    for (const Stroke& s : all)
      if (s.kind != StrokeKind::Silhouette && s.kind != StrokeKind::Isocline) kept.push_back(&s);
    ASSERT_EQ(kept.size(), fixed.strokes.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      ASSERT_EQ(kept[i]->kind, fixed.strokes[i].kind);
      ASSERT_EQ(kept[i]->points.size(), fixed.strokes[i].points.size());
      ASSERT_EQ(kept[i]->points.front().p, fixed.strokes[i].points.front().p);
    }
    views.push_back(all);
  }
  // Silhouettes follow the view.
  auto firstSilhouette = [](const std::vector<Stroke>& s) {
    for (const Stroke& x : s)
      if (x.kind == StrokeKind::Silhouette) return x.points.front().p;
    return Vec3(Vec3::Zero());
  };
  EXPECT_GT((firstSilhouette(views[0]) - firstSilhouette(views[1])).norm(), 1e-3);
}

TEST(Generate, EmptyAndBadScenes) {
  Scene empty;
  EXPECT_TRUE(strokesOf(empty, SceneImportance{}, view()).empty());
  Scene s = testScene();
  s.style.strokeLength = -1;
  EXPECT_THROW(strokesOf(s, test::handMadeImportance(s), view()), InputError);
}

}  // namespace
}  // namespace silimp
