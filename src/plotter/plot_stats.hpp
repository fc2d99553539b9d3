// What a plot costs: paths (pen lifts), pen-down and pen-up length per pen,
// and an estimated plotting time at given speeds (--plot-stats).
#pragma once

#include <string>
#include <vector>

#include "plotter/optimise.hpp"
#include "plotter/pen_plot.hpp"

namespace silimp {

struct PlotSpeeds {
  double downMmPerS = 40.0;  // drawing
  double upMmPerS = 120.0;   // travelling with the pen up
  double liftSeconds = 0.2;  // one pen lift and lowering
};

struct LayerStats {
  int pen = 0;
  double penMm = 0;
  std::size_t paths = 0;  // pen lifts
  double downMm = 0, upMm = 0, seconds = 0;
};

struct PlotStats {
  std::vector<LayerStats> layers;
  LayerStats total;  // pen 0
};

// Pen-up travel starts and ends at the page's top left corner, per pen.
PlotStats plotStats(const PenPlot& plot, const PlotSpeeds& speeds);

// A table of both, per pen and in total, and what the optimisation removed
// and joined, for the terminal.
std::string formatPlotStats(const PlotStats& before, const PlotStats& after, const OptimisationReport& report);
// The same as JSON: {"speeds": …, "before": {"layers": […], "total": …},
// "after": …, "optimisation": {"duplicate_mm", "duplicate_cuts", "merges",
// "specks", "speck_mm"}}.
std::string plotStatsJson(const PlotStats& before, const PlotStats& after, const PlotSpeeds& speeds,
                          const OptimisationReport& report);

}  // namespace silimp
