// The analytic-vs-tessellated comparison: second-order convergence on the
// builtin surfaces, the tessellation's welding, the non-converging "along"
// reference, non-conjugate grids, and the Monte Carlo z-scores.
#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "core/error.hpp"
#include "importance/compare.hpp"
#include "importance/grid_tessellation.hpp"
#include "mesh/mesh_topology.hpp"
#include "nurbs/surface.hpp"

namespace silimp {
namespace {

class BuiltinOrder : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinOrder, MeanErrorConvergesAtSecondOrder) {
  const auto s = builtinSurface(GetParam());
  ASSERT_TRUE(s);
  CompareOptions o;
  o.levels = {16, 32, 64, 128};
  const CompareResult r = compareSurface(GetParam(), *s, o);
  ASSERT_EQ(r.levels.size(), 4u);
  EXPECT_FALSE(r.levels[0].order);
  for (std::size_t k = 1; k < r.levels.size(); ++k) {
    ASSERT_TRUE(r.levels[k].order);
    EXPECT_LT(r.levels[k].meanError, r.levels[k - 1].meanError);
    EXPECT_LT(r.levels[k].diagonalShare, 1e-3);  // conjugate grids
  }
  // The finer levels: order 2.
  EXPECT_GE(*r.levels[3].order, 1.8);
  EXPECT_LE(*r.levels[3].order, 2.2);
  EXPECT_GE(*r.levels[2].order, 1.7);
  EXPECT_LT(r.levels[3].meanError, 1e-3);
  EXPECT_EQ(r.levels[3].triangles > 30000u, true);
}

INSTANTIATE_TEST_SUITE_P(Builtins, BuiltinOrder, ::testing::ValuesIn(builtinSurfaceNames()));

TEST(Compare, TheAlongEdgeReferenceDoesNotConverge) {
  // Along the edge measures the silhouette crossing the edge, not the fold
  // across it: on a cylinder every triangle is off by half, at every N.
  CompareOptions o;
  o.levels = {16, 64};
  o.reference = CompareReference::Along;
  const CompareResult r = compareSurface("cylinder", *builtinSurface("cylinder"), o);
  for (const CompareLevel& l : r.levels) EXPECT_NEAR(l.meanError, 0.5, 0.05);
}

TEST(Compare, NonConjugateGridsAreFlaggedByTheirDiagonals) {
  // z = u v: S_uv . N != 0, so the two triangles of a cell fold against each
  // other and Theorem 1 depends on the diagonal (docs/importance.md).
  std::vector<Vec3> poles;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) poles.emplace_back(i, j, 0.8 * i * j);
  const NurbsSurface s(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, poles);
  CompareOptions o;
  o.levels = {16, 32, 64};
  const CompareResult r = compareSurface("twisted", s, o);
  EXPECT_GT(r.levels.back().diagonalShare, 0.2);
  EXPECT_GT(r.levels.back().meanError, 0.1);
  EXPECT_LT(std::abs(*r.levels.back().order), 0.3);
}

TEST(Compare, PlanesAreFlatNotInfinitelyWrong) {
  // A tilted plane as a bilinear patch: both sides are rounding noise.
  std::vector<Vec3> poles;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) poles.emplace_back(3.0 * i, 2.0 * j, 0.3 * 3.0 * i + 0.2 * 2.0 * j + 7.0);
  const NurbsSurface s(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, poles);
  CompareOptions o;
  o.levels = {8, 16};
  const CompareResult r = compareSurface("plane", s, o);
  for (const CompareLevel& l : r.levels) {
    EXPECT_TRUE(l.flat);
    EXPECT_EQ(l.meanError, 0.0);
    EXPECT_EQ(l.maxError, 0.0);
    EXPECT_FALSE(l.order);
  }
}

TEST(Compare, MonteCarloAgreesWithBothTheorems) {
  CompareOptions o;
  o.levels = {12};
  o.monteCarlo = 20000;
  for (const char* name : {"torus", "sphere"}) {
    const CompareResult r = compareSurface(name, *builtinSurface(name), o);
    const CompareLevel& l = r.levels[0];
    ASSERT_TRUE(l.edges && l.cells);
    EXPECT_GT(l.edges->tested, 100u);
    EXPECT_EQ(l.cells->tested, 144u);
    // |z| of a standard normal: mean 0.80; the maximum of a few hundred below 4.5.
    EXPECT_LT(l.cells->maxZ, 4.5);
    EXPECT_NEAR(l.cells->meanZ, 0.8, 0.2);
    EXPECT_LT(l.edges->maxZ, 4.5);
  }
}

TEST(Compare, MaxErrorIsFirstOrderOnlyAlongTheRationalCirclesKnots) {
  // The NURBS torus's angles are rational quadratic quarter arcs, only C1 at
  // their joints: the flat-normal error changes there, so the worst triangle
  // (on a knot line) converges at first order while the mean stays second
  // order. The trigonometric torus, smooth everywhere, has both second order.
  CompareOptions o;
  o.levels = {32, 64, 128};
  const CompareResult nurbs = compareSurface("torus", *builtinSurface("torus"), o);
  const CompareResult trig = compareSurface("trig torus", test::TrigTorus(1.0, 0.4), o);
  const auto maxOrder = [](const CompareResult& r) { return std::log2(r.levels[1].maxError / r.levels[2].maxError); };
  EXPECT_NEAR(maxOrder(nurbs), 1.0, 0.15);
  EXPECT_NEAR(maxOrder(trig), 2.0, 0.15);
  EXPECT_NEAR(*trig.levels[2].order, 2.0, 0.1);
}

TEST(GridTessellation, WeldsSeamsAndPoles) {
  const GridTessellation sp = tessellateGrid(*builtinSurface("sphere"), 8);
  EXPECT_TRUE(sp.wrapU);
  EXPECT_FALSE(sp.wrapV);
  EXPECT_EQ(sp.mesh.vertexCount(), 8 * 7 + 2);         // 7 inner latitude rings and two poles
  EXPECT_EQ(sp.mesh.triangleCount(), 2 * 8 * 8 - 16);  // one triangle per pole cell
  const MeshTopology ts = buildTopology(sp.mesh);
  EXPECT_TRUE(ts.closedManifold());
  const GridTessellation cy = tessellateGrid(*builtinSurface("cylinder"), 8);
  const MeshTopology tc = buildTopology(cy.mesh);
  EXPECT_EQ(tc.boundaryEdgeCount, 16);  // the two rims
  const GridTessellation cn = tessellateGrid(*builtinSurface("cone"), 8);
  EXPECT_EQ(cn.mesh.vertexCount(), 8 * 8 + 1);  // the apex welded
  EXPECT_THROW(tessellateGrid(*builtinSurface("torus"), 0), InputError);
}

TEST(Compare, BadOptionsAreInputErrors) {
  CompareOptions o;
  o.levels = {};
  EXPECT_THROW(compareSurface("x", *builtinSurface("saddle"), o), InputError);
  o.levels = {0};
  EXPECT_THROW(compareSurface("x", *builtinSurface("saddle"), o), InputError);
  EXPECT_EQ(builtinSurface("teapot"), nullptr);
}

}  // namespace
}  // namespace silimp
