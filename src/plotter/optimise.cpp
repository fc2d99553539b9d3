#include "plotter/optimise.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "plotter/duplicates.hpp"
#include "plotter/path_merge.hpp"

namespace silimp {
namespace {

struct LayerReport {
  int merges = 0, specks = 0;
  double speckMm = 0;
};

}  // namespace

OptimisationReport optimisePlot(PenPlot& plot, const PlotOptimisation& options) {
  OptimisationReport report;
  std::vector<LayerReport> layers(plot.layers.size());
  auto perLayer = [&](const std::function<void(PenLayer&, LayerReport&)>& step) {
    parallelFor(plot.layers.size(), 1, [&](std::size_t a, std::size_t b) {
      for (std::size_t i = a; i < b; ++i) step(plot.layers[i], layers[i]);
    });
  };
  auto merge = [&](PenLayer& layer, LayerReport& r) {
    r.merges += mergePaths(layer.paths, options.mergeMm < 0.0 ? layer.pen.widthMm : options.mergeMm);
  };
  auto removeTwice = [&] {
    if (!(options.duplicateMm > 0.0)) return;
    const DuplicateRemoval d = removeDuplicates(plot.layers, options.duplicateMm, options.minCutMm);
    report.removedMm += d.removedMm;
    report.duplicateCuts += d.cuts;
  };

  perLayer([&](PenLayer& layer, LayerReport& r) {
    for (PlotPath& p : layer.paths) p = simplifyPolyline<2>(p, options.simplifyMm);
    merge(layer, r);
  });
  removeTwice();
  // Cuts leave pieces that a wide merge tolerance joins again, and the order
  // reverses paths and changes which of two copies comes first. Removing
  // duplicates once more, in the order the pen draws, cuts the joins that
  // draw a cut stretch again and what the new order draws twice, and leaves
  // the file with no stretch drawn over ink drawn before it.
  perLayer([&](PenLayer& layer, LayerReport& r) {
    if (options.duplicateMm > 0.0) merge(layer, r);
    orderPaths(layer.paths, Vec2::Zero(), options.order);
  });
  removeTwice();
  perLayer([&](PenLayer& layer, LayerReport& r) {
    // Specks: what is left alone after merging and shorter than the limit.
    const double shortest = options.minLengthMm < 0.0 ? layer.pen.widthMm : options.minLengthMm;
    std::erase_if(layer.paths, [&](const PlotPath& p) {
      const double len = pathLength(p);
      if (len >= shortest) return false;
      ++r.specks;
      r.speckMm += len;
      return true;
    });
  });
  for (const LayerReport& l : layers) {
    report.merges += l.merges;
    report.specks += l.specks;
    report.speckMm += l.speckMm;
  }
  return report;
}

}  // namespace silimp
