// Hidden-line removal against ray-cast ground truth: analytic intersections
// with spheres, tori and rectangles, Moller-Trumbore on meshes.
#include <gtest/gtest.h>

#include "render/render_scene.hpp"
#include "render_fixtures.hpp"

namespace silimp::test {
namespace {

struct VisCase {
  std::string scene;
  Projection projection;
  bool defaultView;  // else a view from the side, slightly below
};

void PrintTo(const VisCase& c, std::ostream* os) {
  *os << c.scene << (c.projection == Projection::Orthographic ? " orthographic" : " perspective")
      << (c.defaultView ? " default view" : " side view");
}

std::string caseName(const testing::TestParamInfo<VisCase>& info) {
  return info.param.scene + (info.param.projection == Projection::Orthographic ? "_ortho" : "_persp") +
         (info.param.defaultView ? "_default" : "_side");
}

TestScene build(const VisCase& c) {
  for (auto& [name, make] : allScenes())
    if (name == c.scene) {
      TestScene t = make();
      t.scene.width = 400;
      t.scene.height = 320;
      t.scene.camera.projection = c.projection;
      if (!c.defaultView) t.scene.camera.direction = Vec3(-0.3, 1.0, 0.25);
      return t;
    }
  throw std::runtime_error("no scene " + c.scene);
}

class VisibilityTruth : public testing::TestWithParam<VisCase> {};

TEST_P(VisibilityTruth, AgreesWithRayCasting) {
  TestScene t = build(GetParam());
  RenderOptions opt;
  const SceneView view = prepareView(t.scene, opt);
  addIsoLines(t, 12, 12, 400);
  addSphereSilhouettes(t, view.camera, 1000);
  addRectangleBoundaries(t, 200);
  addMeshEdges(t, StrokeKind::Isoparametric);
  ASSERT_FALSE(t.strokes.empty());
  const RenderResult r = renderStrokes(t.scene, view, t.strokes, opt);
  const double diag = t.scene.bounds().diagonal();
  const Agreement a = compareWithTruth(t, view.camera, r.pieces, 200, 2e-4 * diag);
  EXPECT_GT(a.truthVisible, 0.0);
  // Something is hidden in each scene, so a "draw everything" renderer fails.
  double total = 0.0;
  for (const Stroke& s : t.strokes)
    for (std::size_t k = 1; k < s.points.size(); ++k) {
      const ScreenPoint a0 = view.camera.project(s.points[k - 1].p), a1 = view.camera.project(s.points[k].p);
      total += std::hypot(a1.x - a0.x, a1.y - a0.y);
    }
  EXPECT_LT(a.truthVisible, 0.9 * total);
  EXPECT_GE(a.fraction(), 0.99) << "visible by truth " << a.truthVisible << ", rendered " << a.rendered
                                << ", disagreeing " << a.disagree;
}

INSTANTIATE_TEST_SUITE_P(Scenes, VisibilityTruth,
                         testing::Values(VisCase{"spheres", Projection::Orthographic, true},
                                         VisCase{"spheres", Projection::Perspective, true},
                                         VisCase{"spheres", Projection::Orthographic, false},
                                         VisCase{"torus", Projection::Orthographic, true},
                                         VisCase{"torus", Projection::Perspective, false},
                                         VisCase{"meshes", Projection::Orthographic, true},
                                         VisCase{"meshes", Projection::Perspective, false},
                                         VisCase{"transparent", Projection::Orthographic, true}),
                         caseName);

}  // namespace
}  // namespace silimp::test
