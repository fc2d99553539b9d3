// Hatching of flat faces (strokes/hatching.hpp) against the plane's closed
// forms: a unit square with a round hole, at a light tone (one family) and
// a dark one (crossed). Lines run along the light's direction in the plane,
// lie on their world-fixed levels, keep out of the hole, and their total
// length is the face's area over the spacing. Flat regions of meshes are
// hatched the same way.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/mesh_data.hpp"
#include "nurbs/construct.hpp"
#include "stroke_test_support.hpp"
#include "strokes/hatching.hpp"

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

// A flat mesh: the unit square in z = 0 as an n x n grid, its corner
// (0, 0) lifted to `corner` so that the two triangles there leave the plane.
TriMesh gridSquare(int n, double corner) {
  TriMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.positions.emplace_back(double(i) / n, double(j) / n, i == 0 && j == 0 ? corner : 0.0);
  const auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Flat regions of meshes: a plane is one, curved meshes and lone planar
// facets (a cube of two triangles a side, the quads of a cylinder) none.
TEST(FlatRegions, AreFoundOnPlanesOnly) {
  const TriMesh plane = gridSquare(8, 0.0);
  const MeshData flat = prepareMesh(plane, nullptr, nullptr, false);
  const std::vector<FlatRegion> regions = flatRegions(flat);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].triangles.size(), plane.triangles.size());
  EXPECT_NEAR(regions[0].area, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(regions[0].normal.z()), 1.0, 1e-12);
  // The lifted corner's two triangles are out; the rest is still one region.
  const TriMesh lifted = gridSquare(8, 0.1);
  const std::vector<FlatRegion> rest = flatRegions(prepareMesh(lifted, nullptr, nullptr, false));
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].triangles.size(), lifted.triangles.size() - 2);
  for (const TriMesh& curved : {sphereMesh(Vec3::Zero(), 1.0, 24), openCylinderMesh(1.0, 2.0, 32, 4), cubeMesh(1.0)})
    EXPECT_TRUE(flatRegions(prepareMesh(curved, nullptr, nullptr, false)).empty());
}

class HatchingOfAFlatMesh : public testing::TestWithParam<double> {};

TEST_P(HatchingOfAFlatMesh, FollowsTheLightOnFixedLevels) {
  const double tone = GetParam(), spacing = 0.02;
  const TriMesh plane = gridSquare(8, 0.0);
  const MeshData m = prepareMesh(plane, nullptr, nullptr, false);
  const FlatRegion region = flatRegions(m).at(0);
  HatchOptions o;
  o.spacing = spacing;
  o.light = Vec3(1.0, 0.3, 1.0).normalized();
  const auto lines = hatchRegion(m, region, tone, o, {});
  ASSERT_FALSE(lines.empty());
  const Vec3 along = Vec3(1.0, 0.3, 0.0).normalized(), across = region.normal.cross(along).normalized();
  const bool crossed = tone > o.crossAbove;
  const double step = spacing / tone * (crossed ? 2.0 : 1.0);
  double length = 0.0;
  for (const auto& line : lines) {
    ASSERT_GE(line.size(), 2u);
    const Vec3 d = (line.back().p - line.front().p).normalized();
    const bool isAlong = std::abs(d.dot(along)) > 0.999;
    EXPECT_TRUE(isAlong || (crossed && std::abs(d.dot(across)) > 0.999)) << d.transpose();
    const Vec3 a = isAlong ? across : along;
    for (const StrokeVertex& v : line) {
      const double level = a.dot(v.p) / step - 0.5;
      EXPECT_NEAR(level, std::round(level), 1e-9);
      EXPECT_EQ(v.p.z(), 0.0);
      EXPECT_EQ(v.n, region.normal);
      ASSERT_GE(v.mesh.triangle, 0);
      const Eigen::Vector3i& t = plane.triangles[v.mesh.triangle];
      const Vec3 at = (1.0 - v.mesh.bary.x() - v.mesh.bary.y()) * plane.positions[t[0]] +
                      v.mesh.bary.x() * plane.positions[t[1]] + v.mesh.bary.y() * plane.positions[t[2]];
      EXPECT_LT((at - v.p).norm(), 1e-12) << "the mesh point is not the vertex's";
    }
    for (std::size_t i = 1; i < line.size(); ++i) length += (line[i].p - line[i - 1].p).norm();
  }
  // Each family's lines cover the square once per step.
  EXPECT_NEAR(length / (1.0 / step * (crossed ? 2.0 : 1.0)), 1.0, 0.03);
  EXPECT_TRUE(hatchRegion(m, region, 0.0, o, {}).empty());
}

INSTANTIATE_TEST_SUITE_P(Tones, HatchingOfAFlatMesh, testing::Values(0.3, 0.9));

}  // namespace
}  // namespace silimp::test
