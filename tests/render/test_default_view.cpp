// Default views of files nobody here modelled: the bare `render FILE
// --width 512` looks down on every shared mesh and CAD file from above its
// base plane, frames it with the margin on all four sides (the height
// following the width); a scan is shown the side its scanner saw.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "io/load.hpp"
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

}  // namespace
}  // namespace silimp::test
