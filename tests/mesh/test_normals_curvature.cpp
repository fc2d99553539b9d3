// Face and vertex normals and per-vertex curvature against closed forms on
// tessellated spheres, cylinders and tori, with convergence under refinement.
#include <gtest/gtest.h>

#include <cmath>

#include "core/parallel.hpp"
#include "mesh/mesh_curvature.hpp"
#include "mesh/mesh_normals.hpp"
#include "mesh_fixtures.hpp"

namespace silimp {
namespace {

TEST(Normals, FaceNormalsAndAreas) {
  TriMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {1, 1, 1}};
  m.triangles = {{0, 1, 2}, {0, 2, 1}, {0, 1, 3}};
  const FaceGeometry g = faceGeometry(m);
  EXPECT_TRUE(g.normals[0].isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(g.normals[1].isApprox(-Vec3::UnitZ()));
  EXPECT_DOUBLE_EQ(g.areas[0], 3.0);
  EXPECT_TRUE(g.normals[2].isApprox(Vec3(0, -1, 1).normalized()));
  EXPECT_NEAR(g.areas[2], 0.5 * std::sqrt(8.0), 1e-15);
  const Vec3 a = cornerAngles(m, 0);
  EXPECT_NEAR(a.sum(), M_PI, 1e-14);
  EXPECT_NEAR(a[0], M_PI / 2, 1e-14);
  EXPECT_NEAR(a[1], std::atan2(3.0, 2.0), 1e-14);
}

// Worst angle between the vertex normals and the radial direction.
double sphereNormalError(int level) {
  const TriMesh m = test::icosphere(level, 2.5);
  const std::vector<Vec3> n = vertexNormals(m, buildTopology(m), faceGeometry(m));
  double worst = 0.0;
  for (int v = 0; v < m.vertexCount(); ++v) {
    EXPECT_NEAR(n[v].norm(), 1.0, 1e-12);
    worst = std::max(worst, std::acos(std::min(1.0, n[v].dot(m.positions[v].normalized()))));
  }
  return worst;
}

TEST(Normals, SphereVertexNormalsConvergeToRadial) {
  // First order on the icosphere (its triangles change shape along the
  // icosahedron's edges): the error halves with each 1:4 split.
  const double e3 = sphereNormalError(3), e4 = sphereNormalError(4), e5 = sphereNormalError(5);
  EXPECT_LT(e5, 1.5e-3);
  EXPECT_LT(e4, 0.6 * e3);
  EXPECT_LT(e5, 0.6 * e4);
}

TEST(Normals, AngleWeightingIgnoresHowAFlatRegionIsSplit) {
  // A vertex at a fold between two planes: one side split into many thin
  // triangles, the other into one. Angle weights give the bisector anyway;
  // per-face (unweighted) averaging would lean towards the split side.
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}};  // 1 and 2 unused; the fold is the x axis
  const int fan = 12;
  for (int i = 0; i <= fan; ++i) {
    const double a = M_PI * i / fan;  // half disc in the plane z = 0 (y >= 0)
    m.positions.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  for (int i = 0; i < fan; ++i) m.triangles.emplace_back(0, 3 + i, 4 + i);
  // Other side: the half plane y = 0, z >= 0, as two triangles (consistently
  // oriented with the fan: normal +y), also a total angle of pi at vertex 0.
  m.positions.emplace_back(0.0, 0.0, 1.0);
  const int top = m.vertexCount() - 1;
  m.triangles.emplace_back(0, top, 3);
  m.triangles.emplace_back(0, 3 + fan, top);
  const MeshTopology topo = buildTopology(m);
  const std::vector<Vec3> n = vertexNormals(m, topo, faceGeometry(m));
  EXPECT_TRUE(n[0].isApprox(Vec3(0, 1, 1).normalized(), 1e-12)) << n[0].transpose();
}

TEST(Normals, IsolatedVertexGetsUnitNormal) {
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {7, 7, 7}};
  m.triangles = {{0, 1, 2}};
  const std::vector<Vec3> n = vertexNormals(m, buildTopology(m), faceGeometry(m));
  EXPECT_TRUE(n[3].allFinite());
  EXPECT_NEAR(n[3].norm(), 1.0, 1e-15);
}

// ---------------------------------------------------------------------------
// Curvature: k1 >= k2 in the convention kappa = S''.N (sphere: -1/r).

struct Expected {
  double k1, k2;
  Vec3 dir1;  // zero: no direction to check (umbilic)
};

struct CurvatureCase {
  const char* name;
  TriMesh (*mesh)(int refinement);
  Expected (*truth)(const Vec3& p);
  bool (*interior)(const Vec3& p);  // vertices to check (away from boundaries)
  double scale;                     // a length: errors are taken relative to 1/scale
  double maxTolerance;              // worst scaled error allowed at the finest level
  bool maxConverges;                // the worst error (not only the mean) shrinks
};

constexpr double kR = 2.0, kr = 0.7;

TriMesh sphereAt(int level) { return test::icosphere(level + 3, 1.5); }
Expected sphereTruth(const Vec3&) { return {-1.0 / 1.5, -1.0 / 1.5, Vec3::Zero()}; }

TriMesh cylinderAt(int level) {
  const int n = 16 << level;
  return test::cylinder(1.2, 3.0, n, n / 2);
}
Expected cylinderTruth(const Vec3&) { return {0.0, -1.0 / 1.2, Vec3::UnitZ()}; }
bool cylinderInterior(const Vec3& p) { return p.z() > 0.5 && p.z() < 2.5; }

TriMesh torusAt(int level) { return test::torus(kR, kr, 24 << level, 12 << level); }
Expected torusTruth(const Vec3& p) {
  // Tube angle v: cos v = (rho - R) / r with rho the distance from the axis.
  const double rho = std::hypot(p.x(), p.y());
  const double cv = (rho - kR) / kr;
  const double ring = -cv / (kR + kr * cv), tube = -1.0 / kr;
  const Vec3 around = Vec3(-p.y(), p.x(), 0.0).normalized();
  if (ring >= tube) return {ring, tube, around};
  return {tube, ring, Vec3::Zero()};  // the tube direction: not checked
}
bool everywhere(const Vec3&) { return true; }

struct Errors {
  double worst = 0, mean = 0, direction = 0;  // direction: 1 - |cos| of the first direction
};

Errors curvatureErrors(const CurvatureCase& c, int level) {
  const TriMesh m = c.mesh(level);
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry faces = faceGeometry(m);
  const MeshCurvature k = meshCurvature(m, topo, faces, vertexNormals(m, topo, faces));
  Errors e;
  int count = 0;
  for (int v = 0; v < m.vertexCount(); ++v) {
    const Vec3& p = m.positions[v];
    if (!c.interior(p)) continue;
    const Expected x = c.truth(p);
    EXPECT_GE(k.k1[v], k.k2[v]);
    EXPECT_NEAR(k.dir1[v].norm(), 1.0, 1e-9);
    EXPECT_NEAR(k.dir1[v].dot(k.dir2[v]), 0.0, 1e-9);
    const double err = std::max(std::abs(k.k1[v] - x.k1), std::abs(k.k2[v] - x.k2)) * c.scale;
    e.worst = std::max(e.worst, err);
    e.mean += err;
    ++count;
    if (x.dir1.squaredNorm() > 0 && x.k1 - x.k2 > 0.1 / c.scale)
      e.direction = std::max(e.direction, 1.0 - std::abs(k.dir1[v].dot(x.dir1)));
  }
  e.mean /= std::max(count, 1);
  return e;
}

class Curvature : public ::testing::TestWithParam<CurvatureCase> {};

// Errors below this are rounding: the estimate is exact there.
constexpr double kExact = 1e-9;

TEST_P(Curvature, MatchesClosedFormAndConverges) {
  const CurvatureCase c = GetParam();
  const Errors e0 = curvatureErrors(c, 0), e1 = curvatureErrors(c, 1), e2 = curvatureErrors(c, 2);
  const std::string levels = "worst " + std::to_string(e0.worst) + " " + std::to_string(e1.worst) + " " +
                             std::to_string(e2.worst) + ", mean " + std::to_string(e0.mean) + " " +
                             std::to_string(e1.mean) + " " + std::to_string(e2.mean);
  EXPECT_LT(e2.worst, c.maxTolerance) << levels;
  EXPECT_TRUE(e2.mean < kExact || (e2.mean < 0.8 * e1.mean && e1.mean < 0.8 * e0.mean)) << levels;
  if (c.maxConverges) {
    EXPECT_TRUE(e2.worst < kExact || (e2.worst < 0.5 * e1.worst && e1.worst < 0.5 * e0.worst)) << levels;
  }
  EXPECT_LT(e2.direction, 1e-4);
}

// The cylinder grid is reproduced exactly; the torus converges at second
// order; on the icosphere the worst vertices (along the icosahedron's edges,
// where the angle-weighted normals are only first-order accurate) stay near
// 3 % while the mean converges.
INSTANTIATE_TEST_SUITE_P(
    ClosedForms, Curvature,
    ::testing::Values(CurvatureCase{"sphere", sphereAt, sphereTruth, everywhere, 1.5, 0.05, false},
                      CurvatureCase{"cylinder", cylinderAt, cylinderTruth, cylinderInterior, 1.2, kExact, true},
                      CurvatureCase{"torus", torusAt, torusTruth, everywhere, kr, 0.005, true}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Curvature, ExactNormalsGiveExactSphereCurvature) {
  // With the true normals the per-face fit is exact on a sphere (dN = dS / r),
  // so any error would come from the frame rotations and the averaging.
  const TriMesh m = test::icosphere(3, 0.8);
  std::vector<Vec3> radial;
  for (const Vec3& p : m.positions) radial.push_back(p.normalized());
  const MeshTopology topo = buildTopology(m);
  const MeshCurvature k = meshCurvature(m, topo, faceGeometry(m), radial);
  for (int v = 0; v < m.vertexCount(); ++v) {
    EXPECT_NEAR(k.k1[v], -1.25, 1e-9);
    EXPECT_NEAR(k.k2[v], -1.25, 1e-9);
  }
}

TEST(Curvature, SameResultOnOneAndTwoThreads) {
  const TriMesh m = test::torus(kR, kr, 96, 48);
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry faces = faceGeometry(m);
  const std::vector<Vec3> n = vertexNormals(m, topo, faces);
  MeshCurvature one, two;
  {
    ThreadLimit limit(1);
    one = meshCurvature(m, topo, faces, n);
  }
  {
    ThreadLimit limit(2);
    two = meshCurvature(m, topo, faces, n);
  }
  EXPECT_EQ(one.k1, two.k1);
  EXPECT_EQ(one.k2, two.k2);
}

TEST(Curvature, FlatAndDegenerateGiveZeroNotNaN) {
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0, 0}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}, {0, 4, 1}};  // the last one has zero area
  const MeshTopology topo = buildTopology(m);
  const FaceGeometry faces = faceGeometry(m);
  const MeshCurvature k = meshCurvature(m, topo, faces, vertexNormals(m, topo, faces));
  for (int v = 0; v < m.vertexCount(); ++v) {
    EXPECT_NEAR(k.k1[v], 0.0, 1e-12);
    EXPECT_NEAR(k.k2[v], 0.0, 1e-12);
    EXPECT_TRUE(k.dir1[v].allFinite() && k.dir2[v].allFinite());
  }
}

}  // namespace
}  // namespace silimp
