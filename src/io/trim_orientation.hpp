// Turning a trimming loop read from a file the way Trim expects it: outer
// loops counter-clockwise in (u, v), holes clockwise. Plumbing.
#pragma once

#include <algorithm>

#include "nurbs/trim.hpp"

namespace silimp {

// Reverses the loop (polyline, curve order and each curve) unless it already
// runs counter-clockwise when `counterClockwise`, clockwise otherwise.
inline void orientLoop(TrimLoop& loop, bool counterClockwise) {
  if ((signedArea(loop.polyline) > 0.0) == counterClockwise) return;
  std::reverse(loop.polyline.begin(), loop.polyline.end());
  std::reverse(loop.curves.begin(), loop.curves.end());
  for (auto& c : loop.curves) c.curve = c.curve.reversed();
}

}  // namespace silimp
