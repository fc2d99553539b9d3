// Reading Newell's Bézier teaset format (teapot, teacup, teaspoon) into
// bicubic Bézier faces: the freeform test models of paper §2.2 and Fig. 12.
#pragma once

#include <string>
#include <vector>

#include "nurbs/face.hpp"

namespace silimp {

// The format (../shared/data/bezier/newell_teaset/README): a patch count N;
// N lines of 16 comma-separated 1-based vertex indices (a 4 x 4 control net,
// row by row); a vertex count M; M lines "x,y,z". Blank lines are ignored.
//
// Patch k becomes a polynomial bicubic NurbsSurface on [0,1]^2 with
// pole(i, j) = vertex[index[4 i + j]] (i along u, j along v), in a Face named
// "patch k+1" (1-based, as in the file) with sourceIndex k.
//
// Orientation: the file's patches do not all share one orientation (see
// orientPatches in the source). Neighbouring patches share boundary control
// points, so the reader makes each connected group of patches consistent
// across shared edges (adjacent patches run a shared edge in opposite
// directions), then turns each group so that its signed volume
// (1/3) Integral S . (S_u x S_v) du dv, taken about the group's centre, is
// positive; Face::reversed is set where the outward normal is -S_u x S_v.
//
// Throws InputError "<file>: line L: <problem>" for a wrong count, a missing
// or extra number, a non-numeric or non-finite value, an index out of range,
// or trailing data.
std::vector<Face> readTeapot(const std::string& path);

}  // namespace silimp
