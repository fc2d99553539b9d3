// Seeding (paper §3, Algorithm 1; docs/strokes.md): seed counts follow importance
// x area (chi-square against the expected distribution), nothing lands in
// trimmed-away parts, thresholds hold, and results are deterministic.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "nurbs/construct.hpp"
#include "strokes/seeding.hpp"
#include "stroke_test_support.hpp"

namespace silimp {
namespace {

// Upper-tail p-value of a chi-square statistic with k degrees of freedom
// (Wilson-Hilferty: (X/k)^(1/3) is nearly normal).
double chiSquarePValue(double x, int k) {
  const double m = 1.0 - 2.0 / (9.0 * k), s = std::sqrt(2.0 / (9.0 * k));
  const double z = (std::cbrt(x / k) - m) / s;
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

double chiSquare(const std::vector<int>& observed, const std::vector<double>& expected, int* dof) {
  double x = 0.0;
  int bins = 0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] <= 0.0) {
      EXPECT_EQ(observed[i], 0) << "seeds in a bin of zero weight " << i;
      continue;
    }
    x += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
    ++bins;
  }
  *dof = bins - 1;
  return x;
}

// Random and stratified seeds pass a chi-square test (stratified ones with
// less spread than chance: only the upper tail matters). Blue noise trades
// exact proportions for spacing (elimination evens out density steps
// between neighbouring bins): its histogram must be within 5% in total
// variation.
void expectDistribution(const std::vector<int>& count, const std::vector<double>& expected, SeedPlacement p) {
  int dof = 0;
  const double x = chiSquare(count, expected, &dof);
  if (p != SeedPlacement::BlueNoise) {
    EXPECT_GT(chiSquarePValue(x, dof), 1e-3) << "chi2 " << x << " dof " << dof;
    return;
  }
  double tv = 0, n = 0;
  for (std::size_t i = 0; i < count.size(); ++i) tv += std::abs(count[i] - expected[i]), n += expected[i];
  EXPECT_LT(tv / (2 * n), 0.05);
}

TEST(Seeding, AllocationIsExactAndRoundsStochastically) {
  Rng rng(1, 1);
  std::vector<double> w(100);
  for (double& x : w) x = rng.uniform() < 0.2 ? 0.0 : rng.uniform();
  double total = 0;
  for (double x : w) total += x;
  for (int n : {0, 1, 7, 100, 1234}) {
    const std::vector<int> c = allocateSeeds(w, n, 5, 9);
    int sum = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      sum += c[i];
      const double e = n * w[i] / total;
      EXPECT_GE(c[i], std::floor(e) - 1e-9);
      EXPECT_LE(c[i], std::ceil(e) + 1e-9);
    }
    EXPECT_EQ(sum, n);
  }
  // Over many draws each count averages its expectation.
  std::vector<double> mean(w.size(), 0.0);
  for (int s = 0; s < 400; ++s) {
    const auto c = allocateSeeds(w, 37, 100 + s, 9);
    for (std::size_t i = 0; i < w.size(); ++i) mean[i] += c[i] / 400.0;
  }
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(mean[i], 37 * w[i] / total, 0.08);
}

TEST(Seeding, SobolPointsAreStratified) {
  // 256 points: one in every 1/16 x 1/16 cell (a (0,2)-net).
  std::vector<int> cells(256, 0);
  for (std::uint32_t i = 0; i < 256; ++i) {
    const Vec2 p = shiftedSobol2(i, 0x12345678u, 0x9abcdef0u);
    ++cells[int(p.y() * 16) * 16 + int(p.x() * 16)];
  }
  for (int c : cells) EXPECT_EQ(c, 1);
}

struct PlacementCase {
  SeedPlacement placement;
  const char* name;
};

class SeedDistribution : public ::testing::TestWithParam<PlacementCase> {};

// A surface part's texel grid as a seed target.
SeedTarget surfaceTarget(const Face& f, int width, int height, const Domain& domain, std::span<const float> weight,
                         std::span<const float> density, float threshold) {
  SeedTarget t;
  t.surface = &f;
  t.width = width;
  t.height = height;
  t.domain = domain;
  t.weight = weight;
  t.density = density;
  t.threshold = threshold;
  return t;
}

TEST_P(SeedDistribution, SurfaceSeedsFollowTheTexelWeights) {
  // A curved rational face with a random importance map; expected seeds per
  // texel ~ seedWeight (importance x area).
  const Face f = test::makeFace(test::randomRationalSurface(4));
  Rng rng(2, 1);
  const FaceImportance map = test::handMadeMap(f, 8, 8, [&](double, double) { return rng.uniform() < 0.15 ? 0.0 : rng.uniform(); });
  const SeedTarget t = surfaceTarget(f, map.width, map.height, map.domain, map.seedWeight, map.normalized, 0.0f);
  const int n = 20000;
  const std::vector<Seed> seeds = placeSeeds(std::span(&t, 1), n, GetParam().placement, 3, 1);
  ASSERT_EQ(static_cast<int>(seeds.size()), n);
  std::vector<int> count(64, 0);
  for (const Seed& s : seeds) {
    const int c = std::min(7, int((s.uv.x() - map.domain.u0) / map.du()));
    const int r = std::min(7, int((s.uv.y() - map.domain.v0) / map.dv()));
    ++count[r * 8 + c];
    EXPECT_LT((f.surface->point(s.uv.x(), s.uv.y()) - s.p).norm(), 1e-12);
  }
  double total = 0;
  for (float w : map.seedWeight) total += w;
  std::vector<double> expected;
  for (float w : map.seedWeight) expected.push_back(n * w / total);
  expectDistribution(count, expected, GetParam().placement);
}

TEST_P(SeedDistribution, MeshSeedsFollowTheTriangleWeights) {
  const TriMesh mesh = test::sphereMesh(Vec3::Zero(), 1.0, 6);
  Rng rng(3, 1);
  std::vector<float> weight, density;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto& tri = mesh.triangles[t];
    const double area = 0.5 * (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                                  .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]]).norm();
    density.push_back(static_cast<float>(rng.uniform()));
    weight.push_back(static_cast<float>(density.back() * area));
  }
  SeedTarget t;
  t.kind = PartKind::Mesh;
  t.mesh = &mesh;
  t.weight = weight;
  t.density = density;
  const int n = 30000;
  const std::vector<Seed> seeds = placeSeeds(std::span(&t, 1), n, GetParam().placement, 4, 1);
  ASSERT_EQ(static_cast<int>(seeds.size()), n);
  std::vector<int> count(mesh.triangleCount(), 0);
  for (const Seed& s : seeds) {
    ASSERT_GE(s.mesh.triangle, 0);
    EXPECT_GE(s.mesh.bary.x(), 0.0);
    EXPECT_GE(s.mesh.bary.y(), 0.0);
    EXPECT_LE(s.mesh.bary.x() + s.mesh.bary.y(), 1.0 + 1e-12);
    ++count[s.mesh.triangle];
  }
  double total = 0;
  for (float w : weight) total += w;
  std::vector<double> expected;
  for (float w : weight) expected.push_back(n * w / total);
  expectDistribution(count, expected, GetParam().placement);
}

TEST_P(SeedDistribution, SeedsWithinATriangleAreUniform) {
  // One triangle, many seeds: the paper's reflection trick gives a uniform
  // density, so the four midpoint sub-triangles get a quarter each.
  TriMesh mesh;
  mesh.positions = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0.5, 1.5, 0)};
  mesh.triangles = {Eigen::Vector3i(0, 1, 2)};
  const std::vector<float> w{1.0f};
  SeedTarget t;
  t.kind = PartKind::Mesh;
  t.mesh = &mesh;
  t.weight = w;
  const int n = 8000;
  const auto seeds = placeSeeds(std::span(&t, 1), n, GetParam().placement, 5, 1);
  std::vector<int> count(4, 0);
  for (const Seed& s : seeds) {
    const double b1 = s.mesh.bary.x(), b2 = s.mesh.bary.y(), b0 = 1 - b1 - b2;
    ++count[b0 > 0.5 ? 0 : b1 > 0.5 ? 1 : b2 > 0.5 ? 2 : 3];
  }
  expectDistribution(count, std::vector<double>(4, n / 4.0), GetParam().placement);
}

INSTANTIATE_TEST_SUITE_P(Placements, SeedDistribution,
                         ::testing::Values(PlacementCase{SeedPlacement::Random, "Random"},
                                           PlacementCase{SeedPlacement::Stratified, "Stratified"},
                                           PlacementCase{SeedPlacement::BlueNoise, "BlueNoise"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Seeding, TrimmedAwayPartsGetNoSeeds) {
  // A plane with a hole and a map that (wrongly) weighs every texel: seeds
  // must still avoid the hole.
  const Face f = test::squareWithHole(0.3);
  std::vector<float> w(100, 1.0f);
  for (SeedPlacement p : {SeedPlacement::Random, SeedPlacement::Stratified, SeedPlacement::BlueNoise}) {
    const SeedTarget t = surfaceTarget(f, 10, 10, f.surface->domain(), w, {}, 0.0f);
    const auto seeds = placeSeeds(std::span(&t, 1), 5000, p, 6, 1);
    EXPECT_GT(seeds.size(), 3000u);
    for (const Seed& s : seeds) {
      EXPECT_TRUE(f.inside(s.uv.x(), s.uv.y()));
      EXPECT_GT((s.uv - Vec2(0.5, 0.5)).norm(), 0.3 - 1e-4);
    }
  }
}

TEST(Seeding, ThresholdKeepsSeedsWhereImportanceIsHigh) {
  const Face f = test::makeFace(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)));
  const FaceImportance map = test::handMadeMap(f, 16, 16, [](double u, double) { return u; });
  const SeedTarget t = surfaceTarget(f, map.width, map.height, map.domain, map.seedWeight, map.normalized, 0.6f);
  const auto seeds = placeSeeds(std::span(&t, 1), 2000, SeedPlacement::Random, 7, 1);
  EXPECT_EQ(seeds.size(), 2000u);
  for (const Seed& s : seeds) EXPECT_GE(s.uv.x(), 0.5625);  // texel columns with centre u >= 0.6
}

TEST(Seeding, DeterministicAndSeedDependent) {
  const Face f = test::makeFace(test::randomRationalSurface(5));
  const FaceImportance map = test::handMadeMap(f, 12, 12, [](double u, double v) { return u * v; });
  const SeedTarget t = surfaceTarget(f, map.width, map.height, map.domain, map.seedWeight, map.normalized, 0.0f);
  for (SeedPlacement p : {SeedPlacement::Random, SeedPlacement::Stratified, SeedPlacement::BlueNoise}) {
    const auto a = placeSeeds(std::span(&t, 1), 500, p, 8, 1), b = placeSeeds(std::span(&t, 1), 500, p, 8, 1);
    const auto c = placeSeeds(std::span(&t, 1), 500, p, 9, 1);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].uv, b[i].uv);
    EXPECT_NE(a[0].uv, c[0].uv);
  }
}

TEST(Seeding, BlueNoiseSpreadsSeeds) {
  // Mean nearest-neighbour distance grows from random to blue noise on a
  // uniform plane (random ~0.5/sqrt(n), a good blue noise ~0.9/sqrt(n)).
  const Face f = test::makeFace(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)));
  const FaceImportance map = test::handMadeMap(f, 8, 8, [](double, double) { return 1.0; });
  const SeedTarget t = surfaceTarget(f, 8, 8, map.domain, map.seedWeight, map.normalized, 0.0f);
  auto meanNearest = [&](SeedPlacement p) {
    const auto s = placeSeeds(std::span(&t, 1), 400, p, 10, 1);
    double sum = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      double best = 1e300;
      for (std::size_t j = 0; j < s.size(); ++j)
        if (i != j) best = std::min(best, (s[i].p - s[j].p).norm());
      sum += best;
    }
    return sum / s.size() * std::sqrt(400.0);
  };
  const double random = meanNearest(SeedPlacement::Random), blue = meanNearest(SeedPlacement::BlueNoise);
  const double strat = meanNearest(SeedPlacement::Stratified);
  EXPECT_LT(random, 0.6);
  EXPECT_GT(blue, 0.75);
  EXPECT_GT(strat, random);
}

}  // namespace
}  // namespace silimp
