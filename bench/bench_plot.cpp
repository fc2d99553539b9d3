// Plot-ready output (docs/plotting.md): the path optimisation of the dinner
// scene's plot on A4 and of a plot of 100,000+ paths (the same scene with
// dense importance and shading strokes), whole and step by step, beside the
// pen passes they start from, in the same run. Targets: pen-up travel at
// least 5x shorter than the drawing order, at least 2x fewer pen lifts, no
// duplicate ink left, 100,000 paths optimised in at most 1 s on 2 threads.
//
//   bench_plot [--scene=FILE] [benchmark flags]
//
//   Plot/Passes/...     strokes to pen passes on the page
//   Plot/Optimise/...   simplify, duplicates, merge and order (1, 2 threads;
//                       cut8: --cut-length 8, duplicates in a path's middle
//                       kept up to 8 mm, for fewer lifts)
//   Plot/Step/...       each step alone on the 100,000-stroke plot
// Counters: paths and pen-up travel before and after, their ratios, and the
// duplicate ink a second removal still finds (mm).
#include <memory>

#include "bench_support.hpp"
#include "core/parallel.hpp"
#include "plotter/duplicates.hpp"
#include "plotter/optimise.hpp"
#include "plotter/path_merge.hpp"
#include "plotter/pen_passes.hpp"
#include "render/render_scene.hpp"

namespace silimp {
namespace {

std::string g_scenePath;

struct PlotFixture {
  RenderResult render;
  StrokeStyle style;
  PageFit fit;
  PenPlot plot;  // unoptimised
};

// Dense: importance and shading strokes enough for 100,000 paths and more
// (about 129,000 pen passes).
PlotFixture makeFixture(bool dense) {
  const std::string path = g_scenePath.empty() ? bench::sceneFile("dinner") : g_scenePath;
  if (path.empty()) throw std::runtime_error("bench_plot: scenes/dinner/dinner.json not found (use --scene=FILE)");
  Scene scene = loadScene(path);
  if (dense) {
    scene.style.isoclines = 110000;
    scene.style.orthoclines = 110000;
    scene.style.strokeLength *= 0.5;
  }
  PlotFixture f;
  f.style = strokeStyleFor(scene.style);
  const SceneRenderer renderer(std::move(scene));
  f.render = renderer.render();
  f.fit = fitPage(parsePage("a4"), f.render.camera.width(), f.render.camera.height());
  f.plot = penPasses(f.render.pieces, f.render.strokes, f.style, defaultPens(), f.fit, 0.2);
  return f;
}

const PlotFixture& fixture(bool dense) {
  static std::unique_ptr<PlotFixture> f[2];
  if (!f[dense]) f[dense] = std::make_unique<PlotFixture>(makeFixture(dense));
  return *f[dense];
}

struct Totals {
  double paths = 0, upMm = 0, downMm = 0;
};
Totals totals(const PenPlot& p) {
  Totals t;
  for (const PenLayer& l : p.layers) {
    t.paths += static_cast<double>(l.paths.size());
    t.upMm += penUpTravel(l.paths, Vec2::Zero());
    for (const PlotPath& q : l.paths) t.downMm += pathLength(q);
  }
  return t;
}

void BM_Passes(benchmark::State& state) {
  const PlotFixture& f = fixture(state.range(0));
  ThreadLimit threads(1);
  for (auto _ : state) {
    PenPlot p = penPasses(f.render.pieces, f.render.strokes, f.style, defaultPens(), f.fit, 0.2);
    benchmark::DoNotOptimize(p.layers.data());
  }
  state.counters["paths"] = totals(f.plot).paths;
}

void BM_Optimise(benchmark::State& state) {
  const PlotFixture& f = fixture(state.range(0));
  ThreadLimit threads(static_cast<int>(state.range(1)));
  PenPlot out;
  for (auto _ : state) {
    state.PauseTiming();
    out = f.plot;
    state.ResumeTiming();
    PlotOptimisation opt;
    if (state.range(2)) opt.minCutMm = 8.0;  // the faster plot, some ink drawn twice
    optimisePlot(out, opt);
    benchmark::DoNotOptimize(out.layers.data());
  }
  const Totals a = totals(f.plot), b = totals(out);
  state.counters["paths_before"] = a.paths;
  state.counters["paths_after"] = b.paths;
  state.counters["lifts_ratio"] = a.paths / b.paths;
  state.counters["up_before_mm"] = a.upMm;
  state.counters["up_after_mm"] = b.upMm;
  state.counters["travel_ratio"] = a.upMm / b.upMm;
  state.counters["down_before_mm"] = a.downMm;
  state.counters["down_after_mm"] = b.downMm;
  state.counters["dup_left_mm"] = removeDuplicates(out.layers, 0.1).removedMm;
}

// One step alone, from the unoptimised plot simplified as optimisePlot does.
void BM_Step(benchmark::State& state) {
  const PlotFixture& f = fixture(true);
  ThreadLimit threads(1);
  PenPlot simplified = f.plot;
  for (PenLayer& l : simplified.layers)
    for (PlotPath& p : l.paths) p = simplifyPolyline<2>(p, 0.02);
  const int step = static_cast<int>(state.range(0));
  PenPlot out;
  for (auto _ : state) {
    state.PauseTiming();
    out = step == 0 ? f.plot : simplified;
    state.ResumeTiming();
    if (step == 0) {
      for (PenLayer& l : out.layers)
        for (PlotPath& p : l.paths) p = simplifyPolyline<2>(p, 0.02);
    } else if (step == 1) {
      removeDuplicates(out.layers, 0.1);
    } else if (step == 2) {
      for (PenLayer& l : out.layers) mergePaths(l.paths, 0.1);
    } else {
      for (PenLayer& l : out.layers) orderPaths(l.paths, Vec2::Zero());
    }
    benchmark::DoNotOptimize(out.layers.data());
  }
  state.counters["paths"] = totals(out).paths;
}

BENCHMARK(BM_Passes)
    ->Name("Plot/Passes")
    ->ArgName("dense")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Optimise)
    ->Name("Plot/Optimise")
    ->ArgNames({"dense", "threads", "cut8"})
    ->Args({0, 1, 0})
    ->Args({0, 2, 0})
    ->Args({0, 2, 1})
    ->Args({1, 1, 0})
    ->Args({1, 2, 0})
    ->Args({1, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Step)
    ->Name("Plot/Step")
    ->ArgName("simplify0_duplicates1_merge2_order3")
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace silimp

int main(int argc, char** argv) {
  return silimp::bench::benchmarkMain(argc, argv, silimp::bench::sceneOption(silimp::g_scenePath));
}
