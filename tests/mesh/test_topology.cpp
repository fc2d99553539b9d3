// Mesh adjacency against a brute-force construction (std::map of edges),
// on random soups, closed surfaces, hand-built boundary and non-manifold
// cases, and the shared meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/mesh_reader.hpp"
#include "mesh/mesh_topology.hpp"
#include "mesh_fixtures.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

// Checks every table of `topo` against a map from (a, b) to its triangles.
void expectMatchesBruteForce(const TriMesh& mesh, const MeshTopology& topo) {
  std::map<std::pair<int, int>, std::vector<int>> faces;
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) faces[std::minmax(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])].push_back(t);
  ASSERT_EQ(topo.edgeCount(), static_cast<int>(faces.size()));
  ASSERT_EQ(topo.edgeFaceStart.size(), faces.size() + 1);
  int e = 0, boundary = 0, nonManifold = 0;
  for (const auto& [key, list] : faces) {  // std::map order = (a, b) order
    ASSERT_EQ(topo.edges[e], Eigen::Vector2i(key.first, key.second)) << "edge " << e;
    const std::span<const int> got = topo.facesOf(e);
    ASSERT_EQ(std::vector<int>(got.begin(), got.end()), list) << "faces of edge " << e;
    const EdgeKind kind = list.size() == 1 ? EdgeKind::Boundary
                                           : (list.size() == 2 ? EdgeKind::Manifold : EdgeKind::NonManifold);
    EXPECT_EQ(topo.edgeKind[e], kind);
    boundary += kind == EdgeKind::Boundary;
    nonManifold += kind == EdgeKind::NonManifold;
    ++e;
  }
  EXPECT_EQ(topo.boundaryEdgeCount, boundary);
  EXPECT_EQ(topo.nonManifoldEdgeCount, nonManifold);
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto key = std::minmax(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]);
      const int te = topo.triangleEdges[t][k];
      ASSERT_EQ(topo.edges[te], Eigen::Vector2i(key.first, key.second)) << "triangle " << t << " edge " << k;
      const std::vector<int>& list = faces[key];
      const int expected = list.size() == 2 ? (list[0] == t ? list[1] : list[0]) : -1;
      EXPECT_EQ(topo.neighbors[t][k], expected) << "triangle " << t << " edge " << k;
    }
  std::vector<std::vector<int>> around(mesh.vertexCount());
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) around[mesh.triangles[t][k]].push_back(t);
  ASSERT_EQ(topo.vertexTriangleStart.size(), static_cast<std::size_t>(mesh.vertexCount()) + 1);
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const std::span<const int> got = topo.trianglesAround(v);
    ASSERT_EQ(std::vector<int>(got.begin(), got.end()), around[v]) << "vertex " << v;
  }
}

struct SoupCase {
  std::uint32_t seed;
  int vertices, triangles;
};

class TopologySoup : public ::testing::TestWithParam<SoupCase> {};

TEST_P(TopologySoup, MatchesBruteForce) {
  const SoupCase c = GetParam();
  const TriMesh mesh = test::randomSoup(c.seed, c.vertices, c.triangles);
  expectMatchesBruteForce(mesh, buildTopology(mesh));
}

// Dense soups have many non-manifold edges; sparse ones mostly boundary;
// sizes cross the bucket and chunk boundaries of the counting sorts.
INSTANTIATE_TEST_SUITE_P(Soups, TopologySoup,
                         ::testing::Values(SoupCase{1, 3, 1}, SoupCase{2, 4, 12}, SoupCase{3, 10, 200},
                                           SoupCase{4, 300, 100}, SoupCase{5, 3000, 12000},
                                           SoupCase{6, 70000, 8000}, SoupCase{7, 20000, 40000}));

TEST(Topology, ClosedSurfacesAreManifold) {
  for (const TriMesh& mesh : {test::icosphere(3), test::torus(2.0, 0.5, 40, 17)}) {
    const MeshTopology topo = buildTopology(mesh);
    expectMatchesBruteForce(mesh, topo);
    EXPECT_TRUE(topo.closedManifold());
    // Euler: V - E + F = 2 (sphere), 0 (torus); E = 3F/2 on a closed mesh.
    EXPECT_EQ(2 * topo.edgeCount(), 3 * mesh.triangleCount());
  }
  const TriMesh sphere = test::icosphere(3);
  EXPECT_EQ(sphere.vertexCount() - buildTopology(sphere).edgeCount() + sphere.triangleCount(), 2);
  const TriMesh torus = test::torus(2.0, 0.5, 40, 17);
  EXPECT_EQ(torus.vertexCount() - buildTopology(torus).edgeCount() + torus.triangleCount(), 0);
}

TEST(Topology, OpenCylinderHasTwoBoundaryLoops) {
  const TriMesh mesh = test::cylinder(1.0, 2.0, 24, 5);
  const MeshTopology topo = buildTopology(mesh);
  expectMatchesBruteForce(mesh, topo);
  EXPECT_EQ(topo.boundaryEdgeCount, 2 * 24);
  EXPECT_EQ(topo.nonManifoldEdgeCount, 0);
}

TEST(Topology, HandBuiltBoundaryAndNonManifold) {
  // Three triangles around the edge (0, 1) (a "book" of three pages), one
  // more hanging off the edge (1, 2), and an unused vertex 6.
  TriMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {1, 1, 0}, {5, 5, 5}};
  mesh.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 5, 2}};
  const MeshTopology topo = buildTopology(mesh);
  expectMatchesBruteForce(mesh, topo);
  EXPECT_EQ(topo.edgeCount(), 9);
  EXPECT_EQ(topo.nonManifoldEdgeCount, 1);
  EXPECT_EQ(topo.edges[0], Eigen::Vector2i(0, 1));
  EXPECT_TRUE(topo.isNonManifold(0));
  const std::span<const int> book = topo.facesOf(0);
  EXPECT_EQ(std::vector<int>(book.begin(), book.end()), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(topo.neighbors[0], Eigen::Vector3i(-1, 3, -1));  // only (1, 2) is manifold
  EXPECT_EQ(topo.boundaryEdgeCount, 7);
  EXPECT_TRUE(topo.trianglesAround(6).empty());
}

TEST(Topology, SameResultOnOneAndTwoThreads) {
  const TriMesh mesh = test::randomSoup(11, 40000, 100000);
  MeshTopology one, two;
  {
    ThreadLimit limit(1);
    one = buildTopology(mesh);
  }
  {
    ThreadLimit limit(2);
    two = buildTopology(mesh);
  }
  EXPECT_EQ(one.edges, two.edges);
  EXPECT_EQ(one.edgeFaces, two.edgeFaces);
  EXPECT_EQ(one.triangleEdges, two.triangleEdges);
  EXPECT_EQ(one.neighbors, two.neighbors);
  EXPECT_EQ(one.vertexTriangles, two.vertexTriangles);
}

TEST(Topology, EdgeTablesAloneMatchTheFullBuild) {
  const TriMesh mesh = test::randomSoup(12, 20000, 50000);
  const MeshTopology full = buildTopology(mesh);
  TopologyOptions edgesOnly;
  edgesOnly.vertexTriangles = false;
  const MeshTopology part = buildTopology(mesh, edgesOnly);
  EXPECT_EQ(part.edges, full.edges);
  EXPECT_EQ(part.edgeFaceStart, full.edgeFaceStart);
  EXPECT_EQ(part.edgeFaces, full.edgeFaces);
  EXPECT_EQ(part.edgeKind, full.edgeKind);
  EXPECT_EQ(part.triangleEdges, full.triangleEdges);
  EXPECT_EQ(part.neighbors, full.neighbors);
  EXPECT_EQ(part.boundaryEdgeCount, full.boundaryEdgeCount);
  EXPECT_EQ(part.nonManifoldEdgeCount, full.nonManifoldEdgeCount);
  EXPECT_TRUE(part.vertexTriangles.empty());
  EXPECT_TRUE(part.vertexTriangleStart.empty());
}

TEST(Topology, EmptyMeshHasNoEdges) {
  TriMesh mesh;
  mesh.positions = {{0, 0, 0}};
  const MeshTopology topo = buildTopology(mesh);
  EXPECT_EQ(topo.edgeCount(), 0);
  EXPECT_EQ(topo.vertexTriangleStart, (std::vector<int>{0, 0}));
}

TEST(Topology, RejectsBadIndices) {
  TriMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 1, 3}};
  EXPECT_THROW(
      {
        try {
          buildTopology(mesh);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("triangle 1"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
  mesh.triangles = {{0, 1, 2}, {2, -1, 0}};
  EXPECT_THROW(buildTopology(mesh), InputError);
  mesh.triangles = {{0, 1, 1}};
  EXPECT_THROW(buildTopology(mesh), InputError);
}

struct SharedTopology {
  const char* file;
  int boundaryEdges;
  bool closed;
};

class TopologyShared : public ::testing::TestWithParam<SharedTopology> {};

TEST_P(TopologyShared, MatchesBruteForce) {
  SILIMP_NEED_SHARED_DATA();
  const TriMesh mesh = readMesh(test::sharedData(std::string("mesh/") + GetParam().file));
  const MeshTopology topo = buildTopology(mesh);
  expectMatchesBruteForce(mesh, topo);
  EXPECT_EQ(topo.nonManifoldEdgeCount, 0);
  if (GetParam().closed) {
    EXPECT_TRUE(topo.closedManifold());
  }
  if (GetParam().boundaryEdges >= 0) {
    EXPECT_EQ(topo.boundaryEdgeCount, GetParam().boundaryEdges);
  }
}

INSTANTIATE_TEST_SUITE_P(Shared, TopologyShared,
                         ::testing::Values(SharedTopology{"stanford-bunny.obj", -1, false},
                                           SharedTopology{"armadillo.obj", 0, true},
                                           SharedTopology{"face.obj", -1, false}, SharedTopology{"cow.obj", 0, true},
                                           SharedTopology{"fandisk.off", 0, true},
                                           SharedTopology{"spot/spot_triangulated.obj", 0, true},
                                           SharedTopology{"bob/bob_tri.obj", 0, true}),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace silimp
