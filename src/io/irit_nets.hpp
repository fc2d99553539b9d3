// IRIT's control nets (curves and surfaces as an .itd file states them)
// turned into the native NURBS types. Plumbing for io/irit_reader.
#pragma once

#include <cstddef>
#include <vector>

#include "core/vec.hpp"
#include "nurbs/curve.hpp"
#include "nurbs/surface.hpp"

namespace silimp {

// E<n>: n Cartesian coordinates; P<n>: a weight, then n coordinates times it.
struct IritPointType {
  bool rational = false;
  int dims = 0;
  int numbers() const { return dims + (rational ? 1 : 0); }
};

// A curve (direction 0 only) or surface (directions 0 = u and 1 = v).
struct IritNet {
  int line = 0;           // where it starts in the file
  int count[2] = {1, 1};  // points per direction
  int order[2] = {2, 2};
  bool periodic[2] = {false, false};  // KVP: the first order - 1 points come round again
  std::vector<double> knots[2];       // as written (KV or KVP); empty for Bézier
  IritPointType type;
  std::vector<double> numbers;  // type.numbers() per point, u fastest

  int poles(int d) const { return count[d] + (periodic[d] ? order[d] - 1 : 0); }
  int degree(int d) const { return order[d] - 1; }
  // The file's point k as (w x, w y, w z, w), absent coordinates 0.
  Vec4 homogeneous(std::size_t k) const;
  // Knots as written, or Bézier's clamped [0, 1].
  std::vector<double> flatKnots(int d) const;
};

// The surface with pole (i, j) = the file's point j nu + i (wrapped in a
// periodic direction). A KVP direction is marked periodic when its knot
// spacing repeats; a KV direction when its first and last pole rows
// coincide and the first derivatives across that seam agree to 1e-5 of
// their size (IRIT writes 6 digits: a full turn's tangents differ by ~1e-6).
// Throws InputError (no file, no line) on what NurbsSurface refuses.
NurbsSurface buildSurface(const IritNet& net);
// A trimming curve in (u, v): the first two coordinates (a third dropped).
NurbsCurve2 buildCurve(const IritNet& net);

}  // namespace silimp
