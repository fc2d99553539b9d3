// Chains undirected segments between numbered points into polylines: the one
// step that silhouettes (marching squares, mesh zero crossings), boundaries
// and creases share before they become strokes. Plumbing for paper §3.
#pragma once

#include <span>
#include <utility>
#include <vector>

namespace silimp {

// A chain of point numbers; a closed loop repeats its first point at the end.
using Chain = std::vector<int>;

// Joins segments (a, b) over points 0..pointCount-1 into maximal chains.
// Chains end at points not used by exactly two segments (free ends and
// junctions), so a junction of three or more segments starts a chain per
// branch. Deterministic: open chains start at their lowest-numbered end in
// increasing order, then loops start at their lowest point, walked towards
// its lower-numbered neighbour. Repeated segments are kept once.
std::vector<Chain> chainSegments(int pointCount, std::span<const std::pair<int, int>> segments);

}  // namespace silimp
