// Hatching of flat faces (strokes/hatching.hpp) against the plane's closed
// forms: a unit square with a round hole, at a light tone (one family) and
// a dark one (crossed). Lines run along the light's direction in the plane,
// lie on their world-fixed levels, keep out of the hole, and their total
// length is the face's area over the spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "nurbs/construct.hpp"
#include "strokes/hatching.hpp"
#include "stroke_test_support.hpp"

namespace silimp::test {
namespace {

TEST(FlatNormal, IsFoundOnPlanesOnly) {
  TessellationOptions to;
  to.tolerance = 1e-3;
  const FaceTessellation plane = tessellateFace(squareWithHole(0.2), to);
  const std::optional<Vec3> n = flatNormal(plane);
  ASSERT_TRUE(n);
  EXPECT_NEAR(std::abs(n->z()), 1.0, 1e-12);
  EXPECT_FALSE(flatNormal(tessellateFace(makeFace(sphere(Vec3::Zero(), 1.0)), to)));
  EXPECT_FALSE(flatNormal(tessellateFace(makeFace(cylinder(Vec3::Zero(), 1.0, 0.0, 1.0)), to)));
}

class HatchingOfASquareWithAHole : public testing::TestWithParam<double> {};

TEST_P(HatchingOfASquareWithAHole, FollowsTheLightOnFixedLevelsOutsideTheHole) {
  const double tone = GetParam(), radius = 0.25, spacing = 0.02;
  const Face face = squareWithHole(radius);
  TessellationOptions to;
  to.tolerance = 1e-4;
  const FaceTessellation tess = tessellateFace(face, to);
  const Vec3 normal = *flatNormal(tess);
  HatchOptions o;
  o.spacing = spacing;
  o.light = Vec3(1.0, 0.3, 1.0).normalized();
  const auto lines = hatchFace(face, tess, normal, tone, o);
  ASSERT_FALSE(lines.empty());
  const Vec3 along = Vec3(1.0, 0.3, 0.0).normalized(), across = normal.cross(along).normalized();
  const bool crossed = tone > o.crossAbove;
  const double step = spacing / tone * (crossed ? 2.0 : 1.0);
  double length = 0.0;
  int alongLines = 0, acrossLines = 0;
  for (const auto& line : lines) {
    ASSERT_GE(line.size(), 2u);
    const Vec3 d = (line.back().p - line.front().p).normalized();
    const bool isAlong = std::abs(d.dot(along)) > 0.999;
    EXPECT_TRUE(isAlong || (crossed && std::abs(d.dot(across)) > 0.999)) << d.transpose();
    (isAlong ? alongLines : acrossLines) += 1;
    // Every point on its family's level (k + 1/2) * step, on the plane, off the hole.
    const Vec3 a = isAlong ? across : along;
    for (const StrokeVertex& v : line) {
      const double level = a.dot(v.p) / step - 0.5;
      EXPECT_NEAR(level, std::round(level), 1e-6);
      EXPECT_NEAR(v.p.z(), 0.0, 1e-12);
      EXPECT_GE((v.p - Vec3(0.5, 0.5, 0.0)).norm(), radius - 1e-6);
      EXPECT_TRUE(v.p.x() >= -1e-9 && v.p.x() <= 1 + 1e-9 && v.p.y() >= -1e-9 && v.p.y() <= 1 + 1e-9);
      EXPECT_EQ(v.n, normal);
    }
    for (std::size_t i = 1; i < line.size(); ++i) length += (line[i].p - line[i - 1].p).norm();
  }
  EXPECT_EQ(acrossLines > 0, crossed);
  // Each family's lines cover the area once per step.
  const double area = 1.0 - std::numbers::pi * radius * radius;
  EXPECT_NEAR(length / (area / step * (crossed ? 2.0 : 1.0)), 1.0, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Tones, HatchingOfASquareWithAHole, testing::Values(0.3, 0.55, 0.9));

TEST(Hatching, NoToneNoLines) {
  const Face face = squareWithHole(0.2);
  TessellationOptions to;
  const FaceTessellation tess = tessellateFace(face, to);
  EXPECT_TRUE(hatchFace(face, tess, *flatNormal(tess), 0.0, HatchOptions{}).empty());
}

}  // namespace
}  // namespace silimp::test
