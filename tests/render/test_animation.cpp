// Animation cameras: the keyframed path passes through its keys, is C1 at
// them (one-sided differences agree), and reproduces uniform motion at
// uneven key times exactly (the Catmull-Rom tangents of a straight line are
// its velocity). The orbit turns by equal steps about the up axis at one
// distance (or one orthographic height), and keeps the scene in the frame
// from every side. Also: isoclines of a fixed direction are the same
// strokes from every view.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "render/animation.hpp"
#include "render/camera.hpp"
#include "render_fixtures.hpp"

namespace silimp::test {
namespace {

CameraKey key(double t, const Vec3& eye, const Vec3& target, double fov = 35.0) {
  CameraKey k;
  k.time = t;
  k.camera.projection = Projection::Perspective;
  k.camera.eye = eye;
  k.camera.target = target;
  k.camera.fovDegrees = fov;
  return k;
}

CameraPath wiggly() {
  return CameraPath({key(0.0, Vec3(10, 0, 2), Vec3(0, 0, 0), 30), key(0.7, Vec3(0, 9, 3), Vec3(0.5, 0, 0), 45),
                     key(2.5, Vec3(-8, 1, 1), Vec3(0, 1, 0), 35), key(3.0, Vec3(-2, -7, 4), Vec3(0, 0, 1), 50)},
                    Vec3::UnitZ(), "path");
}

TEST(CameraPath, PassesThroughItsKeys) {
  const CameraPath p = wiggly();
  const std::vector<std::pair<double, Vec3>> keys{
      {0.0, Vec3(10, 0, 2)}, {0.7, Vec3(0, 9, 3)}, {2.5, Vec3(-8, 1, 1)}, {3.0, Vec3(-2, -7, 4)}};
  for (const auto& [t, eye] : keys) EXPECT_LT((*p.at(t).eye - eye).norm(), 1e-12) << t;
  EXPECT_NEAR(p.at(0.7).fovDegrees, 45.0, 1e-12);
  // Clamped outside its times.
  EXPECT_LT((*p.at(-5.0).eye - Vec3(10, 0, 2)).norm(), 1e-12);
  EXPECT_LT((*p.at(9.0).eye - Vec3(-2, -7, 4)).norm(), 1e-12);
}

TEST(CameraPath, IsC1AtItsKeys) {
  const CameraPath p = wiggly();
  const double h = 1e-6;
  for (double t : {0.7, 2.5}) {
    auto slope = [&](double a, double b, auto get) -> Vec3 { return (get(p.at(b)) - get(p.at(a))) / (b - a); };
    auto eye = [](const CameraSpec& c) { return Vec3(*c.eye); };
    auto target = [](const CameraSpec& c) { return Vec3(*c.target); };
    const Vec3 left = slope(t - h, t, eye), right = slope(t, t + h, eye);
    EXPECT_LT((left - right).norm(), 1e-4 * (1.0 + left.norm())) << t;
    EXPECT_GT(left.norm(), 1.0);  // it does move there
    EXPECT_LT((slope(t - h, t, target) - slope(t, t + h, target)).norm(), 1e-4) << t;
    const double fl = (p.at(t).fovDegrees - p.at(t - h).fovDegrees) / h;
    const double fr = (p.at(t + h).fovDegrees - p.at(t).fovDegrees) / h;
    EXPECT_NEAR(fl, fr, 1e-3 * (1.0 + std::abs(fl))) << t;
    // The orientation follows: forward's rate of turn agrees on both sides.
    auto forward = [&](double x) { return Vec3((*p.at(x).target - *p.at(x).eye).normalized()); };
    EXPECT_LT(((forward(t) - forward(t - h)) / h - (forward(t + h) - forward(t)) / h).norm(), 1e-3) << t;
  }
}

TEST(CameraPath, UniformMotionAtUnevenTimesIsExact) {
  const Vec3 p0(1, 2, 3), v(0.5, -1.0, 2.0);
  std::vector<CameraKey> keys;
  for (double t : {0.0, 0.3, 1.7, 2.0, 4.5}) keys.push_back(key(t, p0 + v * t, Vec3(0, 0, -20)));
  const CameraPath p(keys, Vec3::UnitZ(), "path");
  for (double t = 0.0; t <= 4.5; t += 0.05) EXPECT_LT((*p.at(t).eye - (p0 + v * t)).norm(), 1e-12) << t;
}

TEST(CameraPath, RejectsWhatCannotBeInterpolated) {
  const Vec3 up = Vec3::UnitZ();
  EXPECT_THROW(CameraPath({key(0, Vec3(1, 0, 0), Vec3::Zero())}, up, "p"), InputError);
  EXPECT_THROW(CameraPath({key(1, Vec3(1, 0, 0), Vec3::Zero()), key(1, Vec3(2, 0, 0), Vec3::Zero())}, up, "p"),
               InputError);
  CameraKey noEye = key(1, Vec3(1, 0, 0), Vec3::Zero());
  noEye.camera.eye.reset();
  EXPECT_THROW(CameraPath({key(0, Vec3(1, 0, 0), Vec3::Zero()), noEye}, up, "p"), InputError);
  CameraKey ortho = key(1, Vec3(2, 0, 0), Vec3::Zero());
  ortho.camera.projection = Projection::Orthographic;
  EXPECT_THROW(CameraPath({key(0, Vec3(1, 0, 0), Vec3::Zero()), ortho}, up, "p"), InputError);
  try {
    CameraPath({key(0, Vec3(1, 0, 0), Vec3::Zero()), key(1, Vec3::Zero(), Vec3::Zero())}, up, "cams.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cams.json: key 1"), std::string::npos) << e.what();
  }
}

// Every framing vertex of the scene lies inside the picture, less a pixel.
void expectInside(const PreparedScene& scene, const CameraSpec& spec, int w, int h) {
  const Camera c = Camera::frame(spec, framingVertices(scene), w, h);
  for (const auto& part : framingVertices(scene))
    for (const Vec3& p : part) {
      const ScreenPoint s = c.project(p);
      ASSERT_TRUE(s.x > -1 && s.x < w + 1 && s.y > -1 && s.y < h + 1 && s.depth > 0) << s.x << " " << s.y;
    }
}

class Orbits : public ::testing::TestWithParam<Projection> {};

TEST_P(Orbits, TurnByEqualStepsAtOneScaleWithTheSceneInFrame) {
  const PreparedScene scene = prepareTestScene(sceneTorusAndSphere());
  ViewRequest base{CameraSpec{}, 300, 200};
  base.camera.projection = GetParam();
  base.camera.direction = Vec3(0.3, 1.0, -0.5).normalized();
  Orbit orbit;
  orbit.frames = 24;
  const AnimationFrames f = orbitFrames(scene, base, orbit, 24.0);
  ASSERT_EQ(f.cameras.size(), 24u);
  EXPECT_EQ(f.width, 300);
  EXPECT_EQ(f.height, 200);
  const Vec3 axis = *f.cameras[0].up, target = *f.cameras[0].target;
  const double step = 2 * M_PI / 24;
  auto dir = [&](int k) { return Vec3((*f.cameras[k].target - *f.cameras[k].eye).normalized()); };
  for (int k = 0; k < 24; ++k) {
    const CameraSpec& c = f.cameras[k];
    EXPECT_LT((*c.target - target).norm(), 1e-12);
    EXPECT_NEAR((*c.eye - target).norm(), (*f.cameras[0].eye - target).norm(), 1e-9);
    EXPECT_NEAR(dir(k).dot(axis), dir(0).dot(axis), 1e-12);  // the same height
    EXPECT_NEAR(f.times[k], k / 24.0, 1e-15);
    // The horizontal parts turn by one step, anticlockwise about the axis.
    const int n = (k + 1) % 24;  // the last frame steps on to the first
    Vec3 a = dir(k) - axis * dir(k).dot(axis), b = dir(n) - axis * dir(n).dot(axis);
    a.normalize();
    b.normalize();
    EXPECT_NEAR(std::atan2(a.cross(b).dot(axis), a.dot(b)), step, 1e-9) << k;
    if (GetParam() == Projection::Orthographic) {
      ASSERT_TRUE(c.viewHeight);
      EXPECT_EQ(*c.viewHeight, *f.cameras[0].viewHeight);
    }
    expectInside(scene, c, f.width, f.height);
  }
}

TEST_P(Orbits, ElevationAndPartTurnsEndWhereAsked) {
  const PreparedScene scene = prepareTestScene(sceneTorusAndSphere());
  ViewRequest base{CameraSpec{}, 256, 256};
  base.camera.projection = GetParam();
  Orbit orbit;
  orbit.degrees = 90.0;
  orbit.elevationDegrees = 20.0;
  orbit.frames = 5;
  const AnimationFrames f = orbitFrames(scene, base, orbit, 30.0);
  ASSERT_EQ(f.cameras.size(), 5u);
  const Vec3 axis = *f.cameras[0].up;
  auto dir = [&](int k) { return Vec3((*f.cameras[k].target - *f.cameras[k].eye).normalized()); };
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(std::asin(-dir(k).dot(axis)) * 180 / M_PI, 20.0, 1e-9);
  Vec3 a = dir(0) - axis * dir(0).dot(axis), b = dir(4) - axis * dir(4).dot(axis);
  EXPECT_NEAR(std::atan2(a.normalized().cross(b.normalized()).dot(axis), a.normalized().dot(b.normalized())), M_PI / 2,
              1e-9);
}

INSTANTIATE_TEST_SUITE_P(All, Orbits, ::testing::Values(Projection::Perspective, Projection::Orthographic),
                         [](const auto& info) {
                           return info.param == Projection::Perspective ? std::string("perspective")
                                                                        : std::string("orthographic");
                         });

// With a fixed isocline direction the importance strokes are fixed strokes:
// every view draws the very same ones, and none of its own.
TEST(FixedIsoclines, AreTheSameStrokesFromEveryView) {
  TestScene t = sceneTorusAndSphere();
  t.scene.style.isoclines = 200;
  t.scene.style.orthoclines = 0;
  t.scene.style.isoclineDirection = Vec3(0.2, 0.9, -0.4).normalized();
  const SceneRenderer renderer(t.scene);
  std::vector<std::vector<Vec3>> seen;
  for (const Vec3& d : {Vec3(0, 1, -0.3), Vec3(1, 0.2, -0.5)}) {
    ViewRequest v{t.scene.camera, 200, 200};
    v.camera.direction = d.normalized();
    const RenderResult r = renderer.render(v);
    std::vector<Vec3> points;
    for (const Stroke& s : r.strokes)
      if (s.kind == StrokeKind::Isocline)
        for (const StrokeVertex& p : s.points) points.push_back(p.p);
    ASSERT_GT(points.size(), 200u);
    seen.push_back(points);
  }
  EXPECT_EQ(seen[0], seen[1]);
  std::size_t fixed = 0;
  const Vec3 d = *t.scene.style.isoclineDirection;
  for (const Stroke& s : renderer.fixedStrokes().strokes) {
    if (s.kind != StrokeKind::Isocline) continue;
    ++fixed;
    // An isocline of d: N.d holds its seed's value along it.
    for (const StrokeVertex& p : s.points) ASSERT_NEAR(p.n.dot(d), s.points[0].n.dot(d), 0.02);
  }
  EXPECT_GT(fixed, 50u);
}

}  // namespace
}  // namespace silimp::test
