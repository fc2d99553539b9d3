// Path optimisation of a pen plot, built in: simplify, remove ink drawn
// twice, merge paths whose ends meet, and order each pen's paths to shorten
// pen-up travel (vpype's linesimplify, deduplicate, linemerge and linesort,
// with what the renderer knows). Deterministic.
#pragma once

#include "plotter/path_order.hpp"
#include "plotter/pen_plot.hpp"

namespace silimp {

struct PlotOptimisation {
  double simplifyMm = 0.02;   // Douglas-Peucker tolerance
  double duplicateMm = 0.1;   // ink within this of ink drawn before is drawn twice
  double minCutMm = 0.0;      // such ink in a path's middle goes only when longer (a cut is a pen lift)
  double mergeMm = -1.0;      // ends this close join; < 0: each pen's own width (the gap hides in its ink)
  double minLengthMm = -1.0;  // shorter paths left after merging are dropped; < 0: the pen's width
  OrderOptions order;
};

struct OptimisationReport {
  double removedMm = 0;  // duplicate ink cut out
  int duplicateCuts = 0, merges = 0;
  int specks = 0;        // paths dropped as shorter than the minimum length
  double speckMm = 0;    // their length
};

// In that order: simplification and merging, duplicates (across pens, the
// wider pen kept), merging again and ordering from the page's top left
// corner, duplicates again in the order the pen draws, and specks (paths
// still shorter than the minimum length: a pen touching down draws a dot its
// own width anyway).
OptimisationReport optimisePlot(PenPlot& plot, const PlotOptimisation& options);

}  // namespace silimp
