// Ink drawn twice removed: the same line drawn by two faces, or by two kinds
// on two pens (a boundary under a silhouette), or twice by one path.
#pragma once

#include <vector>

#include "plotter/pen_plot.hpp"

namespace silimp {

struct DuplicateRemoval {
  double removedMm = 0.0;  // pen-down length cut out
  int cuts = 0;            // stretches removed
};

// Cuts out every stretch of a path longer than `tolerance` whose points all
// lie within `tolerance` of ink kept before it that runs the same way
// (within 30 degrees, either direction: lines that cross are not drawn
// twice, though they share a pen's width of ink), gaps in that cover
// shorter than a twentieth of the tolerance aside. Layers go by decreasing pen
// width (then in their order), paths in order: ink covers a later stretch of
// its own layer, or of a layer whose pen is no wider. Pieces shorter than
// `tolerance` left over are dropped. A stretch in the middle of a path is
// cut only when longer than `minCut` too (a cut there costs a pen lift; one
// at either end does not). Deterministic.
DuplicateRemoval removeDuplicates(std::vector<PenLayer>& layers, double tolerance, double minCut = 0.0);

}  // namespace silimp
