// Importance on real third-party data (../shared/data): Theorem 1 summed
// over the Stanford bunny against the number of silhouette edges counted
// from random views, and the teapot's maps (finite, normalised, thread-
// count independent).
#include <gtest/gtest.h>

#include <cmath>

#include "core/parallel.hpp"
#include "importance/mesh_importance.hpp"
#include "importance/monte_carlo.hpp"
#include "importance/scene_importance.hpp"
#include "io/load.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

// A channel's texels, for comparisons that print what differs.
std::vector<float> channelValues(std::span<const float> channel) { return {channel.begin(), channel.end()}; }

TEST(SharedData, BunnyExpectedSilhouetteEdgesMatchRandomViews) {
  SILIMP_NEED_SHARED_DATA();
  const SceneObject obj = loadGeometry(test::sharedData("mesh/stanford-bunny.obj"));
  ASSERT_TRUE(obj.mesh);
  const TriMesh& m = *obj.mesh;
  const MeshImportance mi = meshImportance(m);
  // E[number of silhouette edges] = sum of alpha / pi over informative edges.
  double expected = 0.0;
  for (std::size_t e = 0; e < mi.edge.size(); ++e)
    if (mi.informative[e]) expected += mi.edge[e];
  const std::vector<Vec3>& fn = mi.faces->normals;
  const ViewDirections dirs = randomViewDirections(300, 77);
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const Vec3 v(dirs.x[k], dirs.y[k], dirs.z[k]);
    int count = 0;
    for (std::size_t e = 0; e < mi.edge.size(); ++e) {
      if (!mi.informative[e] || mi.topology->facesOf(static_cast<int>(e)).size() != 2) continue;
      const auto f = mi.topology->facesOf(static_cast<int>(e));
      count += (v.dot(fn[f[0]]) > 0.0) != (v.dot(fn[f[1]]) > 0.0);
    }
    sum += count;
    sum2 += double(count) * count;
  }
  const double K = static_cast<double>(dirs.size()), mean = sum / K;
  const double sd = std::sqrt(std::max(0.0, sum2 / K - mean * mean) / K);
  EXPECT_EQ(mi.topology->nonManifoldEdgeCount, 0);
  EXPECT_GT(mi.topology->boundaryEdgeCount, 0);  // the scan's holes
  EXPECT_LT(std::abs(mean - expected), 4.0 * sd + 1e-9) << "expected " << expected << ", counted " << mean;
}

TEST(SharedData, TeapotMapsAreFiniteNormalisedAndThreadIndependent) {
  SILIMP_NEED_SHARED_DATA();
  const Scene scene = loadScene(test::sharedData("bezier/newell_teaset/teapot"));
  ImportanceOptions o;
  o.allChannels = true;
  o.maxResolution = 128;
  SceneImportance one, two;
  {
    ThreadLimit limit(1);
    one = computeImportance(scene, o);
  }
  {
    ThreadLimit limit(2);
    two = computeImportance(scene, o);
  }
  ASSERT_EQ(one.objects.size(), scene.objects.size());
  std::size_t texels = 0;
  for (std::size_t ob = 0; ob < one.objects.size(); ++ob)
    for (std::size_t k = 0; k < one.objects[ob].faces.size(); ++k) {
      const FaceImportance &a = one.objects[ob].faces[k], &b = two.objects[ob].faces[k];
      EXPECT_EQ(channelValues(a.normalized), channelValues(b.normalized));
      EXPECT_EQ(channelValues(a.exact), channelValues(b.exact));
      for (std::size_t i = 0; i < a.value.size(); ++i) {
        ASSERT_TRUE(std::isfinite(a.paper[i]) && std::isfinite(a.exact[i]) && std::isfinite(a.intrinsic[i]));
        ASSERT_GE(a.normalized[i], 0.0f);
        ASSERT_LE(a.normalized[i], 1.0f);
        ASSERT_LE(a.exact[i], 1.0f);
      }
      texels += a.value.size();
    }
  EXPECT_GT(texels, 1000u);
  EXPECT_GT(one.surfaceNormalizer, 0.0);
  EXPECT_EQ(one.surfaceNormalizer, two.surfaceNormalizer);
}

}  // namespace
}  // namespace silimp
