// Theorem 1 on meshes (paper §2.1): closed-form dihedral angles, boundary,
// non-manifold and degenerate edges, triangle and vertex rules, orientation
// and thread-count independence.
#include <gtest/gtest.h>

#include <cmath>

#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "importance/grid_tessellation.hpp"
#include "importance/mesh_importance.hpp"
#include "nurbs/construct.hpp"

namespace silimp {
namespace {

TriMesh meshOf(std::vector<Vec3> p, std::vector<Eigen::Vector3i> t) {
  TriMesh m;
  m.positions = std::move(p);
  m.triangles = std::move(t);
  return m;
}

int edgeIndex(const MeshImportance& mi, int a, int b) {
  const auto& e = mi.topology->edges;
  for (int k = 0; k < static_cast<int>(e.size()); ++k)
    if (e[k] == Eigen::Vector2i(std::min(a, b), std::max(a, b))) return k;
  return -1;
}

TEST(MeshImportance, SmallAngleSeriesMatchesAtan2) {
  // angleBetween takes a series below t = 0.1; both sides of the switch.
  Rng rng(41);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 a = rng.direction() * rng.uniform(0.1, 10.0);
    const double t = std::exp(rng.uniform(std::log(1e-9), std::log(0.3)));
    Vec3 w = rng.direction();
    w = (w - w.dot(a.normalized()) * a.normalized()).normalized();
    const Vec3 b = (std::cos(t) * a.normalized() + std::sin(t) * w) * rng.uniform(0.1, 10.0);
    const double want = std::atan2(a.cross(b).norm(), a.dot(b)) / M_PI;
    // Beyond the series' 1e-13, only the cross product's rounding (~1e-16
    // absolute, contracted differently in different places) separates them.
    EXPECT_NEAR(dihedralProbability(a, b), want, 1e-13 * want + 1e-15);
  }
}

TEST(MeshImportance, RegularTetrahedron) {
  const TriMesh m =
      meshOf({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
  const MeshImportance mi = meshImportance(m);
  // Normals of neighbouring faces meet at pi - acos(1/3).
  const double want = (M_PI - std::acos(1.0 / 3.0)) / M_PI;
  ASSERT_EQ(mi.edge.size(), 6u);
  for (std::size_t e = 0; e < 6; ++e) {
    EXPECT_NEAR(mi.edge[e], want, 1e-6);
    EXPECT_TRUE(mi.informative[e]);
  }
  for (float t : mi.triangle) EXPECT_NEAR(t, want, 1e-6);
  for (float v : mi.vertex) EXPECT_NEAR(v, want, 1e-6);
}

class FoldedPair : public ::testing::TestWithParam<double> {};

TEST_P(FoldedPair, TheSharedEdgeCarriesTheFoldAndBoundariesNothing) {
  // Two triangles on the edge (0,0,0)-(1,0,0), the second turned by theta.
  const double theta = GetParam();
  const TriMesh m =
      meshOf({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -std::cos(theta), std::sin(theta)}}, {{0, 1, 2}, {1, 0, 3}});
  const MeshImportance mi = meshImportance(m);
  ASSERT_EQ(mi.edge.size(), 5u);
  const int shared = edgeIndex(mi, 0, 1);
  EXPECT_NEAR(mi.edge[shared], theta / M_PI, 1e-6);
  EXPECT_EQ(mi.topology->boundaryEdgeCount, 4);
  for (int e = 0; e < 5; ++e)
    if (e != shared) {
      EXPECT_EQ(mi.edge[e], 0.0f);
      EXPECT_FALSE(mi.informative[e]);
    }
  // Triangles average over their informative edges only: the fold.
  for (float t : mi.triangle) EXPECT_NEAR(t, theta / M_PI, 1e-6);
  EXPECT_NEAR(mi.vertex[0], theta / M_PI, 1e-6);
  EXPECT_EQ(mi.vertex[2], 0.0f);  // no informative edge there
}

INSTANTIATE_TEST_SUITE_P(Angles, FoldedPair, ::testing::Values(1e-4, 0.3, M_PI / 2, 3.0));

TEST(MeshImportance, NonManifoldFanUsesTheSmallestArc) {
  // Three fins on the z axis edge, at 0, 100 and 200 degrees around it.
  std::vector<Vec3> p = {{0, 0, 0}, {0, 0, 1}};
  std::vector<Eigen::Vector3i> t;
  for (double deg : {0.0, 100.0, 200.0}) {
    const double a = deg * M_PI / 180.0;
    p.emplace_back(std::cos(a), std::sin(a), 0.5);
    t.emplace_back(0, 1, static_cast<int>(p.size()) - 1);
  }
  const MeshImportance mi = meshImportance(meshOf(p, t));
  const int e = edgeIndex(mi, 0, 1);
  EXPECT_EQ(mi.topology->nonManifoldEdgeCount, 1);
  EXPECT_TRUE(mi.informative[e]);
  // The normals point at 90, 190, 290 degrees: the largest gap is 160, the
  // smallest arc holding all three 200 > 180 degrees, so every view sees a fin
  // edge-on between a front- and a back-facing one.
  EXPECT_EQ(mi.edge[e], 1.0f);
  // Two fins only, 100 degrees apart: Theorem 1.
  p.pop_back();
  t.pop_back();
  const MeshImportance m2 = meshImportance(meshOf(p, t));
  EXPECT_NEAR(m2.edge[edgeIndex(m2, 0, 1)], 100.0 / 180.0, 1e-6);
  // Four fins within 120 degrees of each other: 120 / 180.
  std::vector<Vec3> q = {{0, 0, 0}, {0, 0, 1}};
  std::vector<Eigen::Vector3i> u;
  for (double deg : {10.0, 50.0, 90.0, 130.0}) {
    q.emplace_back(std::cos(deg * M_PI / 180.0), std::sin(deg * M_PI / 180.0), 0.5);
    u.emplace_back(0, 1, static_cast<int>(q.size()) - 1);
  }
  const MeshImportance m4 = meshImportance(meshOf(q, u));
  EXPECT_NEAR(m4.edge[edgeIndex(m4, 0, 1)], 120.0 / 180.0, 1e-6);
}

TEST(MeshImportance, DegenerateTrianglesCarryNoNormal) {
  // A zero-area triangle (collinear corners) between two proper ones.
  const TriMesh m =
      meshOf({{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, -1, 0.5}}, {{0, 2, 3}, {2, 1, 3}, {0, 1, 2}, {0, 4, 1}});
  const MeshImportance mi = meshImportance(m);
  for (std::size_t e = 0; e < mi.edge.size(); ++e) EXPECT_TRUE(std::isfinite(mi.edge[e]));
  // The edges shared only with the degenerate triangle are not informative.
  EXPECT_FALSE(mi.informative[edgeIndex(mi, 0, 2)]);
  EXPECT_FALSE(mi.informative[edgeIndex(mi, 1, 2)]);
  EXPECT_EQ(mi.triangle[2], 0.0f);
}

TEST(MeshImportance, TriangleRulesAndVertexWeights) {
  // A pyramid without a base: four triangles, apex 4.
  const TriMesh m = meshOf({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0.7, 0.4, 0.8}},
                           {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}});
  const MeshImportance avg = meshImportance(m, TriangleRule::Average);
  const MeshImportance mx = meshImportance(m, TriangleRule::Maximum);
  const std::vector<Vec3> fn = faceGeometry(m).normals;
  const auto alpha = [&](int f, int g) { return dihedralProbability(fn[f], fn[g]); };
  const double e04 = alpha(3, 0), e14 = alpha(0, 1), e24 = alpha(1, 2), e34 = alpha(2, 3);
  // Triangle 0 has edges (0,1) boundary, (1,4), (4,0).
  EXPECT_NEAR(avg.triangle[0], 0.5 * (e14 + e04), 1e-6);
  EXPECT_NEAR(mx.triangle[0], std::max(e14, e04), 1e-6);
  // The apex: every incident edge, weighted by its length.
  const double l[4] = {(m.positions[4] - m.positions[0]).norm(), (m.positions[4] - m.positions[1]).norm(),
                       (m.positions[4] - m.positions[2]).norm(), (m.positions[4] - m.positions[3]).norm()};
  const double want = (l[0] * e04 + l[1] * e14 + l[2] * e24 + l[3] * e34) / (l[0] + l[1] + l[2] + l[3]);
  EXPECT_NEAR(avg.vertex[4], want, 1e-6);
  // A base corner sees two boundary edges and one informative one.
  EXPECT_NEAR(avg.vertex[1], e14, 1e-6);
}

TEST(MeshImportance, IndependentOfOrientationAndThreads) {
  const NurbsSurface s = torus(Vec3::Zero(), 1.0, 0.35);
  const GridTessellation g = tessellateGrid(s, 300);  // 180k triangles: several parallel chunks
  TriMesh flipped = g.mesh;
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  MeshImportance a, b, c;
  {
    ThreadLimit limit(1);
    a = meshImportance(g.mesh);
  }
  {
    ThreadLimit limit(2);
    b = meshImportance(g.mesh);
    c = meshImportance(flipped);
  }
  EXPECT_EQ(a.edge, b.edge);
  EXPECT_EQ(a.triangle, b.triangle);
  EXPECT_EQ(a.vertex, b.vertex);
  ASSERT_EQ(a.edge.size(), c.edge.size());
  for (std::size_t e = 0; e < a.edge.size(); ++e) EXPECT_NEAR(a.edge[e], c.edge[e], 1e-7);
  EXPECT_TRUE(g.wrapU && g.wrapV);
  EXPECT_TRUE(a.topology->closedManifold());
}

TEST(MeshImportance, NormalisationAndSeedWeights) {
  const TriMesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 1}}, {{0, 1, 2}, {1, 0, 3}});
  MeshImportance mi = meshImportance(m);
  normalizeMesh(mi, 0.5 * mi.triangle[0]);
  for (float t : mi.triangleNormalized) EXPECT_EQ(t, 1.0f);  // clamped
  EXPECT_NEAR(mi.seedWeight[0], triangleArea(m, 0), 1e-6);
  normalizeMesh(mi, 0.0);
  for (float t : mi.triangleNormalized) EXPECT_EQ(t, 0.0f);
}

}  // namespace
}  // namespace silimp
