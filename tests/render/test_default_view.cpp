// Default views of files nobody here modelled: the bare `render FILE
// --width 512` looks down on every shared mesh and CAD file from above its
// base plane, frames it with the margin on all four sides (the height
// following the width); a scan is shown the side its scanner saw.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <regex>

#include "io/load.hpp"
#include "mesh/mesh_fixtures.hpp"
#include "render/front_view.hpp"
#include "render/render_scene.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

class DefaultView : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { SILIMP_NEED_SHARED_DATA(); }
};

TEST_P(DefaultView, LooksDownFromAboveTheBaseAndKeepsTheMarginAllRound) {
  const Scene scene = loadScene(sharedData(GetParam()));
  const PreparedScene prepared(scene);
  const SceneView view = prepareView(prepared, ViewRequest{scene.camera, 512, 0}, RenderOptions{});
  const Camera& cam = view.camera;
  const Vec3 up = cameraSpecFor(scene).up.value_or(Vec3::UnitZ());
  EXPECT_LT(cam.forward().dot(up), -0.3) << "does not look down";
  double base = HUGE_VAL, xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
  for (const auto& part : view.tessellation.vertices())
    for (const Vec3& p : part) {
      base = std::min(base, p.dot(up));
      const ScreenPoint q = cam.project(p);
      xlo = std::min(xlo, q.x), xhi = std::max(xhi, q.x), ylo = std::min(ylo, q.y), yhi = std::max(yhi, q.y);
    }
  EXPECT_GT(cam.eye().dot(up), base) << "the eye is below the base plane";
  EXPECT_EQ(cam.width(), 512);
  const double mx = scene.camera.margin * cam.width(), my = scene.camera.margin * cam.height();
  // Within a pixel and a half of the margin, on every side.
  EXPECT_NEAR(xlo, mx, 1.5);
  EXPECT_NEAR(cam.width() - xhi, mx, 1.5);
  EXPECT_NEAR(ylo, my, 1.5);
  EXPECT_NEAR(cam.height() - yhi, my, 1.5);
}

INSTANTIATE_TEST_SUITE_P(
    SharedFiles, DefaultView,
    testing::Values("cad/step/screw.step", "cad/step/linkrods.step", "cad/step/trj2_io1-ca-214.stp",
                    "cad/step/bug27693_cornetta-step.stp", "cad/iges/bearing.iges", "cad/iges/hammer.iges",
                    "cad/iges/sunglasses_lens.igs", "cad/iges/ship_kcs.igs", "cad/iges/marsCapsule.igs",
                    "cad/irit/ai_b58.step", "cad/irit/ih_pawns.itd", "cad/irit/il_dish.step", "cad/irit/ir_wdgls.step",
                    "mesh/stanford-bunny.obj", "mesh/armadillo.obj", "mesh/cow.obj", "mesh/face.obj",
                    "mesh/fandisk.off", "mesh/bob/bob_tri.obj", "mesh/spot/spot_triangulated.obj"),
    [](const testing::TestParamInfo<std::string>& i) {
      return std::regex_replace(i.param, std::regex("[^A-Za-z0-9]"), "_");
    });

// A scan open at the back: the front half of a sphere, facing +x, as a mesh.
// The default eye is on the side its normals face, the side a scanner saw;
// a whole sphere has no front.
SceneObject sphereMesh(bool frontHalfOnly) {
  auto mesh = std::make_shared<TriMesh>();
  constexpr int rings = 24, segments = 48;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const double theta = M_PI * i / rings, phi = (frontHalfOnly ? M_PI : 2 * M_PI) * j / segments - M_PI / 2;
      // y up; +x is the front at phi = 0.
      mesh->positions.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * (segments + 1) + j, b = a + segments + 1;
      mesh->triangles.emplace_back(a, b, a + 1);
      mesh->triangles.emplace_back(a + 1, b, b + 1);
    }
  SceneObject o;
  o.mesh = mesh;
  return o;
}

TEST(DefaultView, AScanIsSeenFromTheSideItsScannerSaw) {
  Scene bust;
  bust.objects.push_back(sphereMesh(true));
  const std::optional<Vec3> front = scanFront(bust, Vec3::UnitY());
  ASSERT_TRUE(front);
  EXPECT_GT(front->x(), 0.99) << front->transpose();
  const PreparedScene prepared(bust);
  const Camera cam = prepareView(prepared, ViewRequest{bust.camera, 512, 512}, RenderOptions{}).camera;
  EXPECT_LT(cam.forward().dot(*front), -0.5) << cam.forward().transpose();
  EXPECT_LT(cam.forward().y(), -0.3);
  Scene ball;
  ball.objects.push_back(sphereMesh(false));
  EXPECT_FALSE(scanFront(ball, Vec3::UnitY()));
}

// A closed shape is seen from its detailed side (render/front_view.hpp): a
// sphere (meshes only, so y up) made rough around one horizontal direction,
// where its importance gathers. The default eye is at +x, +z; the view turns
// to the rough side when the default does not see it, and keeps the default
// when it does or when nothing tells the sides apart.
struct RoughSide {
  std::string name;
  Vec3 rough;  // horizontal centre of the rough cap; zero: smooth all over; (1, 1, 1): rough all over
  bool turns;  // the default is expected to turn towards `rough`
};

class FrontView : public testing::TestWithParam<RoughSide> {};

TEST_P(FrontView, ClosedShapesAreSeenFromTheirDetailedSide) {
  const RoughSide& c = GetParam();
  auto mesh = std::make_shared<TriMesh>(icosphere(4));
  const bool everywhere = c.rough == Vec3(1, 1, 1);
  for (int v = 0; v < mesh->vertexCount(); ++v)
    if (c.rough.squaredNorm() > 0.0 && (everywhere || mesh->positions[v].dot(c.rough) > 0.5))
      mesh->positions[v] *= v % 2 ? 1.04 : 0.96;
  Scene scene;
  scene.objects.emplace_back().mesh = mesh;
  const PreparedScene prepared(scene);
  const Vec3 base = *cameraSpecFor(scene).direction;
  const Vec3 chosen = *viewSpecFor(prepared, scene.camera).direction;
  EXPECT_DOUBLE_EQ(chosen.y(), base.y()) << "the height changed";
  EXPECT_NEAR(chosen.norm(), 1.0, 1e-12);
  if (!c.turns) {
    EXPECT_EQ(chosen, base) << chosen.transpose();
    return;
  }
  EXPECT_GT(base.dot(c.rough), 0.0) << "the fixture's rough side should be out of the default's sight";
  EXPECT_LT(chosen.dot(c.rough), -0.3) << chosen.transpose();
  EXPECT_GT(visibleImportance(prepared, chosen), 1.2 * visibleImportance(prepared, base));
  // The camera of the view itself looks that way.
  const Camera cam = prepareView(prepared, ViewRequest{scene.camera, 256, 256}, RenderOptions{}).camera;
  EXPECT_LT((cam.forward() - chosen).norm(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Sides, FrontView,
                         testing::Values(RoughSide{"back", Vec3(0, 0, -1), true},
                                         RoughSide{"left", Vec3(-1, 0, 0), true},
                                         RoughSide{"seen", Vec3(0, 0, 1), false},
                                         RoughSide{"smooth", Vec3::Zero(), false},
                                         RoughSide{"everywhere", Vec3(1, 1, 1), false}),
                         [](const testing::TestParamInfo<RoughSide>& i) { return i.param.name; });

// A view set in the scene is kept, however plain the side it shows.
TEST(FrontView, AGivenDirectionIsKept) {
  auto mesh = std::make_shared<TriMesh>(icosphere(4));
  for (int v = 0; v < mesh->vertexCount(); ++v)
    if (mesh->positions[v].z() < -0.5) mesh->positions[v] *= v % 2 ? 1.04 : 0.96;
  Scene scene;
  scene.objects.emplace_back().mesh = mesh;
  scene.camera.direction = Vec3(0, -1, -1).normalized();
  const PreparedScene prepared(scene);
  EXPECT_EQ(*viewSpecFor(prepared, scene.camera).direction, *scene.camera.direction);
}

}  // namespace
}  // namespace silimp::test
