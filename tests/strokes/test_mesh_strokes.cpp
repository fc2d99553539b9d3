// Strokes on triangle meshes (paper §3, Algorithm 1): isoclines exactly on
// the interpolated level set, orthoclines along the triangles' gradients,
// curvature lines, silhouettes, boundaries and creases on hand-built meshes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "strokes/edges.hpp"
#include "strokes/mesh_tracer.hpp"
#include "strokes/silhouette_mesh.hpp"
#include "stroke_test_support.hpp"

namespace silimp {
namespace {

// f interpolated at a stroke vertex from the vertex normals.
double interpolatedF(const MeshData& m, const StrokeVertex& v, const Vec3& d) {
  const auto& tri = m.mesh->triangles[v.mesh.triangle];
  const double b1 = v.mesh.bary.x(), b2 = v.mesh.bary.y(), b0 = 1 - b1 - b2;
  return b0 * m.vertexNormals[tri[0]].dot(d) + b1 * m.vertexNormals[tri[1]].dot(d) + b2 * m.vertexNormals[tri[2]].dot(d);
}

Vec3 interpolatedPosition(const MeshData& m, const StrokeVertex& v) {
  const auto& tri = m.mesh->triangles[v.mesh.triangle];
  const double b1 = v.mesh.bary.x(), b2 = v.mesh.bary.y(), b0 = 1 - b1 - b2;
  return b0 * m.mesh->positions[tri[0]] + b1 * m.mesh->positions[tri[1]] + b2 * m.mesh->positions[tri[2]];
}

class MeshStrokes : public ::testing::Test {
 protected:
  MeshStrokes() : mesh(test::sphereMesh(Vec3(0.1, 0.2, -0.3), 1.5, 24)), data(prepareMesh(mesh, nullptr, nullptr, true)) {}
  // Strokes from random seeds along random directions d.
  std::vector<std::pair<Vec3, TracedStroke>> randomStrokes(FieldKind field, int n, double length, std::uint64_t key,
                                                           bool randomBary) const {
    Rng rng(key, 1);
    MeshTraceOptions o;
    o.length = length;
    std::vector<std::pair<Vec3, TracedStroke>> out;
    for (int k = 0; k < n; ++k) {
      const Vec3 d = rng.direction();
      const int t = static_cast<int>(rng.below(mesh.triangleCount()));
      const Vec2 b = randomBary ? Vec2(0.3 * rng.uniform() + 0.1, 0.3 * rng.uniform() + 0.1) : Vec2(0.3, 0.3);
      out.emplace_back(d, traceOnMesh(data, MeshPoint{t, b}, DirectionField{field, d}, o));
    }
    return out;
  }
  TriMesh mesh;
  MeshData data;
};

TEST_F(MeshStrokes, IsoclinesLieExactlyOnTheInterpolatedLevelSet) {
  const double length = 3.0;
  int strokes = 0;
  for (const auto& [d, s] : randomStrokes(FieldKind::Isocline, 40, length, 21, true)) {
    if (s.points.size() < 3) continue;
    ++strokes;
    const double f0 = interpolatedF(data, s.points[s.seedIndex], d);
    double len = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      EXPECT_NEAR(interpolatedF(data, s.points[i], d), f0, 1e-12);
      EXPECT_LT((interpolatedPosition(data, s.points[i]) - s.points[i].p).norm(), 1e-12);
      if (i) len += (s.points[i].p - s.points[i - 1].p).norm();
    }
    EXPECT_LE(len, length + 1e-9);
  }
  EXPECT_GT(strokes, 30);
}

TEST_F(MeshStrokes, OrthoclinesFollowTheTriangleGradient) {
  int segments = 0;
  for (const auto& [d, s] : randomStrokes(FieldKind::Orthocline, 30, 2.0, 22, false)) {
    for (std::size_t i = 1; i < s.points.size(); ++i) {
      // Each vertex is where the stroke leaves a triangle, walking out from
      // the seed: the segment lies in the triangle of its outer end.
      const int tri = i <= static_cast<std::size_t>(s.seedIndex) ? s.points[i - 1].mesh.triangle : s.points[i].mesh.triangle;
      const auto& c = mesh.triangles[tri];
      const Vec3 &A = mesh.positions[c[0]], &B = mesh.positions[c[1]], &C = mesh.positions[c[2]];
      // Gradient of the linear interpolant of f by solving on the triangle.
      Eigen::Matrix<double, 3, 3> M;
      M.row(0) = (B - A).transpose();
      M.row(1) = (C - A).transpose();
      M.row(2) = (B - A).cross(C - A).normalized().transpose();
      const Vec3 rhs(data.vertexNormals[c[1]].dot(d) - data.vertexNormals[c[0]].dot(d),
                     data.vertexNormals[c[2]].dot(d) - data.vertexNormals[c[0]].dot(d), 0.0);
      const Vec3 grad = M.fullPivLu().solve(rhs);
      const Vec3 seg = s.points[i].p - s.points[i - 1].p;
      if (seg.norm() < 1e-9 || grad.norm() < 1e-9) continue;
      EXPECT_GT(std::abs(seg.normalized().dot(grad.normalized())), 1.0 - 1e-9);
      ++segments;
    }
  }
  EXPECT_GT(segments, 100);
}

TEST(MeshCurvatureLines, CylinderLinesRunAlongAndAround) {
  const TriMesh mesh = test::openCylinderMesh(1.0, 4.0, 48, 24);
  const MeshData data = prepareMesh(mesh, nullptr, nullptr, true);
  MeshTraceOptions o;
  o.length = 1.5;
  Rng rng(23, 1);
  for (int k = 0; k < 10; ++k) {
    const int t = 2 * 48 * 8 + static_cast<int>(rng.below(2 * 48 * 8));  // the middle third
    // Curvature2 (k2 = -1, the circle's direction with outward normals) runs
    // around: z constant; Curvature1 (k1 = 0) runs along the axis.
    const TracedStroke around = traceOnMesh(data, MeshPoint{t, Vec2(0.3, 0.3)}, DirectionField{FieldKind::Curvature2, Vec3::UnitZ()}, o);
    const TracedStroke along = traceOnMesh(data, MeshPoint{t, Vec2(0.3, 0.3)}, DirectionField{FieldKind::Curvature1, Vec3::UnitZ()}, o);
    ASSERT_GE(around.points.size(), 3u);
    ASSERT_GE(along.points.size(), 3u);
    const double z0 = around.points[around.seedIndex].p.z();
    for (const StrokeVertex& v : around.points) EXPECT_NEAR(v.p.z(), z0, 0.05);
    const Vec3 first = along.points.front().p, last = along.points.back().p;
    EXPECT_LT(std::hypot(last.x() - first.x(), last.y() - first.y()), 0.1);
    EXPECT_GT(std::abs(last.z() - first.z()), 1.0);
  }
}

ViewSpec ortho(const Vec3& d) {
  ViewSpec v;
  v.direction = d.normalized();
  return v;
}

TEST_F(MeshStrokes, SmoothSilhouettesAreZeroCrossingsOnEdges) {
  const Vec3 c(0.1, 0.2, -0.3);
  ViewSpec persp;
  persp.projection = Projection::Perspective;
  persp.eye = c + Vec3(4, 1, 2);
  persp.direction = (c - persp.eye).normalized();
  for (const ViewSpec& view : {ortho(Vec3(0.2, -1, 0.3)), persp}) {
    const auto lines = meshSmoothSilhouettes(data, view);
    ASSERT_EQ(lines.size(), 1u);  // one closed loop around the sphere
    const auto& l = lines[0];
    EXPECT_EQ((l.front().p - l.back().p).norm(), 0.0);
    for (const StrokeVertex& v : l) {
      // g interpolated linearly along the edge from its end values vanishes.
      const auto& tri = mesh.triangles[v.mesh.triangle];
      const double b[3] = {1 - v.mesh.bary.x() - v.mesh.bary.y(), v.mesh.bary.x(), v.mesh.bary.y()};
      double g = 0.0;
      int onEdge = 0;
      for (int k = 0; k < 3; ++k) {
        g += b[k] * data.vertexNormals[tri[k]].dot(view.toViewer(mesh.positions[tri[k]]));
        onEdge += std::abs(b[k]) <= 1e-14;
      }
      EXPECT_NEAR(g, 0.0, 1e-12);
      EXPECT_GE(onEdge, 1);
      // Close to the true sphere's silhouette (the mesh is fine).
      const Vec3 n = (v.p - c).normalized();
      EXPECT_LT(std::abs(n.dot(view.toViewer(v.p))), 0.03);
    }
  }
}

TEST_F(MeshStrokes, SilhouetteEdgesSeparateFrontFromBack) {
  const ViewSpec view = ortho(Vec3(0.2, -1, 0.3));
  const auto lines = meshSilhouetteEdges(data, view);
  ASSERT_FALSE(lines.empty());
  int edges = 0;
  for (const auto& l : lines) edges += static_cast<int>(l.size()) - 1;
  // Brute force: count edges between triangles facing opposite ways.
  const MeshTopology& topo = *data.topology;
  int expect = 0;
  for (int e = 0; e < topo.edgeCount(); ++e) {
    const auto f = topo.facesOf(e);
    if (f.size() == 2 && (data.faces->normals[f[0]].dot(view.direction) > 0) != (data.faces->normals[f[1]].dot(view.direction) > 0))
      ++expect;
  }
  EXPECT_EQ(edges, expect);
}

TEST(MeshEdges, CubeHasTwelveCreaseEdges) {
  const TriMesh mesh = test::cubeMesh(2.0);
  const MeshData data = prepareMesh(mesh, nullptr, nullptr, false);
  const auto creases = meshCreases(data, 30.0);
  int edges = 0;
  for (const auto& l : creases) {
    edges += static_cast<int>(l.size()) - 1;
    for (std::size_t i = 1; i < l.size(); ++i) EXPECT_NEAR((l[i].p - l[i - 1].p).norm(), 2.0, 1e-12);  // cube edges, no diagonals
  }
  EXPECT_EQ(edges, 12);
  EXPECT_TRUE(meshBoundaries(data).empty());
  EXPECT_TRUE(meshCreases(data, 95.0).empty());
}

TEST(MeshEdges, OpenCylinderHasTwoBoundaryCircles) {
  const TriMesh mesh = test::openCylinderMesh(1.0, 2.0, 32, 4);
  const MeshData data = prepareMesh(mesh, nullptr, nullptr, false);
  const auto b = meshBoundaries(data);
  ASSERT_EQ(b.size(), 2u);
  for (const auto& l : b) {
    EXPECT_EQ(l.size(), 33u);  // closed: 32 vertices and the first again
    EXPECT_EQ((l.front().p - l.back().p).norm(), 0.0);
    for (const StrokeVertex& v : l) EXPECT_NEAR(v.p.z(), l.front().p.z(), 1e-12);
  }
  EXPECT_NE(b[0].front().p.z(), b[1].front().p.z());
  EXPECT_TRUE(meshCreases(data, 30.0).empty());
}

}  // namespace
}  // namespace silimp
