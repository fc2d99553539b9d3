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
// Orientation: the files do not share one convention. In the shared data
// S_u x S_v points inward on all 32 teapot patches and outward on the
// teacup's and teaspoon's; a direction-from-the-centre test would misjudge
// the cup's inner wall and the inside of the handle. So the reader decides
// per connected group of patches (patches that share a whole side, i.e. its
// 4 control points): it makes the group consistent (neighbours run a shared
// side in opposite directions), then turns it so that its signed volume
// (1/3) Integral (S - c).(S_u x S_v) du dv about the group's centre c is
// positive (for a closed group, the enclosed volume; for an open tube such as
// the spout, r times its area). Face::reversed is set where the outward
// normal is -S_u x S_v: on all 32 teapot patches, on none of the others.
//
// Throws InputError "<file>: line L: <problem>" for a wrong count, a missing
// or extra number, a non-numeric or non-finite value, an index out of range,
// or trailing data.
std::vector<Face> readTeapot(const std::string& path);

}  // namespace silimp
