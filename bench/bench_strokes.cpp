// Stroke generation speed (paper §3, Algorithm 1 on a NURBS scene like Fig. 12's
// forty-surface dinner): 10,000 importance isoclines and 10,000 shading
// orthoclines, each 5% of the scene's diagonal, and the silhouettes of a view;
// the cost of strokes running on across smooth seams (the same orthoclines
// with every join a crease, so that they stop there) and of finding which
// faces meet along which edges (welding, in the prepared scene).
//
//   bench_strokes [--scene=FILE|synthetic] [--keep-freed-memory] [benchmark flags]
//
// FILE defaults to scenes/dinner/dinner.json (next to the build folder, or in
// the working folder) when it exists, else a synthetic
// forty-surface scene built from nurbs constructors. Each benchmark runs on 1
// and on 2 threads (the 1-thread run is the same-run baseline).
#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>
#include <string>

#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "importance/scene_importance.hpp"
#include "io/load.hpp"
#include "nurbs/face_adjacency.hpp"
#include "nurbs/construct.hpp"
#include "render/camera.hpp"
#include "strokes/generate.hpp"
#include "bench_support.hpp"

namespace silimp {
namespace {

std::string g_scenePath;

Face faceOf(NurbsSurface s, std::string name) {
  Face f;
  f.surface = std::make_shared<NurbsSurface>(std::move(s));
  f.name = std::move(name);
  return f;
}

// A wavy bicubic rational patch of `size` at `at`.
NurbsSurface wavyPatch(Rng& rng, const Vec3& at, double size) {
  const int n = 6;
  std::vector<double> knots{0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
  std::vector<Vec3> poles;
  std::vector<double> weights;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      poles.push_back(at + size * Vec3(double(i) / (n - 1), double(j) / (n - 1), 0.25 * rng.uniform(-1, 1)));
      weights.push_back(rng.uniform(0.6, 1.6));
    }
  return NurbsSurface(3, 3, knots, knots, n, n, poles, weights);
}

// Forty faces on a 1000-unit table: balls, rings, cans, cones, goblets of
// revolution, a cloth of wavy patches (some with round holes).
Scene syntheticScene() {
  Scene s;
  Rng rng(2024, 0);
  SceneObject obj;
  obj.name = "synthetic";
  auto spot = [&] { return Vec3(rng.uniform(-400, 400), rng.uniform(-400, 400), 0.0); };
  for (int k = 0; k < 6; ++k) obj.faces.push_back(faceOf(sphere(spot() + Vec3(0, 0, 60), rng.uniform(30, 80)), "ball"));
  for (int k = 0; k < 6; ++k) obj.faces.push_back(faceOf(torus(spot() + Vec3(0, 0, 20), rng.uniform(40, 70), rng.uniform(8, 18)), "ring"));
  for (int k = 0; k < 6; ++k) obj.faces.push_back(faceOf(cylinder(spot(), rng.uniform(20, 50), 0, rng.uniform(60, 160)), "can"));
  for (int k = 0; k < 4; ++k) obj.faces.push_back(faceOf(cone(spot(), rng.uniform(30, 60), rng.uniform(5, 20), 0, rng.uniform(60, 140)), "cone"));
  for (int k = 0; k < 8; ++k) {
    // A goblet profile: cubic B-spline from the foot up to the rim.
    const double r = rng.uniform(25, 45), h = rng.uniform(120, 220);
    const std::vector<NurbsCurve3::Point> pts{{0.9 * r, 0, 0},       {0.9 * r, 0, 0.05 * h}, {0.1 * r, 0, 0.1 * h},
                                              {0.1 * r, 0, 0.45 * h}, {0.9 * r, 0, 0.6 * h},  {1.1 * r, 0, 0.85 * h},
                                              {r, 0, h}};
    const NurbsCurve3 profile(3, {0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1}, pts);
    obj.faces.push_back(faceOf(revolve(profile, spot(), Vec3::UnitZ()), "goblet"));
  }
  for (int k = 0; k < 10; ++k) {
    Face f = faceOf(wavyPatch(rng, Vec3(-500 + 200 * (k % 5), -500 + 500 * (k / 5), -20), 200.0), "cloth");
    if (k % 3 == 0) {
      std::vector<TrimLoop> loops(2);
      loops[0].curves = {{lineSegment2(Vec2(0, 0), Vec2(1, 0))}, {lineSegment2(Vec2(1, 0), Vec2(1, 1))},
                         {lineSegment2(Vec2(1, 1), Vec2(0, 1))}, {lineSegment2(Vec2(0, 1), Vec2(0, 0))}};
      loops[1].curves = {{circularArc2(Vec2(0.5, 0.5), 0.25, 0, 2 * M_PI).reversed()}};
      for (TrimLoop& l : loops) l.polyline = loopPolyline(l.curves, *f.surface, 0.01);
      f.trim = std::make_shared<Trim>(loops, 0.01);
    }
    obj.faces.push_back(std::move(f));
  }
  s.objects.push_back(std::move(obj));
  s.lights = {Light{Vec3(-0.3, -0.5, 0.8).normalized(), 1.0}};
  return s;
}

struct Fixture {
  Scene scene;
  SceneImportance importance;
  std::vector<ViewSpec> views;
  std::string name;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    std::string path = g_scenePath;
    if (path == "synthetic") path.clear();
    else if (path.empty()) path = bench::sceneFile("dinner");
    if (!path.empty()) {
      x.scene = loadScene(path);
      x.name = path;
    } else {
      x.scene = syntheticScene();
      x.name = "synthetic forty-surface scene";
    }
    x.importance = computeImportance(x.scene);
    // The scene's own camera, then orthographic views from above.
    const Box3 b = x.scene.bounds();
    std::vector<Vec3> corners;
    for (int k = 0; k < 8; ++k)
      corners.emplace_back(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(), k & 4 ? b.hi.z() : b.lo.z());
    x.views.push_back(Camera::frame(x.scene.camera, corners, x.scene.width, x.scene.height).view());
    Rng rng(7, 0);
    for (int k = 1; k < 8; ++k) {
      ViewSpec v;
      Vec3 d = rng.direction();
      d.z() = -std::abs(d.z()) - 0.3;  // looking down at the table
      v.direction = d.normalized();
      x.views.push_back(v);
    }
    std::cerr << "scene: " << x.name << ", " << x.scene.faceCount() << " faces, diagonal "
              << x.scene.bounds().diagonal() << "\n";
    return x;
  }();
  return f;
}

Scene seededOnly(int isoclines, int orthoclines) {
  Scene s = fixture().scene;
  s.style.isoclines = isoclines;
  s.style.orthoclines = orthoclines;
  s.style.curvatureLines = s.style.isoparametric = 0;
  s.style.strokeLength = 0.05;
  s.style.lengthAbsolute = false;
  s.style.separation = 0.0;
  s.style.threshold = 0.0;
  s.style.silhouettes = s.style.boundaries = s.style.creases = false;
  return s;
}

void run(benchmark::State& state, const Scene& scene, bool cycleViews) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const PreparedScene prepared(scene, f.importance);
  std::size_t strokes = 0, vertices = 0, k = 0;
  for (auto _ : state) {
    const auto out = generateStrokes(prepared, f.views[cycleViews ? k++ % f.views.size() : 0]);
    strokes = out.size();
    vertices = 0;
    for (const Stroke& s : out) vertices += s.points.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["strokes"] = double(strokes);
  state.counters["vertices"] = double(vertices);
}

void BM_IsoclinesAndOrthoclines(benchmark::State& state) { run(state, seededOnly(10000, 10000), false); }
void BM_Isoclines(benchmark::State& state) { run(state, seededOnly(10000, 0), false); }
void BM_Orthoclines(benchmark::State& state) { run(state, seededOnly(0, 10000), false); }
void BM_Silhouettes(benchmark::State& state) {
  Scene s = seededOnly(0, 0);
  s.style.silhouettes = true;
  run(state, s, true);
}
// Feature lines (docs/feature-lines.md): suggestive contours per view (the
// views cycle, like BM_Silhouettes, their baseline), and ridges and valleys,
// which are made once per prepared scene.
void BM_SuggestiveContours(benchmark::State& state) {
  Scene s = seededOnly(0, 0);
  s.style.suggestive = true;
  run(state, s, true);
}
void BM_RidgesAndValleys(benchmark::State& state) {
  Scene s = seededOnly(0, 0);
  s.style.ridges = s.style.valleys = true;
  run(state, s, false);
}
void BM_BoundariesAndCreases(benchmark::State& state) {
  Scene s = seededOnly(0, 0);
  s.style.boundaries = s.style.creases = true;
  run(state, s, false);
}

// The baseline of BM_Orthoclines: the same seeds, every join a crease.
void BM_OrthoclinesStopAtSeams(benchmark::State& state) {
  Scene s = seededOnly(0, 10000);
  s.style.creaseAngleDegrees = 1e-9;
  run(state, s, false);
}
// Welding: the faces' edges and what is across each piece, per object, at
// the prepared scene's line tolerance (part of Render/Prepare).
void BM_Welding(benchmark::State& state) {
  const Fixture& f = fixture();
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const PreparedScene prepared(seededOnly(0, 0), f.importance);
  std::size_t pieces = 0;
  for (auto _ : state) {
    pieces = 0;
    for (const SceneObject& o : prepared.scene().objects)
      for (const FaceEdge& e : faceEdges(o.faces, prepared.lineTolerance())) pieces += e.across.size();
    benchmark::DoNotOptimize(pieces);
  }
  state.counters["pieces"] = double(pieces);
}

BENCHMARK(BM_IsoclinesAndOrthoclines)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Isoclines)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Orthoclines)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Silhouettes)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SuggestiveContours)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RidgesAndValleys)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BoundariesAndCreases)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OrthoclinesStopAtSeams)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Welding)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace silimp

int main(int argc, char** argv) {
  return silimp::bench::benchmarkMain(argc, argv, silimp::bench::sceneOption(silimp::g_scenePath));
}
