// SceneRenderer: a prepared scene drawn from many views. A kept renderer's
// view is the same picture as a one-shot render of the scene with that
// camera; views drawn at the same time from several threads are the same as
// drawn one after another; the fixed strokes are made once.
#include <gtest/gtest.h>

#include <thread>

#include "nurbs/construct.hpp"
#include "render/render_scene.hpp"
#include "render/svg_writer.hpp"
#include "render_fixtures.hpp"

namespace silimp::test {
namespace {

Scene twoObjects() {
  TestScene t;
  addSphere(t, Vec3(0, 0, 0), 1.0);
  addTorus(t, Vec3(2.5, 0.3, 0), 1.0, 0.3);
  addMesh(t, icosphereMesh(Vec3(-2.5, 0, 0.4), 0.8, 2));
  Scene s = t.scene;
  s.width = 320;
  s.height = 240;
  s.style.isoclines = 300;
  s.style.orthoclines = 300;
  s.style.curvatureLines = 50;
  return s;
}

ViewRequest viewFrom(const Scene& s, const Vec3& d) {
  ViewRequest v{s.camera, s.width, s.height};
  v.camera.direction = d.normalized();
  return v;
}

TEST(SceneRenderer, AKeptRendererDrawsWhatAFreshRenderDraws) {
  const Scene scene = twoObjects();
  const SceneRenderer renderer(scene);
  for (const Vec3& d : {Vec3(0.2, 1.0, -0.4), Vec3(-1.0, 0.3, -0.2), Vec3(0.1, -0.2, -1.0)}) {
    Scene alone = scene;
    alone.camera.direction = d.normalized();
    const std::string kept = svgDocument(renderer.render(viewFrom(scene, d)).drawing);
    const std::string fresh = svgDocument(renderScene(alone).drawing);
    EXPECT_EQ(kept, fresh) << d.transpose();
  }
}

TEST(SceneRenderer, ViewsInParallelAreViewsInTurn) {
  const Scene scene = twoObjects();
  const SceneRenderer renderer(scene);
  const std::vector<Vec3> dirs{Vec3(0.2, 1.0, -0.4), Vec3(-1.0, 0.3, -0.2), Vec3(0.7, -0.5, -0.6)};
  std::vector<std::string> inTurn, together(dirs.size());
  for (const Vec3& d : dirs) inTurn.push_back(svgDocument(renderer.render(viewFrom(scene, d)).drawing));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    threads.emplace_back([&, i] { together[i] = svgDocument(renderer.render(viewFrom(scene, dirs[i])).drawing); });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(inTurn, together);
  // Different views, different pictures.
  EXPECT_NE(inTurn[0], inTurn[1]);
}

TEST(SceneRenderer, FixedStrokesAreMadeOnceAndDrawnInEveryView) {
  const Scene scene = twoObjects();
  const SceneRenderer renderer(scene);
  const FixedStrokes& fixed = renderer.fixedStrokes();
  ASSERT_FALSE(fixed.strokes.empty());
  for (const Vec3& d : {Vec3(0.2, 1.0, -0.4), Vec3(-1.0, 0.3, -0.2)}) {
    const RenderResult r = renderer.render(viewFrom(scene, d));
    std::size_t found = 0;
    for (const Stroke& s : r.strokes)
      if (s.kind == StrokeKind::Orthocline || s.kind == StrokeKind::Curvature || s.kind == StrokeKind::Boundary)
        ++found;
    std::size_t expected = 0;
    for (const Stroke& s : fixed.strokes)
      if (s.kind == StrokeKind::Orthocline || s.kind == StrokeKind::Curvature || s.kind == StrokeKind::Boundary)
        ++expected;
    EXPECT_EQ(found, expected);
    EXPECT_EQ(r.ms.importance, 0.0);  // a view computes no importance
  }
  EXPECT_GT(renderer.preparation().importance, 0.0);
}

}  // namespace
}  // namespace silimp::test
