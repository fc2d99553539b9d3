// The plot of more than 100,000 paths that bench_plot times (the dinner
// scene with 110,000 importance and 110,000 shading seeds at half the
// stroke length), checked in memory, before a file rounds it: the targets
// of docs/plotting.md against their definitions, and no stretch drawn over
// ink drawn before it by the brute-force reference.
#include <gtest/gtest.h>

#include "duplicate_reference.hpp"
#include "io/load.hpp"
#include "plotter/optimise.hpp"
#include "plotter/page.hpp"
#include "plotter/pen_passes.hpp"
#include "plotter/pens.hpp"
#include "render/render_scene.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

struct Totals {
  std::size_t paths = 0;
  double upMm = 0;
};

Totals totals(const PenPlot& plot) {
  Totals t;
  for (const PenLayer& l : plot.layers) {
    t.paths += l.paths.size();
    t.upMm += penUpTravel(l.paths, Vec2::Zero());
  }
  return t;
}

TEST(PlotDense, HundredThousandPathsMeetTheTargets) {
  Scene scene = loadScene(sourcePath("scenes/dinner/dinner.json"));
  scene.style.isoclines = 110000;
  scene.style.orthoclines = 110000;
  scene.style.strokeLength *= 0.5;
  const StrokeStyle style = strokeStyleFor(scene.style);
  const SceneRenderer renderer(std::move(scene));
  const RenderResult r = renderer.render();
  const PageFit fit = fitPage(parsePage("a4"), r.camera.width(), r.camera.height());
  PenPlot plot = penPasses(r.pieces, r.strokes, style, defaultPens(), fit, 0.2);
  const Totals before = totals(plot);
  ASSERT_GE(before.paths, 100000u);
  optimisePlot(plot, PlotOptimisation{});
  const Totals after = totals(plot);
  EXPECT_LT(after.paths * 2, before.paths) << "at least 2x fewer pen lifts";
  EXPECT_LT(after.upMm * 5, before.upMm) << "pen-up travel at least 5x shorter";
  EXPECT_LE(longestDuplicate(plot.layers, 0.1, 0.005), 0.1) << "mm drawn over ink drawn before";
}

}  // namespace
}  // namespace silimp::test
