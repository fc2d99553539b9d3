// Strokes of one kind whose ends meet (silhouettes that run on from face to
// face, or from piece to piece of one face) joined into lines: the same `line` and arc
// spans along it (paper §1: a silhouette is one curve on the surface,
// whatever the patches). Plumbing for the stroke stage.
#pragma once

#include <vector>

#include "strokes/stroke.hpp"

namespace silimp {

// Strokes whose end points lie within `tolerance` of each other join where
// exactly two ends meet (three or more: a junction, where lines end). Joined
// strokes are turned so that each line runs one way, numbered from
// `firstLine` in the order of their first strokes, and get arc spans by 3-D
// length; strokes already on a line, closed ones and lone ones are left as
// they are. Returns the number of lines made.
int joinLines(std::vector<Stroke>& strokes, double tolerance, int firstLine);

}  // namespace silimp
