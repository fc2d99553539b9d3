// Calm drawings of scanned meshes (mesh/normal_filter.hpp): with the normals
// filtered, the importance isoclines of shared meshes go round small loops
// less often and wiggle less. Measured on the isoclines of the default view
// at 512 px from 3,000 seeds, as they are traced (before hidden-line
// removal), with the normals as they are and filtered at the default scale:
//  - loops: a level set of a field linear on each triangle crosses a
//    triangle once, so an isocline that meets a triangle again has gone
//    round (all such, and those closing within 10 px);
//  - the median length drawn, on screen: up to where a stroke first goes
//    round (a loop then retraces itself);
//  - turning: the summed angle between successive on-screen segments per
//    pixel of length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <unordered_map>

#include "io/load.hpp"
#include "render/render_scene.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

struct Calm {
  int strokes = 0;
  int loops = 0, smallLoops = 0;  // smallLoops: closing within 10 px
  double medianPx = 0.0;          // drawn length on screen
  double turning = 0.0;           // radians per pixel
};

constexpr int kSeeds = 3000;

Calm measure(const std::string& file, double smoothing) {
  Scene scene = loadScene(sharedData(file));
  scene.style.normalSmoothing = smoothing;
  scene.style.orthoclines = 0;  // the importance strokes alone
  // The same seeds both ways: counts that follow the tone are thinned by
  // the ink each drawing lays down, which the filter changes.
  scene.style.isoclines = kSeeds;
  const SceneRenderer renderer(std::move(scene));
  const RenderResult r = renderer.render(ViewRequest{renderer.prepared().scene().camera, 512, 0});
  Calm c;
  std::vector<double> drawn;
  double turned = 0.0, length = 0.0;
  for (const Stroke& s : r.strokes) {
    if (s.kind != StrokeKind::Isocline || s.points.size() < 2) continue;
    ++c.strokes;
    std::vector<Vec2> q;
    for (const StrokeVertex& v : s.points) {
      const ScreenPoint p = r.camera.project(v.p);
      q.emplace_back(p.x, p.y);
    }
    std::vector<double> arc{0.0};
    for (std::size_t i = 1; i < q.size(); ++i) {
      const Vec2 a = q[i] - q[i - 1];
      arc.push_back(arc.back() + a.norm());
      if (i + 1 < q.size()) {
        const Vec2 b = q[i + 1] - q[i];
        if (a.norm() > 0.0 && b.norm() > 0.0) turned += std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
      }
    }
    length += arc.back();
    double upTo = arc.back();
    std::unordered_map<int, std::size_t> first;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const int t = s.points[i].mesh.triangle;
      if (t < 0) continue;
      const auto [it, fresh] = first.emplace(t, i);
      // Vertices are edge crossings, each named by the triangle on one side,
      // so up to three neighbouring vertices (at the seed) name one triangle
      // without going round.
      if (!fresh && i - it->second > 2) {
        ++c.loops;
        if (arc[i] - arc[it->second] < 10.0) ++c.smallLoops;
        upTo = arc[i];
        break;
      }
    }
    drawn.push_back(upTo);
  }
  if (!drawn.empty()) {
    std::nth_element(drawn.begin(), drawn.begin() + drawn.size() / 2, drawn.end());
    c.medianPx = drawn[drawn.size() / 2];
  }
  c.turning = length > 0.0 ? turned / length : 0.0;
  return c;
}

struct Mesh {
  std::string file;
  double loopShare;  // filtered loops at most this share of the unfiltered ones
};

class CalmMeshes : public testing::TestWithParam<Mesh> {
 protected:
  void SetUp() override { SILIMP_NEED_SHARED_DATA(); }
};

TEST_P(CalmMeshes, IsoclinesGoRoundLessAndWiggleLess) {
  const Mesh& m = GetParam();
  const Calm raw = measure(m.file, 0.0), calm = measure(m.file, Style{}.normalSmoothing);
  std::printf(
      "%s (%d isoclines): loops %d -> %d, within 10 px %d -> %d, median %.1f -> %.1f px, "
      "turning %.3f -> %.3f rad/px\n",
      m.file.c_str(), calm.strokes, raw.loops, calm.loops, raw.smallLoops, calm.smallLoops, raw.medianPx, calm.medianPx,
      raw.turning, calm.turning);
  ASSERT_GT(raw.strokes, 1000);
  ASSERT_GT(calm.strokes, 1000);
  EXPECT_LE(calm.loops, m.loopShare * raw.loops);
  // Few to begin with on clean meshes: a handful may come or go.
  EXPECT_LE(calm.smallLoops, m.loopShare * raw.smallLoops + 5);
  EXPECT_LE(calm.turning, 0.9 * raw.turning);
  EXPECT_GE(calm.medianPx, 0.95 * raw.medianPx);
}

// The scans (bunny, armadillo) and the face, then the cow: a clean
// low-polygon model, which the filter must not make worse.
INSTANTIATE_TEST_SUITE_P(SharedMeshes, CalmMeshes,
                         testing::Values(Mesh{"mesh/stanford-bunny.obj", 0.4}, Mesh{"mesh/armadillo.obj", 0.4},
                                         Mesh{"mesh/face.obj", 0.8}, Mesh{"mesh/cow.obj", 1.0}),
                         [](const testing::TestParamInfo<Mesh>& i) {
                           return std::regex_replace(i.param.file, std::regex("[^A-Za-z0-9]"), "_");
                         });

}  // namespace
}  // namespace silimp::test
