// Theorem 1 (edges, including the non-manifold fan rule) and the exact form
// of Theorem 2 (cells) against Monte Carlo over 10^6 random view directions.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "analytic_surfaces.hpp"
#include "core/rng.hpp"
#include "importance/mesh_importance.hpp"
#include "importance/monte_carlo.hpp"
#include "importance/surface_importance.hpp"
#include "nurbs/construct.hpp"

namespace silimp {
namespace {

constexpr std::size_t kDirections = 1000000;
constexpr double kMaxZ = 4.0;

// Each case draws its own directions, so the z-scores are independent.
ViewDirections directionsFor(std::uint64_t caseId) { return randomViewDirections(kDirections, 2024, caseId); }

// A unit vector at angle t from a (unit) in a random plane through a.
Vec3 atAngle(const Vec3& a, double t, Rng& rng) {
  Vec3 w = rng.direction();
  w = (w - w.dot(a) * a).normalized();
  return std::cos(t) * a + std::sin(t) * w;
}

class EdgeTheorem1 : public ::testing::TestWithParam<int> {};

TEST_P(EdgeTheorem1, AlphaOverPiMatchesMonteCarlo) {
  const int id = GetParam();
  Rng rng(11, id);
  const Vec3 a = rng.direction();
  // Angles from nearly flat to nearly folded back; normals of any length.
  const double alpha = id == 0 ? 1e-3 : id == 1 ? M_PI - 1e-2 : rng.uniform(0.0, M_PI);
  const Vec3 b = atAngle(a, alpha, rng);
  const std::array<Vec3, 2> n = {a * rng.uniform(0.1, 10.0), b * rng.uniform(0.1, 10.0)};
  const double p = dihedralProbability(n[0], n[1]);
  EXPECT_NEAR(p, alpha / M_PI, 1e-12);
  const ViewDirections dirs = directionsFor(100 + id);
  EXPECT_LT(std::abs(zScore(countMixedSigns(dirs, n), dirs.size(), p)), kMaxZ) << "alpha " << alpha;
}

INSTANTIATE_TEST_SUITE_P(RandomPairs, EdgeTheorem1, ::testing::Range(0, 12));

// k faces around one edge: normals orthogonal to the edge.
class FanRule : public ::testing::TestWithParam<int> {};

TEST_P(FanRule, SmallestArcOverPiMatchesMonteCarlo) {
  const int id = GetParam();
  Rng rng(12, id);
  const Vec3 edge = rng.direction();
  const Vec3 e1 = (rng.direction().cross(edge)).normalized(), e2 = edge.cross(e1);
  const int k = 3 + id % 4;
  // Half the cases crowd the normals into an arc < pi, the others spread them.
  const double spread = id % 2 ? rng.uniform(0.2, 0.9) * M_PI : 2.0 * M_PI;
  const double start = rng.uniform(0.0, 2.0 * M_PI);
  std::vector<Vec3> n;
  for (int i = 0; i < k; ++i) {
    const double t = start + (i == 0 ? 0.0 : i == 1 ? spread : rng.uniform(0.0, spread));
    n.push_back(rng.uniform(0.5, 2.0) * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  const double p = fanProbability(n, edge);
  if (id % 2) {
    EXPECT_NEAR(p, spread / M_PI, 1e-9);
  }
  const ViewDirections dirs = directionsFor(200 + id);
  const std::size_t count = countMixedSigns(dirs, n);
  if (p == 1.0)
    EXPECT_GT(count, dirs.size() * 0.999);  // only near-degenerate spreads miss a few
  else
    EXPECT_LT(std::abs(zScore(count, dirs.size(), p)), kMaxZ) << k << " faces, spread " << spread;
}

INSTANTIATE_TEST_SUITE_P(NonManifoldEdges, FanRule, ::testing::Range(0, 10));

TEST(FanRule, TwoFacesAgreeWithTheorem1) {
  Rng rng(13);
  for (int i = 0; i < 100; ++i) {
    const Vec3 edge = rng.direction();
    const Vec3 e1 = rng.direction().cross(edge).normalized(), e2 = edge.cross(e1);
    const double t1 = rng.uniform(0, 2 * M_PI), t2 = rng.uniform(0, 2 * M_PI);
    const std::array<Vec3, 2> n = {std::cos(t1) * e1 + std::sin(t1) * e2, std::cos(t2) * e1 + std::sin(t2) * e2};
    EXPECT_NEAR(fanProbability(n, edge), dihedralProbability(n[0], n[1]), 1e-12);
  }
}

// Cells: the four corner normals of [u0,u1] x [v0,v1] on a surface.
struct CellCase {
  std::string surface;
  int id;
};

std::shared_ptr<const ParametricSurface> surfaceFor(const CellCase& c) {
  if (c.surface == "rational") return test::randomRationalPatch(1000 + c.id);
  if (c.surface == "torus") return std::make_shared<test::TrigTorus>(1.0, 0.4);
  if (c.surface == "sphere") return std::make_shared<NurbsSurface>(sphere(Vec3::Zero(), 2.0));
  return std::make_shared<NurbsSurface>(saddle(0.7));
}

class CellTheorem2 : public ::testing::TestWithParam<CellCase> {};

TEST_P(CellTheorem2, HullPerimeterOver2PiMatchesMonteCarlo) {
  const CellCase& c = GetParam();
  const auto s = surfaceFor(c);
  const Domain D = s->domain();
  Rng rng(14, c.id);
  // Small (1%) to medium (30%) cells anywhere in the domain.
  const double fu = rng.uniform(0.01, 0.3), fv = rng.uniform(0.01, 0.3);
  const double u0 = D.u0 + rng.uniform(0.0, 1.0 - fu) * D.width(), v0 = D.v0 + rng.uniform(0.0, 1.0 - fv) * D.height();
  const Domain cell{u0, u0 + fu * D.width(), v0, v0 + fv * D.height()};
  const std::array<Vec3, 4> n = {s->evaluate(cell.u0, cell.v0).f.n, s->evaluate(cell.u1, cell.v0).f.n,
                                 s->evaluate(cell.u1, cell.v1).f.n, s->evaluate(cell.u0, cell.v1).f.n};
  bool in = true;
  const double p = exactCellProbability(n, &in);
  EXPECT_EQ(p, cellImportance(*s, cell).exact);
  const ViewDirections dirs = directionsFor(300 + c.id + 50 * (c.surface[0] - 'a'));
  const std::size_t count = countMixedSigns(dirs, n);
  if (!in) {
    EXPECT_EQ(p, 1.0);
    EXPECT_GT(count, dirs.size() * 0.999);
  } else {
    EXPECT_LT(std::abs(zScore(count, dirs.size(), p)), kMaxZ) << c.surface << " cell " << fu << " x " << fv;
  }
}

std::vector<CellCase> cellCases() {
  std::vector<CellCase> v;
  for (const char* s : {"rational", "torus", "sphere", "saddle"})
    for (int i = 0; i < 5; ++i) v.push_back({s, i});
  return v;
}

INSTANTIATE_TEST_SUITE_P(Cells, CellTheorem2, ::testing::ValuesIn(cellCases()),
                         [](const auto& info) { return info.param.surface + std::to_string(info.param.id); });

// Unit vector at polar angle t from +z, azimuth a (degrees).
Vec3 polar(double t, double a) {
  const double tr = t * M_PI / 180.0, ar = a * M_PI / 180.0;
  return {std::sin(tr) * std::cos(ar), std::sin(tr) * std::sin(ar), std::cos(tr)};
}

// Four normals 70 degrees from +z at azimuths 0, 10, 50 and 250: in a
// hemisphere (around +z), yet the sum's direction sees the one at 250 degrees
// from behind, and a search that normalises between steps went round in a
// cycle and answered "no hemisphere" (probability 1).
TEST(SphericalHull, WideSetFoundInItsHemisphere) {
  const std::array<Vec3, 4> n = {polar(70, 0), polar(70, 10), polar(70, 50), polar(70, 250)};
  bool in = false;
  const double p = exactCellProbability(n, &in);
  EXPECT_TRUE(in);
  const ViewDirections dirs = directionsFor(900);
  const std::size_t count = countMixedSigns(dirs, n);
  EXPECT_LT(std::abs(zScore(count, dirs.size(), p)), kMaxZ) << p;
  EXPECT_NEAR(p, 0.786, 0.002);
}

// Random sets of 3 to 12 normals, each 60 to 85 degrees from a common centre
// at random azimuths: always in a hemisphere, and the hull's perimeter over
// 2 pi is the probability of mixed signs (Monte Carlo).
class WideCells : public ::testing::TestWithParam<int> {};

TEST_P(WideCells, HullPerimeterOver2PiMatchesMonteCarlo) {
  Rng rng(77, GetParam());
  const Vec3 centre = rng.direction();
  std::vector<Vec3> n(3 + GetParam() % 10);
  for (Vec3& q : n) q = atAngle(centre, rng.uniform(60.0, 85.0) * M_PI / 180.0, rng);
  bool in = false;
  const double p = exactCellProbability(n, &in);
  EXPECT_TRUE(in);
  const ViewDirections dirs = directionsFor(1000 + GetParam());
  const std::size_t count = countMixedSigns(dirs, n);
  EXPECT_LT(std::abs(zScore(count, dirs.size(), p)), kMaxZ) << n.size() << " normals, p " << p;
}

INSTANTIATE_TEST_SUITE_P(Random, WideCells, ::testing::Range(0, 30));

// No open hemisphere holds normals that surround a line through the origin.
TEST(SphericalHull, SurroundingSetsAreInNoHemisphere) {
  const std::array<Vec3, 3> flat = {polar(90, 0), polar(90, 120), polar(90, 240)};
  const std::array<Vec3, 4> tetra = {polar(0, 0), polar(109.47, 0), polar(109.47, 120), polar(109.47, 240)};
  bool in = true;
  EXPECT_EQ(exactCellProbability(flat, &in), 1.0);
  EXPECT_FALSE(in);
  in = true;
  EXPECT_EQ(exactCellProbability(tetra, &in), 1.0);
  EXPECT_FALSE(in);
}

TEST(SphericalHull, DegenerateHulls) {
  const Vec3 a = Vec3(1, 2, 3).normalized();
  Rng rng(15);
  const Vec3 b = atAngle(a, 0.3, rng);
  // A point; a segment counted twice; collinear points on one great arc.
  EXPECT_EQ(sphericalHullPerimeter(std::array<Vec3, 3>{a, a, a}), 0.0);
  EXPECT_NEAR(sphericalHullPerimeter(std::array<Vec3, 2>{a, b}), 0.6, 1e-12);
  const Vec3 mid = (a + b).normalized();
  EXPECT_NEAR(sphericalHullPerimeter(std::array<Vec3, 4>{a, mid, b, mid}), 0.6, 1e-12);
  // Two normals: Theorem 2 reduces to Theorem 1.
  EXPECT_NEAR(exactCellProbability(std::array<Vec3, 4>{a, a, b, b}), 0.3 / M_PI, 1e-12);
}

TEST(SphericalHull, SquareAroundThePoleMatchesSphericalTrigonometry) {
  // Four points at polar angle t, 90 degrees apart: neighbours are a chord
  // sqrt(2) sin t apart, so each side is the great arc 2 asin(sin t / sqrt 2).
  for (double t : {1e-4, 0.1, 0.7, 1.4}) {
    std::array<Vec3, 4> p;
    for (int k = 0; k < 4; ++k)
      p[k] = Vec3(std::sin(t) * std::cos(k * M_PI / 2), std::sin(t) * std::sin(k * M_PI / 2), std::cos(t));
    const double side = 2.0 * std::asin(std::sin(t) / std::sqrt(2.0));
    EXPECT_NEAR(sphericalHullPerimeter(p), 4.0 * side, 1e-9 * side) << t;
    // An interior point changes nothing.
    const std::array<Vec3, 5> q = {p[0], p[1], Vec3::UnitZ(), p[2], p[3]};
    EXPECT_NEAR(sphericalHullPerimeter(q), 4.0 * side, 1e-9 * side);
  }
}

TEST(SphericalHull, CellOrderAndAnyOrderAgree) {
  // Corners in cyclic order take the convex-quadrilateral path; the same
  // points in a crossed order (not a simple polygon) take the general hull.
  Rng rng(16);
  for (int i = 0; i < 500; ++i) {
    const Vec3 c = rng.direction();
    const double r = std::exp(rng.uniform(std::log(1e-6), std::log(0.8)));
    std::array<Vec3, 4> q;
    double a = rng.uniform(0, 2 * M_PI);
    for (int k = 0; k < 4; ++k) {
      a += rng.uniform(0.2, 1.5);
      q[k] = atAngle(c, r * rng.uniform(0.5, 1.0), rng);
    }
    const std::array<Vec3, 4> crossed = {q[0], q[2], q[1], q[3]};
    const std::array<Vec3, 5> five = {q[0], q[1], q[2], q[3], q[0]};  // > 4 points: always the general hull
    const double want = sphericalHullPerimeter(five);
    EXPECT_NEAR(sphericalHullPerimeter(q), want, 1e-12 * want);
    EXPECT_NEAR(sphericalHullPerimeter(crossed), want, 1e-12 * want);
  }
}

TEST(SphericalHull, NoOpenHemisphereGivesProbabilityOne) {
  const std::array<Vec3, 4> n = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), Vec3(0, -1, 1).normalized()};
  bool in = true;
  EXPECT_EQ(exactCellProbability(n, &in), 1.0);
  EXPECT_FALSE(in);
  const ViewDirections dirs = randomViewDirections(100000, 5);
  EXPECT_EQ(countMixedSigns(dirs, n), dirs.size());
  // A wide set that is still in a hemisphere (the mean normal does not show it).
  const std::array<Vec3, 4> w = {Vec3(1, 0, 0.05).normalized(), Vec3(-1, 0.02, 0.05).normalized(),
                                 Vec3(-1, -0.02, 0.05).normalized(), Vec3(-1, 0, 0.06).normalized()};
  const double p = exactCellProbability(w, &in);
  EXPECT_TRUE(in);
  EXPECT_LT(std::abs(zScore(countMixedSigns(directionsFor(400), w), kDirections, p)), kMaxZ);
}

}  // namespace
}  // namespace silimp
