// Importance maps and computeImportance (paper §3): texels equal per-cell
// evaluation, trims, the integral of sigma, normalisation, Fig. 7 levels,
// sampling, seed weights and thread-count independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_surfaces.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "importance/importance_map.hpp"
#include "importance/mesh_importance.hpp"
#include "importance/quantile.hpp"
#include "importance/surface_importance.hpp"
#include "nurbs/construct.hpp"

namespace silimp {
namespace {

Face faceOf(std::shared_ptr<const ParametricSurface> s, std::shared_ptr<const Trim> trim = nullptr) {
  Face f;
  f.surface = std::move(s);
  f.trim = std::move(trim);
  return f;
}

// A channel's texels, for comparisons that print what differs.
std::vector<float> channelValues(std::span<const float> channel) { return {channel.begin(), channel.end()}; }

FaceImportance mapOf(const Face& f, int w, int h, unsigned channels = kMapPaper | kMapExact | kMapIntrinsic,
                     SurfaceMethod method = SurfaceMethod::Paper) {
  const MapJob job{&f, mapDomain(f), w, h};
  std::vector<FaceImportance> out(1);
  computeFaceMaps({&job, 1}, channels, method, 4, out);
  return out[0];
}

// A polygon trim (no curves needed: classification uses the polyline).
std::shared_ptr<const Trim> polygonTrim(std::vector<std::vector<Vec2>> loops) {
  std::vector<TrimLoop> l;
  for (auto& p : loops) l.push_back(TrimLoop{{}, std::move(p)});
  return std::make_shared<const Trim>(std::move(l), 0.0);
}

class MapMatchesCells : public ::testing::TestWithParam<int> {};

TEST_P(MapMatchesCells, EveryTexelIsItsCell) {
  const int id = GetParam();
  const std::shared_ptr<const ParametricSurface> s =
      id == 0   ? std::shared_ptr<const ParametricSurface>(std::make_shared<NurbsSurface>(sphere(Vec3::Zero(), 1.5)))
      : id == 1 ? std::make_shared<NurbsSurface>(torus(Vec3(1, 0, 0), 2.0, 0.5))
                : std::shared_ptr<const ParametricSurface>(test::randomRationalPatch(800 + id));
  const Face f = faceOf(s);
  const FaceImportance m = mapOf(f, 13, 7);
  ASSERT_EQ(m.value.size(), 13u * 7u);
  const double du = m.du(), dv = m.dv();
  for (int r = 0; r < m.height; ++r)
    for (int c = 0; c < m.width; ++c) {
      const Domain cell{m.domain.u0 + c * du, m.domain.u0 + (c + 1) * du, m.domain.v0 + r * dv,
                        m.domain.v0 + (r + 1) * dv};
      const CellImportance ci = cellImportance(*s, cell);
      const std::size_t i = static_cast<std::size_t>(r) * m.width + c;
      EXPECT_NEAR(m.paper[i], ci.paper, 1e-6 * std::max(1.0, ci.paper));
      EXPECT_NEAR(m.exact[i], ci.exact, 1e-6 * std::max(1.0, ci.exact));
      EXPECT_NEAR(m.intrinsic[i], ci.intrinsic, 1e-5 * std::max(1.0, ci.intrinsic));
      EXPECT_EQ(m.value[i], m.paper[i]);
      EXPECT_EQ(m.coverage[i], 1.0f);
      const SurfacePoint sp = s->evaluate(cell.center().x(), cell.center().y());
      EXPECT_NEAR(m.area[i], sp.f.area * du * dv, 1e-6 * sp.f.area * du * dv + 1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(Surfaces, MapMatchesCells, ::testing::Range(0, 4));

// Expected silhouette length: sum of sigma x area, a midpoint rule
// (second order); the closed forms are 2 pi r and 2 h.
TEST(ImportanceMap, SigmaIntegratesToTheExpectedSilhouetteLength) {
  for (double r : {0.5, 3.0}) {
    const Face f = faceOf(std::make_shared<NurbsSurface>(sphere(Vec3(0, 1, 2), r)));
    const FaceImportance m = mapOf(f, 256, 256, kMapIntrinsic, SurfaceMethod::Intrinsic);
    EXPECT_NEAR(expectedSilhouetteLength(m), 2 * M_PI * r, 1e-4 * 2 * M_PI * r);
  }
  for (double h : {1.0, 4.0}) {
    const Face f = faceOf(std::make_shared<NurbsSurface>(cylinder(Vec3::Zero(), 0.7, 1.0, 1.0 + h)));
    const FaceImportance m = mapOf(f, 128, 16, kMapIntrinsic, SurfaceMethod::Intrinsic);
    EXPECT_NEAR(expectedSilhouetteLength(m), 2 * h, 1e-4 * 2 * h);
  }
}

TEST(ImportanceMap, TrimmedAwayTexelsAreZeroAndPartialOnesKnowTheirShare) {
  // The unit square of a patch, keeping the triangle u + v <= 1 minus a
  // square hole [0.1, 0.3]^2.
  const auto s = test::randomRationalPatch(900);
  const Face f = faceOf(s, polygonTrim({{{0, 0}, {1, 0}, {0, 1}}, {{0.1, 0.1}, {0.1, 0.3}, {0.3, 0.3}, {0.3, 0.1}}}));
  const FaceImportance m = mapOf(f, 40, 40);
  const FaceImportance full = mapOf(faceOf(s), 40, 40);
  double covered = 0.0;
  for (int r = 0; r < 40; ++r)
    for (int c = 0; c < 40; ++c) {
      const std::size_t i = r * 40 + c;
      // In units of a texel (1/40): the diagonal is c + r = 40, the hole [4, 12]^2.
      const bool outside = c + r >= 40 || (c >= 4 && c + 1 <= 12 && r >= 4 && r + 1 <= 12);
      const bool inside = c + r + 2 <= 40 && (c + 1 <= 4 || c >= 12 || r + 1 <= 4 || r >= 12);
      if (outside) {
        EXPECT_EQ(m.coverage[i], 0.0f);
        EXPECT_EQ(m.value[i], 0.0f);
        EXPECT_EQ(m.paper[i], 0.0f);
        EXPECT_EQ(m.exact[i], 0.0f);
        EXPECT_EQ(m.intrinsic[i], 0.0f);
      } else if (inside) {
        EXPECT_EQ(m.coverage[i], 1.0f);
      } else {
        // Cut by the diagonal: half the texel (exact along u, 4 sub-rows in v).
        EXPECT_GT(m.coverage[i], 0.0f);
        EXPECT_LT(m.coverage[i], 1.0f);
      }
      if (m.coverage[i] > 0.0f) {
        EXPECT_EQ(m.value[i], full.value[i]);
      }
      covered += m.coverage[i];
    }
  EXPECT_NEAR(covered / 1600.0, 0.5 - 0.04, 1e-3);
}

TEST(ImportanceMap, MapDomainFollowsTheTrimExtent) {
  const auto s = test::randomRationalPatch(901);
  const Face f = faceOf(s, polygonTrim({{{0.2, 0.3}, {0.6, 0.3}, {0.6, 0.9}, {0.2, 0.9}}}));
  const Domain d = mapDomain(f);
  EXPECT_DOUBLE_EQ(d.u0, 0.2);
  EXPECT_DOUBLE_EQ(d.u1, 0.6);
  EXPECT_DOUBLE_EQ(d.v0, 0.3);
  EXPECT_DOUBLE_EQ(d.v1, 0.9);
  const FaceImportance m = mapOf(f, 8, 8);
  for (float c : m.coverage) EXPECT_EQ(c, 1.0f);
}

Scene testScene() {
  Scene sc;
  SceneObject a;
  a.name = "sphere and torus";
  a.faces.push_back(faceOf(std::make_shared<NurbsSurface>(sphere(Vec3::Zero(), 1.0))));
  Face t = faceOf(std::make_shared<NurbsSurface>(torus(Vec3(3, 0, 0), 1.0, 0.3)));
  t.reversed = true;
  a.faces.push_back(t);
  a.faces.push_back(faceOf(test::randomRationalPatch(902), polygonTrim({{{0.1, 0.1}, {0.9, 0.2}, {0.5, 0.8}}})));
  sc.objects.push_back(a);
  SceneObject b;  // a mesh: a tessellated cube (boundary-free)
  b.name = "cube";
  auto m = std::make_shared<TriMesh>();
  for (int k = 0; k < 8; ++k) m->positions.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m->triangles.emplace_back(f[0], f[1], f[2]);
    m->triangles.emplace_back(f[0], f[2], f[3]);
  }
  b.mesh = m;
  sc.objects.push_back(b);
  SceneObject c = a;  // not taking part
  c.importance = false;
  sc.objects.push_back(c);
  return sc;
}

TEST(SceneImportance, NormalisedValuesSeedWeightsAndLevels) {
  const Scene sc = testScene();
  ImportanceOptions o;
  o.resolution = 64;
  o.method = SurfaceMethod::Exact;
  const SceneImportance si = computeImportance(sc, o);
  ASSERT_EQ(si.objects.size(), 3u);
  EXPECT_TRUE(si.objects[2].faces.empty());
  EXPECT_FALSE(si.objects[2].mesh);
  ASSERT_EQ(si.objects[0].faces.size(), 3u);
  EXPECT_GT(si.surfaceNormalizer, 0.0);
  // The cube: every edge is a 90 degree fold (0.5) or a flat diagonal (0).
  const MeshImportance& mi = *si.objects[1].mesh;
  for (std::size_t e = 0; e < mi.edge.size(); ++e)
    EXPECT_TRUE(mi.edge[e] == 0.0f || std::abs(mi.edge[e] - 0.5f) < 1e-6);
  EXPECT_NEAR(si.meshNormalizer, 1.0 / 3.0, 1e-6);  // every triangle: two folds and a diagonal
  for (float t : mi.triangleNormalized) EXPECT_NEAR(t, 1.0f, 1e-6);
  for (std::size_t t = 0; t < mi.seedWeight.size(); ++t) EXPECT_NEAR(mi.seedWeight[t], 0.5f, 1e-6);  // area 1/2

  std::vector<float> all;
  for (const FaceImportance& f : si.objects[0].faces) {
    for (std::size_t i = 0; i < f.value.size(); ++i) {
      EXPECT_GE(f.normalized[i], 0.0f);
      EXPECT_LE(f.normalized[i], 1.0f);
      EXPECT_NEAR(f.normalized[i], std::min(1.0, f.value[i] / si.surfaceNormalizer), 1e-6);
      EXPECT_NEAR(f.seedWeight[i], f.normalized[i] * f.area[i] * f.coverage[i], 1e-9);
      if (f.coverage[i] == 0.0f) {
        EXPECT_EQ(f.seedWeight[i], 0.0f);
      }
      if (f.coverage[i] > 0.0f) all.push_back(f.value[i]);
    }
  }
  // Fig. 7 levels: monotone, everything at 0, only saturated texels at 1.
  double prev = 1.1;
  for (float t : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
    const double a = areaFractionAtLevel(si, sc, t);
    EXPECT_LE(a, prev);
    prev = a;
    if (t == 0.0f) {
      EXPECT_NEAR(a, 1.0, 1e-12);
    }
  }
  const FaceImportance& sphereMap = si.objects[0].faces[0];
  const auto at1 = texelsAtLevel(sphereMap, 1.0f);
  for (std::size_t i = 0; i < at1.size(); ++i) EXPECT_EQ(bool(at1[i]), sphereMap.normalized[i] >= 1.0f);
  EXPECT_EQ(edgesAtLevel(mi, 0.9f).size(), 12u);  // the cube's folds
  EXPECT_EQ(trianglesAtLevel(mi, 0.9f).size(), 12u);
}

TEST(SceneImportance, ReversedFacesHaveTheSameMaps) {
  Scene sc = testScene();
  ImportanceOptions o;
  o.resolution = 32;
  o.allChannels = true;
  const SceneImportance a = computeImportance(sc, o);
  for (Face& f : sc.objects[0].faces) f.reversed = !f.reversed;
  const SceneImportance b = computeImportance(sc, o);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(channelValues(a.objects[0].faces[k].paper), channelValues(b.objects[0].faces[k].paper));
    EXPECT_EQ(channelValues(a.objects[0].faces[k].exact), channelValues(b.objects[0].faces[k].exact));
    EXPECT_EQ(channelValues(a.objects[0].faces[k].intrinsic), channelValues(b.objects[0].faces[k].intrinsic));
  }
}

TEST(SceneImportance, OneAndTwoThreadsGiveIdenticalResults) {
  const Scene sc = testScene();
  ImportanceOptions o;
  o.allChannels = true;
  o.maxResolution = 96;  // automatic sizes
  SceneImportance one, two;
  {
    ThreadLimit limit(1);
    one = computeImportance(sc, o);
  }
  {
    ThreadLimit limit(2);
    two = computeImportance(sc, o);
  }
  EXPECT_EQ(one.surfaceNormalizer, two.surfaceNormalizer);
  EXPECT_EQ(one.meshNormalizer, two.meshNormalizer);
  for (std::size_t k = 0; k < 3; ++k) {
    const FaceImportance &x = one.objects[0].faces[k], &y = two.objects[0].faces[k];
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    EXPECT_EQ(channelValues(x.value), channelValues(y.value));
    EXPECT_EQ(channelValues(x.normalized), channelValues(y.normalized));
    EXPECT_EQ(channelValues(x.seedWeight), channelValues(y.seedWeight));
    EXPECT_EQ(channelValues(x.exact), channelValues(y.exact));
    EXPECT_EQ(channelValues(x.intrinsic), channelValues(y.intrinsic));
    EXPECT_EQ(channelValues(x.coverage), channelValues(y.coverage));
  }
  EXPECT_EQ(one.objects[1].mesh->edge, two.objects[1].mesh->edge);
  EXPECT_EQ(one.objects[1].mesh->vertex, two.objects[1].mesh->vertex);
}

TEST(SceneImportance, AutomaticResolutionFollowsTheFacesSize) {
  Scene sc;
  SceneObject o;
  o.faces.push_back(faceOf(std::make_shared<NurbsSurface>(cylinder(Vec3::Zero(), 1.0, 0.0, 10.0))));
  o.faces.push_back(faceOf(std::make_shared<NurbsSurface>(sphere(Vec3(0, 0, 5), 0.02))));
  sc.objects.push_back(o);
  ImportanceOptions opt;
  opt.maxResolution = 200;
  const SceneImportance si = computeImportance(sc, opt);
  const FaceImportance &cyl = si.objects[0].faces[0], &sph = si.objects[0].faces[1];
  // Texels of about diagonal / 200 in 3-D: the cylinder is 2 pi around and 10 long.
  const double texel = sc.bounds().diagonal() / 200.0;
  EXPECT_NEAR(cyl.width, 2 * M_PI / texel, 2.0);
  EXPECT_NEAR(cyl.height, 10.0 / texel, 2.0);
  EXPECT_EQ(sph.width, 8);  // the minimum
  EXPECT_TRUE(cyl.periodicU);
  EXPECT_FALSE(cyl.periodicV);
}

TEST(SceneImportance, SampleInterpolatesAndWraps) {
  Scene sc;
  SceneObject o;
  o.faces.push_back(faceOf(test::randomRationalPatch(903), polygonTrim({{{0, 0}, {0.5, 0}, {0.5, 1}, {0, 1}}})));
  o.faces.push_back(faceOf(std::make_shared<NurbsSurface>(torus(Vec3::Zero(), 2.0, 1.0))));
  sc.objects.push_back(o);
  ImportanceOptions opt;
  opt.resolution = 16;
  const SceneImportance si = computeImportance(sc, opt);
  const FaceImportance& p = si.objects[0].faces[0];
  // At texel centres sample() returns the texel.
  for (int r = 0; r < p.height; ++r)
    for (int c = 0; c < p.width; ++c) {
      const double u = p.domain.u0 + (c + 0.5) * p.du(), v = p.domain.v0 + (r + 0.5) * p.dv();
      EXPECT_NEAR(p.sample(u, v), p.normalized[r * p.width + c], 1e-6);
    }
  // Between centres: the bilinear mix.
  const double u = p.domain.u0 + 3.25 * p.du(), v = p.domain.v0 + 5.5 * p.dv();
  const float* n = p.normalized.data();
  const double want = 0.25 * n[5 * 16 + 2] + 0.75 * n[5 * 16 + 3];  // x = 2.75, y = 5 in texel centres
  EXPECT_NEAR(p.sample(u, v), want, 1e-6);
  // The torus wraps: half a texel from the seam mixes the first and last columns.
  const FaceImportance& t = si.objects[0].faces[1];
  const double v0 = t.domain.v0 + 4.5 * t.dv();
  EXPECT_NEAR(t.sample(t.domain.u0, v0), 0.5 * (t.normalized[4 * 16] + t.normalized[4 * 16 + 15]), 1e-6);
}

TEST(SceneImportance, BadOptionsAreInputErrors) {
  const Scene sc = testScene();
  for (auto tweak :
       {+[](ImportanceOptions& o) { o.resolution = -1; }, +[](ImportanceOptions& o) { o.maxResolution = 0; },
        +[](ImportanceOptions& o) { o.normalizePercentile = 0.0; }, +[](ImportanceOptions& o) { o.trimSamples = 0; }}) {
    ImportanceOptions o;
    tweak(o);
    EXPECT_THROW(computeImportance(sc, o), InputError);
  }
}

TEST(WeightedQuantile, MatchesSorting) {
  Rng rng(31);
  std::vector<std::vector<float>> v(5), w(5);
  std::vector<std::pair<float, float>> all;
  for (int g = 0; g < 5; ++g)
    for (int i = 0; i < 1000 + 300 * g; ++i) {
      v[g].push_back(static_cast<float>(std::exp(rng.uniform(-20.0, 3.0))));
      w[g].push_back(static_cast<float>(rng.uniform() < 0.1 ? 0.0 : rng.uniform(0.0, 2.0)));
      all.emplace_back(v[g].back(), w[g].back());
    }
  std::sort(all.begin(), all.end());
  double total = 0.0;
  for (auto& [x, y] : all) total += y;
  std::vector<std::span<const float>> vs(v.begin(), v.end()), ws(w.begin(), w.end());
  for (double q : {0.0, 0.1, 0.5, 0.9, 0.99, 1.0}) {
    double acc = 0.0;
    float want = 0.0f;
    for (auto& [x, y] : all) {
      if (y <= 0.0f) continue;
      acc += y;
      want = x;
      if (acc >= q * total * (1 - 1e-12)) break;
    }
    EXPECT_EQ(weightedQuantile(vs, ws, q), want) << q;
  }
}

}  // namespace
}  // namespace silimp
