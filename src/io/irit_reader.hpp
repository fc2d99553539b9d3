// Reading IRIT's text data format (.itd), written by Gershon Elber's modeller,
// the paper's own system: freeform input of paper §2.2.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/trimesh.hpp"
#include "nurbs/face.hpp"

namespace silimp {

struct IritModel {
  // One face per surface, in file order; Face::sourceIndex is the surface's
  // number among all the file's surfaces (skipped ones leave gaps).
  std::vector<Face> faces;
  std::shared_ptr<const TriMesh> mesh;  // every POLYGON of the file, welded (null: none)
  std::vector<std::string> warnings;    // one line per kind of object ignored, and why
  int surfaceCount = 0;                 // SURFACE objects in the file, read or skipped
};

// The grammar (docs/formats.md has the whole of it): the file is a sequence
// of [OBJECT attributes* NAME? item*] where an item is a nested OBJECT, a
// [SURFACE BSPLINE nu nv ou ov Pt [KV|KVP ...] [KV|KVP ...] points],
// [SURFACE BEZIER nu nv Pt points], a [TRIMSRF surface [TRIMCRV
// [TRIMCRVSEG curve]+]+], [POLYGON attributes* n vertex*], or an object
// that is not geometry (MATRIX, CURVE, POLYLINE, ...: ignored). Pt is E1..E3
// or P1..P3; a P point is [w w*x w*y w*z]. Points run with u fastest.
//
// Faces: rational or polynomial NurbsSurfaces with the file's parameters
// (Bézier on [0, 1]); a KVP direction wraps its first degree poles around
// (IRIT's periodic form) and is marked periodic when its knot spacing
// repeats; a KV direction whose first and last pole rows coincide and
// whose first derivatives agree across the seam is marked periodic too.
// Poles collapsed to a point are kept as they are. Names come from the
// innermost named OBJECT, colours from [RGB "r,g,b"] (0..255) on it or an
// enclosing one. Orientation as written: the outward normal is S_u x S_v.
//
// Throws InputError "<file>: line L: <problem>" on anything malformed:
// unbalanced brackets, a file that ends inside an object, counts that are
// absurd or larger than the rest of the file could hold (refused before any
// allocation), orders outside 2..16, knot vectors of the wrong length or
// decreasing, non-numeric or non-finite numbers, weights <= 0, objects
// nested deeper than 64, a file with no surface and no polygon.
IritModel readIrit(const std::string& path);
// The same on text in memory; `path` only names it in messages.
IritModel parseIrit(std::string_view text, const std::string& path);

// True when the first '[' of the head (after any free text and '#'
// comments, as IRIT's own files start) opens an OBJECT.
bool looksLikeIrit(const std::string& head);

}  // namespace silimp
