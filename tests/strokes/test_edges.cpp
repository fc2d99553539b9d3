// Boundaries and creases of smooth faces: open cylinder rims, none on closed
// quadrics, twelve creases of a box of untrimmed patches, declared
// neighbours of trimmed faces, creases by angle.
#include <gtest/gtest.h>

#include <cmath>

#include "nurbs/construct.hpp"
#include "strokes/edges.hpp"
#include "stroke_test_support.hpp"

namespace silimp {
namespace {

EdgeOptions options() {
  EdgeOptions o;
  o.chordTol = 1e-5;
  return o;
}

TEST(SurfaceEdges, OpenCylinderHasTwoBoundaryCircles) {
  const std::vector<Face> faces{test::makeFace(cylinder(Vec3(0, 0, 0), 1.5, -1.0, 2.0))};
  const auto lines = surfaceEdgeLines(faces, options());
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& l : lines) {
    EXPECT_EQ(l.kind, StrokeKind::Boundary);
    EXPECT_LT((l.points.front().p - l.points.back().p).norm(), 1e-12);  // closed
    double len = 0;
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      EXPECT_NEAR(std::hypot(l.points[i].p.x(), l.points[i].p.y()), 1.5, 1e-9);
      EXPECT_NEAR(l.points[i].p.z(), l.points[0].p.z(), 1e-12);
      if (i) len += (l.points[i].p - l.points[i - 1].p).norm();
    }
    EXPECT_NEAR(len, 2 * M_PI * 1.5, 1e-3);
  }
  EXPECT_NE(lines[0].points[0].p.z(), lines[1].points[0].p.z());
}

TEST(SurfaceEdges, ClosedSurfacesHaveNone) {
  EXPECT_TRUE(surfaceEdgeLines(std::vector<Face>{test::makeFace(sphere(Vec3(1, 2, 3), 2.0))}, options()).empty());
  EXPECT_TRUE(surfaceEdgeLines(std::vector<Face>{test::makeFace(torus(Vec3(0, 0, 0), 3.0, 1.0))}, options()).empty());
}

// A box of six untrimmed bilinear faces: neighbours found geometrically.
std::vector<Face> boxFaces(double s) {
  auto P = [&](int k) { return Vec3(k & 1 ? s : 0.0, k & 2 ? s : 0.0, k & 4 ? s : 0.0); };
  const int quads[6][4] = {{0, 1, 2, 3}, {4, 6, 5, 7}, {0, 4, 1, 5}, {2, 3, 6, 7}, {0, 2, 4, 6}, {1, 5, 3, 7}};
  std::vector<Face> faces;
  for (const auto& q : quads) faces.push_back(test::makeFace(bilinear(P(q[0]), P(q[1]), P(q[2]), P(q[3]))));
  return faces;
}

TEST(SurfaceEdges, BoxOfPatchesHasTwelveCreases) {
  std::vector<Face> faces = boxFaces(2.0);
  // Orient every face outward (the box's centre is (1, 1, 1)).
  for (Face& f : faces) {
    const SurfacePoint sp = f.surface->evaluate(0.5, 0.5);
    f.reversed = sp.f.n.dot(sp.d.p - Vec3(1, 1, 1)) < 0;
  }
  const auto lines = surfaceEdgeLines(faces, options());
  int creases = 0;
  for (const auto& l : lines) {
    EXPECT_EQ(l.kind, StrokeKind::Crease);
    ++creases;
    EXPECT_NEAR((l.points.front().p - l.points.back().p).norm(), 2.0, 1e-9);  // a whole cube edge
  }
  EXPECT_EQ(creases, 12);
  // Removing one face opens four boundary edges and removes four creases.
  faces.pop_back();
  int boundaries = 0;
  creases = 0;
  for (const auto& l : surfaceEdgeLines(faces, options())) (l.kind == StrokeKind::Boundary ? boundaries : creases)++;
  EXPECT_EQ(boundaries, 4);
  EXPECT_EQ(creases, 8);
}

TEST(SurfaceEdges, SmoothJoinsAreNotCreases) {
  // Two halves of a cylinder, each an untrimmed face, meeting smoothly
  // along two lines: only the four rim arcs remain (as boundaries).
  std::vector<Face> faces{test::makeFace(revolve(lineSegment(Vec3(1, 0, 0), Vec3(1, 0, 1)), Vec3::Zero(), Vec3::UnitZ(), 0, M_PI)),
                          test::makeFace(revolve(lineSegment(Vec3(1, 0, 0), Vec3(1, 0, 1)), Vec3::Zero(), Vec3::UnitZ(), M_PI, 2 * M_PI))};
  const auto lines = surfaceEdgeLines(faces, options());
  int boundaries = 0, creases = 0;
  for (const auto& l : lines) (l.kind == StrokeKind::Boundary ? boundaries : creases)++;
  EXPECT_EQ(creases, 0);
  EXPECT_EQ(boundaries, 4);
}

// Two trimmed squares sharing an edge, bent by `angle` (radians) along it,
// with the shared edge declared in their trims.
std::vector<Face> bentPair(double angle) {
  const Vec3 a(0, 0, 0), b(0, 1, 0);
  const Vec3 out(std::cos(angle), 0, std::sin(angle));
  std::vector<Face> faces{test::makeFace(bilinear(Vec3(-1, 0, 0), a, Vec3(-1, 1, 0), b)),
                          test::makeFace(bilinear(a, out, b, b + out))};
  for (int k = 0; k < 2; ++k) {
    TrimLoop loop;
    loop.curves.push_back({lineSegment2(Vec2(0, 0), Vec2(1, 0))});
    loop.curves.push_back({lineSegment2(Vec2(1, 0), Vec2(1, 1))});
    loop.curves.push_back({lineSegment2(Vec2(1, 1), Vec2(0, 1))});
    loop.curves.push_back({lineSegment2(Vec2(0, 1), Vec2(0, 0))});
    // Face 0's side u = 1 and face 1's side u = 0 are the shared line.
    TrimCurve& shared = loop.curves[k == 0 ? 1 : 3];
    shared.neighborFace = 1 - k;
    shared.neighborCurve = k == 0 ? 3 : 1;
    loop.polyline = loopPolyline(loop.curves, *faces[k].surface, 1e-7);
    faces[k].trim = std::make_shared<Trim>(std::vector<TrimLoop>{loop}, 1e-7);
  }
  return faces;
}

TEST(SurfaceEdges, DeclaredNeighboursMakeCreasesByAngle) {
  for (double degrees : {10.0, 60.0}) {
    const auto lines = surfaceEdgeLines(bentPair(degrees * M_PI / 180), options());
    int boundaries = 0, creases = 0;
    for (const auto& l : lines) {
      (l.kind == StrokeKind::Boundary ? boundaries : creases)++;
      if (l.kind == StrokeKind::Crease) {
        for (const StrokeVertex& v : l.points) EXPECT_NEAR(v.p.x(), 0.0, 1e-12);
        EXPECT_EQ(l.face, 0);  // reported once, by the lower face
      }
    }
    EXPECT_EQ(boundaries, 6);
    EXPECT_EQ(creases, degrees > 30 ? 1 : 0);
  }
}

// A face trimmed by a polygon of many short sides (a trim read from a file as
// points): its whole outline is boundary. Before, sides shorter than about
// twice the tolerance were taken for neighbours of the sides they go on from,
// and 10,000 sides drew no boundary at all.
TEST(SurfaceEdges, FinelySampledTrimIsAllBoundary) {
  for (int n : {50, 10000}) {
    Face f = test::makeFace(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)));
    std::vector<NurbsCurve2> sides;
    for (int i = 0; i < n; ++i) {
      auto at = [&](int k) { return Vec2(0.5 + 0.4 * std::cos(2 * M_PI * k / n), 0.5 + 0.4 * std::sin(2 * M_PI * k / n)); };
      sides.push_back(lineSegment2(at(i), at(i + 1)));
    }
    f.trim = test::makeTrim(f, {sides});
    EdgeOptions coarse = options();
    coarse.chordTol = 1e-3;  // a render's, for a picture about 1000 pixels across
    double length = 0.0;
    for (const auto& l : surfaceEdgeLines(std::vector<Face>{f}, coarse)) {
      EXPECT_EQ(l.kind, StrokeKind::Boundary);
      for (std::size_t i = 1; i < l.points.size(); ++i) length += (l.points[i].p - l.points[i - 1].p).norm();
    }
    EXPECT_NEAR(length, 2 * n * 0.4 * std::sin(M_PI / n), 1e-9) << n << " sides";
  }
}

}  // namespace
}  // namespace silimp
