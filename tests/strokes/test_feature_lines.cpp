// Feature lines of smooth faces against closed forms: the ridges of a
// triaxial ellipsoid lie on its principal ellipses; the suggestive contours
// of a torus are the zero set of its radial curvature, computed here from
// the torus's own principal curvatures, complete and on the curve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/rng.hpp"
#include "mesh/mesh_data.hpp"
#include "nurbs/construct.hpp"
#include "stroke_test_support.hpp"
#include "strokes/feature_lines.hpp"

namespace silimp {
namespace {

// Semi-axes a > b > c: every ridge point on a coordinate plane, ridges on
// the principal ellipses covering a good part of them, and no valleys (the
// surface is convex).
TEST(FeatureLines, EllipsoidRidgesLieOnThePrincipalEllipses) {
  const Vec3 axes(3.0, 2.0, 1.0);
  const Eigen::Affine3d scale(Eigen::Scaling(axes));
  for (bool reversed : {false, true}) {
    const Face f = test::makeFace(sphere(Vec3::Zero(), 1.0).transformed(scale), reversed);
    FeatureOptions o;
    o.size = 2.0 * axes.norm();
    o.chordTol = 1e-4;
    const auto ridges = surfaceRidges(f, f.surface->patches(), o, StrokeKind::Ridge);
    const auto valleys = surfaceRidges(f, f.surface->patches(), o, StrokeKind::Valley);
    // Reversed, the outward normal points in: the surface is concave, and
    // its ridges are valleys.
    const auto& found = reversed ? valleys : ridges;
    const auto& none = reversed ? ridges : valleys;
    EXPECT_TRUE(none.empty());
    ASSERT_FALSE(found.empty());
    for (const auto& l : found)
      for (const StrokeVertex& v : l) {
        const double off = std::min({std::abs(v.p.x()), std::abs(v.p.y()), std::abs(v.p.z())});
        EXPECT_LE(off, 1e-9 * o.size) << v.p.transpose();
      }
    // At least the length of the smallest principal ellipse (b, c).
    const double smallest = M_PI * (3.0 * (2.0 + 1.0) - std::sqrt((3.0 * 2.0 + 1.0) * (2.0 + 3.0 * 1.0)));
    EXPECT_GT(test::totalLength(found), smallest);
  }
}

// No ridges on a sphere (umbilic everywhere), no suggestive contours (its
// radial curvature never vanishes).
TEST(FeatureLines, NoneOnASphere) {
  const Face f = test::makeFace(sphere(Vec3(0.1, 0.2, 0.3), 2.0));
  FeatureOptions o;
  o.size = 7.0;
  EXPECT_TRUE(surfaceRidges(f, f.surface->patches(), o, StrokeKind::Ridge).empty());
  EXPECT_TRUE(surfaceRidges(f, f.surface->patches(), o, StrokeKind::Valley).empty());
  ViewSpec view;
  view.direction = Vec3(0.2, -0.3, -1.0).normalized();
  EXPECT_TRUE(surfaceSuggestiveContours(f, f.surface->patches(), view, o).empty());
}

// The torus (R, r) about z from its closed form: outward normal n, meridian
// tangent tm with curvature -1/r, parallel tangent tp with
// -cos(lat) / (R + r cos(lat)) (outward sign: convex negative).
struct TorusPoint {
  Vec3 p, n, tm, tp;
  double km, kp;
};
TorusPoint torusAt(double R, double r, double lon, double lat) {
  TorusPoint t;
  const double cl = std::cos(lat), sl = std::sin(lat), co = std::cos(lon), so = std::sin(lon);
  t.p = Vec3((R + r * cl) * co, (R + r * cl) * so, r * sl);
  t.n = Vec3(cl * co, cl * so, sl);
  t.tm = Vec3(-sl * co, -sl * so, cl);
  t.tp = Vec3(-so, co, 0.0);
  t.km = -1.0 / r;
  t.kp = -cl / (R + r * cl);
  return t;
}
// DeCarlo's radial curvature (convex positive) towards the viewer v.
double decarloRadial(const TorusPoint& t, const Vec3& v) {
  const Vec3 w = v - v.dot(t.n) * t.n;
  const double c = w.normalized().dot(t.tm);
  return -(t.km * c * c + t.kp * (1.0 - c * c));
}

TEST(FeatureLines, TorusSuggestiveContoursAreTheRadialZeros) {
  const double R = 3.0, r = 1.0;
  const Face f = test::makeFace(torus(Vec3::Zero(), R, r));
  FeatureOptions o;
  o.size = 2.0 * (R + r);
  o.chordTol = 1e-4;
  o.suggestiveAngleDegrees = 10.0;
  const Vec3 dirs[3] = {Vec3(0.0, -0.6, -0.8), Vec3(0.3, 0.9, -0.3), Vec3(-0.9, 0.1, -0.25)};
  for (const Vec3& dir : dirs) {
    ViewSpec view;
    view.direction = dir.normalized();
    const Vec3 v = -view.direction;
    const auto lines = surfaceSuggestiveContours(f, f.surface->patches(), view, o);
    // On the curve: the closed form's radial curvature vanishes there.
    for (const auto& l : lines)
      for (const StrokeVertex& q : l) {
        const double lon = std::atan2(q.p.y(), q.p.x());
        const Vec2 radial(std::hypot(q.p.x(), q.p.y()) - R, q.p.z());
        const double lat = std::atan2(radial.y(), radial.x());
        EXPECT_NEAR(decarloRadial(torusAt(R, r, lon, lat), v), 0.0, 1e-8) << q.p.transpose();
      }
    // Complete: every sign change of the closed form on a fine (lon, lat)
    // grid that passes the filters clearly (front-facing, away from facing
    // the viewer and from the contour, growing towards it) is near a line.
    const int n = 720;
    const double h = 2.0 * M_PI / n;
    int checked = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double lon = i * h, lat = j * h;
        const double k0 = decarloRadial(torusAt(R, r, lon, lat), v);
        const double k1 = decarloRadial(torusAt(R, r, lon, lat + h), v);
        if ((k0 >= 0.0) == (k1 >= 0.0)) continue;
        const double lz = lat + h * k0 / (k0 - k1);
        const TorusPoint t = torusAt(R, r, lon, lz);
        const double facing = t.n.dot(v);
        if (facing < 0.05 || facing > std::cos(15.0 * M_PI / 180.0)) continue;
        // D_w of the radial curvature along w: differences along tm and tp.
        const Vec3 w = v - facing * t.n;
        const double e = 1e-5;
        const double dLat =
            (decarloRadial(torusAt(R, r, lon, lz + e), v) - decarloRadial(torusAt(R, r, lon, lz - e), v)) / (2 * e);
        const double dLon =
            (decarloRadial(torusAt(R, r, lon + e, lz), v) - decarloRadial(torusAt(R, r, lon - e, lz), v)) / (2 * e);
        const double dw = w.dot(t.tm) * dLat / r + w.dot(t.tp) * dLon / (R + r * std::cos(lz));
        if (dw / w.norm() < 0.02) continue;
        EXPECT_LE(test::distanceToLines(t.p, lines), 1e-3 * o.size) << lon << " " << lz;
        ++checked;
      }
    EXPECT_GT(checked, 50) << dir.transpose();
  }
}

// A torus mesh (R, r) on an n x n (lon, lat) grid, outward, each quad split in two.
TriMesh torusMesh(double R, double r, int n) {
  TriMesh m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m.positions.push_back(torusAt(R, r, 2 * M_PI * i / n, 2 * M_PI * j / n).p);
  const auto at = [n](int i, int j) { return (i % n) * n + (j % n); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// The mesh form converges to the analytic one: the mean distance from the
// mesh contours' vertices to the NURBS torus's suggestive contours falls
// with the grid spacing h at order >= 1 (reported).
TEST(FeatureLines, MeshSuggestiveContoursConvergeToTheAnalyticOnes) {
  const double R = 3.0, r = 1.0;
  const Face f = test::makeFace(torus(Vec3::Zero(), R, r));
  FeatureOptions o;
  o.size = 2.0 * (R + r);
  o.chordTol = 1e-5;
  ViewSpec view;
  view.direction = Vec3(0.0, -0.6, -0.8).normalized();
  const auto exact = surfaceSuggestiveContours(f, f.surface->patches(), view, o);
  ASSERT_FALSE(exact.empty());
  std::vector<double> mean;
  for (int n : {48, 96, 192}) {
    const TriMesh mesh = torusMesh(R, r, n);
    const MeshData md = prepareMesh(mesh, nullptr, nullptr, true);
    const auto lines = meshSuggestiveContours(md, view, o);
    ASSERT_FALSE(lines.empty()) << n;
    double sum = 0.0;
    int count = 0;
    for (const auto& l : lines)
      for (const StrokeVertex& v : l) {
        sum += test::distanceToLines(v.p, exact);
        ++count;
      }
    mean.push_back(sum / count);
  }
  const double order1 = std::log2(mean[0] / mean[1]), order2 = std::log2(mean[1] / mean[2]);
  RecordProperty("order", std::to_string(order2));
  std::printf("mesh suggestive contours: mean distance %.3g, %.3g, %.3g; order %.2f, %.2f\n", mean[0], mean[1], mean[2],
              order1, order2);
  EXPECT_GE(order2, 1.0);
  EXPECT_LT(mean[2], 2e-2 * r);
}

// Noise draws small loops; filtering the normals over a larger scale removes
// them: the number of suggestive-contour lines on a noisy sphere falls as the
// smoothing grows (a smooth sphere has none).
TEST(FeatureLines, MeshSuggestiveLoopsFallWithSmoothing) {
  TriMesh mesh = test::sphereMesh(Vec3::Zero(), 1.0, 48);
  Rng rng(17, 0);
  for (Vec3& p : mesh.positions) p *= 1.0 + 0.004 * (rng.uniform() - 0.5);
  FeatureOptions o;
  o.size = 2.0 * std::sqrt(3.0);
  ViewSpec view;
  view.direction = Vec3(0.2, -0.4, -0.9).normalized();
  std::vector<std::size_t> counts;
  for (double smoothing : {0.0, 1.0, 3.0}) {
    const MeshData md = prepareMesh(mesh, nullptr, nullptr, true, smoothing);
    counts.push_back(meshSuggestiveContours(md, view, o).size());
  }
  std::printf("noisy sphere: %zu, %zu, %zu suggestive lines at smoothing 0, 1, 3\n", counts[0], counts[1], counts[2]);
  EXPECT_GT(counts[0], 20u);
  EXPECT_LT(counts[1], counts[0]);
  EXPECT_LT(counts[2], counts[1]);
}

}  // namespace
}  // namespace silimp
