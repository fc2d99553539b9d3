// How well two line drawings agree on the picture: the share of a
// reference's length that a candidate draws within a distance (recall) and
// the share of the candidate's length near the reference (precision). The
// measure by which silimp's outlines (paper §4) are checked against another
// renderer's hidden-line removal.
#pragma once

#include <span>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

using Polyline2 = std::vector<Vec2>;

struct LineAgreement {
  double recall = 0.0, precision = 0.0;          // in [0, 1] (1 when there is nothing to find)
  double referenceLength = 0.0, candidateLength = 0.0;  // picture length of each
};

// Lengths are measured along the polylines (in their units, output pixels),
// sampled at a quarter of the tolerance. `optional` reference lines (smooth
// joins a drawing may leave out) count neither for nor against recall, and
// candidate length near them is precise.
LineAgreement lineAgreement(std::span<const Polyline2> reference, std::span<const Polyline2> optional,
                            std::span<const Polyline2> candidate, double tolerance);

}  // namespace silimp
