// The bilateral normal filter (mesh/normal_filter.hpp) against closed
// forms: the faces of a cube keep their axis normals exactly across its
// creases, a noisy sphere's normals come closer to the radial ones, and
// scale 0, degenerate faces and the thread count change nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <random>

#include "core/parallel.hpp"
#include "mesh/normal_filter.hpp"
#include "mesh_fixtures.hpp"

namespace silimp {
namespace {

// A cube [0, n]^3 with each face an n x n grid of quads split in two,
// vertices shared along the creases (the filter sees across them).
TriMesh gridCube(int n) {
  TriMesh m;
  std::map<std::array<int, 3>, int> index;
  const auto vertex = [&](std::array<int, 3> p) {
    const auto [it, fresh] = index.emplace(p, m.vertexCount());
    if (fresh) m.positions.emplace_back(p[0], p[1], p[2]);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const auto at = [&](int di, int dj) {
            std::array<int, 3> p{};
            p[axis] = side * n;
            p[a] = i + di;
            p[b] = j + dj;
            return vertex(p);
          };
          const int p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          // e_a x e_b = e_axis: counter-clockwise from outside on side 1.
          if (side == 1) {
            m.triangles.push_back({p00, p10, p11});
            m.triangles.push_back({p00, p11, p01});
          } else {
            m.triangles.push_back({p00, p11, p10});
            m.triangles.push_back({p00, p01, p11});
          }
        }
    }
  return m;
}

TriMesh noisySphere(std::uint32_t seed, double noise) {
  TriMesh m = test::icosphere(4);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (Vec3& p : m.positions) p *= 1.0 + u(rng);
  return m;
}

// Mean angle between each face normal and the radial direction at its centroid.
double meanRadialError(const TriMesh& m, const std::vector<Vec3>& normals) {
  double sum = 0.0;
  for (int t = 0; t < m.triangleCount(); ++t) {
    const Eigen::Vector3i& f = m.triangles[t];
    const Vec3 c = m.positions[f[0]] + m.positions[f[1]] + m.positions[f[2]];
    sum += angleBetween(normals[t], c);
  }
  return sum / m.triangleCount();
}

TEST(NormalFilter, CubeKeepsItsAxisNormalsExactly) {
  const TriMesh m = gridCube(6);
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry g = faceGeometry(m);
  const std::vector<Vec3> n = filteredFaceNormals(m, topo, g, 3.0);
  ASSERT_EQ(n.size(), g.normals.size());
  for (std::size_t t = 0; t < n.size(); ++t) {
    ASSERT_EQ(g.normals[t].cwiseAbs().maxCoeff(), 1.0) << "fixture face " << t;
    EXPECT_EQ(n[t], g.normals[t]) << "face " << t;
  }
}

TEST(NormalFilter, NoisySphereComesCloserToRadial) {
  const TriMesh m = noisySphere(7, 0.01);
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry g = faceGeometry(m);
  const double raw = meanRadialError(m, g.normals);
  const double one = meanRadialError(m, filteredFaceNormals(m, topo, g, 1.0));
  const double three = meanRadialError(m, filteredFaceNormals(m, topo, g, 3.0));
  std::printf("mean radial error: raw %.4f, scale 1 %.4f, scale 3 %.4f rad\n", raw, one, three);
  EXPECT_GT(raw, 0.1);  // the noise is there to remove (about 6 degrees)
  EXPECT_LT(one, 0.6 * raw);
  EXPECT_LT(three, 0.15 * raw);
  // A clean sphere's normals stay nearly radial: on an uneven
  // tessellation a neighbourhood's centre is off the face's own, which
  // tilts the mean by a fraction of the angle one edge subtends (0.05).
  const TriMesh clean = test::icosphere(4);
  const FaceGeometry gc = faceGeometry(clean);
  const double cleanRaw = meanRadialError(clean, gc.normals);
  const double cleanThree = meanRadialError(clean, filteredFaceNormals(clean, buildTopology(clean), gc, 3.0));
  std::printf("clean sphere: raw %.4f, scale 3 %.4f rad\n", cleanRaw, cleanThree);
  EXPECT_LT(cleanThree, 0.01);
}

TEST(NormalFilter, ScaleZeroIsTheIdentity) {
  const TriMesh m = noisySphere(3, 0.01);
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry g = faceGeometry(m);
  EXPECT_EQ(filteredFaceNormals(m, topo, g, 0.0), g.normals);
  EXPECT_EQ(smoothedFaceGeometry(m, topo, 0.0).normals, g.normals);
  const FaceGeometry s = smoothedFaceGeometry(m, topo, 2.0);
  EXPECT_EQ(s.areas, g.areas);
  EXPECT_NE(s.normals, g.normals);
}

TEST(NormalFilter, DegenerateFacesStayZeroAndCountForNothing) {
  TriMesh m = gridCube(4);
  const int flat = m.triangleCount();
  const auto at = [&](double x, double y, double z) {
    return static_cast<int>(std::find(m.positions.begin(), m.positions.end(), Vec3(x, y, z)) - m.positions.begin());
  };
  // Collinear along an edge of the cube, and a sliver of zero area across
  // a face (repeated corners are refused by buildTopology).
  m.triangles.push_back({at(0, 0, 0), at(0, 1, 0), at(0, 2, 0)});
  m.triangles.push_back({at(0, 1, 1), at(0, 2, 2), at(0, 3, 3)});
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry g = faceGeometry(m);
  ASSERT_LT(at(0, 2, 0), flat);
  ASSERT_EQ(g.normals[flat], Vec3::Zero());
  ASSERT_EQ(g.normals[flat + 1], Vec3::Zero());
  ASSERT_LT(at(0, 3, 3), flat);
  const std::vector<Vec3> n = filteredFaceNormals(m, topo, g, 2.0);
  EXPECT_EQ(n[flat], Vec3::Zero());
  EXPECT_EQ(n[flat + 1], Vec3::Zero());
  for (const Vec3& v : n) EXPECT_TRUE(v.allFinite());
  for (int t = 0; t < flat; ++t) EXPECT_EQ(n[t], g.normals[t]) << "face " << t;
}

TEST(NormalFilter, SameResultOnOneAndTwoThreads) {
  const TriMesh m = noisySphere(11, 0.02);
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry g = faceGeometry(m);
  std::vector<Vec3> one, two;
  {
    ThreadLimit limit(1);
    one = filteredFaceNormals(m, topo, g, 3.0);
  }
  {
    ThreadLimit limit(2);
    two = filteredFaceNormals(m, topo, g, 3.0);
  }
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace silimp
