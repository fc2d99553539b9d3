// The coherence meter against a closed form: a sphere orbited about an axis
// through its centre. The visible hemisphere turns by the angle t between
// two frames' view axes, so the points that change sides fill two lunes of
// angle t: a share t / pi of the sphere (less in perspective, which sees a
// smaller cap). Strokes seeded by importance (uniform on a sphere) cover it
// evenly, so both the ray-cast and the drawn flip shares are t / pi, and
// the drawing adds almost no flicker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/animation.hpp"
#include "render/coherence.hpp"
#include "render_fixtures.hpp"

namespace silimp::test {
namespace {

struct Case {
  const char* name;
  Projection projection;
};

class SphereOrbit : public ::testing::TestWithParam<Case> {};

TEST_P(SphereOrbit, FlipsTheClosedFormShareAndAddsNoFlicker) {
  TestScene t;
  addSphere(t, Vec3::Zero(), 1.0);
  t.scene.style.isoclines = 3000;
  t.scene.style.orthoclines = 0;
  t.scene.style.silhouettes = true;
  t.scene.style.isoclineDirection = Vec3(0.3, 0.8, -0.5).normalized();
  t.scene.style.placement = SeedPlacement::Stratified;
  SceneRenderer renderer(t.scene);
  ASSERT_TRUE(renderer.keepsFixedStrokes());
  ViewRequest base{CameraSpec{}, 400, 400};
  base.camera.projection = GetParam().projection;
  base.camera.direction = Vec3(0.2, 1.0, -0.3).normalized();
  Orbit orbit;
  orbit.degrees = 12.0;
  orbit.frames = 7;  // 2 degree steps
  const AnimationFrames f = orbitFrames(renderer.prepared(), base, orbit, 30.0);
  CoherenceMeter meter(renderer.prepared(), renderer.fixedStrokes());
  ASSERT_GT(meter.samples(), 10000u);
  std::vector<FrameVisibility> seen;
  for (const CameraSpec& c : f.cameras) {
    const ViewRequest v{c, f.width, f.height};
    seen.push_back(meter.frame(prepareView(renderer.prepared(), v, RenderOptions{}), renderer.render(v)));
  }
  double drawn = 0.0, traced = 0.0;
  for (std::size_t k = 1; k < seen.size(); ++k) {
    const CoherenceMeter::Flips fl = meter.flips(seen[k - 1], seen[k]);
    drawn += fl.drawn;
    traced += fl.traced;
  }
  drawn /= seen.size() - 1;
  traced /= seen.size() - 1;
  // The seen cap (a hemisphere; in perspective the cap of angular radius
  // acos(R / D) from an eye D away) turns by the angle d between the
  // views' axes: the two caps differ by 4 R^2 d sin(radius), a share
  // d sin(radius) / pi of the sphere.
  const Vec3 a = (*f.cameras[0].target - *f.cameras[0].eye).normalized();
  const Vec3 b = (*f.cameras[1].target - *f.cameras[1].eye).normalized();
  const double turn = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  const double radius =
      GetParam().projection == Projection::Orthographic ? M_PI / 2 : std::acos(1.0 / f.cameras[0].eye->norm());
  const double expected = turn * std::sin(radius) / M_PI;
  EXPECT_NEAR(traced, expected, 0.15 * expected);
  EXPECT_NEAR(drawn, expected, 0.2 * expected);
  EXPECT_LT(drawn, 1.25 * traced);
}

INSTANTIATE_TEST_SUITE_P(All, SphereOrbit,
                         ::testing::Values(Case{"orthographic", Projection::Orthographic},
                                           Case{"perspective", Projection::Perspective}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace silimp::test
