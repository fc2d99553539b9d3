// Knot insertion and Bézier extraction (Boehm; Piegl & Tiller A5.1, A5.4):
// the surface is unchanged, which the importance tests use to check that the
// intrinsic density does not depend on the parametrisation (docs/importance.md).
#pragma once

#include <vector>

#include "nurbs/curve.hpp"
#include "nurbs/surface.hpp"

namespace silimp {

// Inserts knot t `times` times (up to the degree minus its multiplicity).
template <int D>
NurbsCurve<D> insertKnot(const NurbsCurve<D>& c, double t, int times = 1);
NurbsSurface insertKnotU(const NurbsSurface& s, double u, int times = 1);
NurbsSurface insertKnotV(const NurbsSurface& s, double v, int times = 1);

// Inserts every knot of `ts` (sorted) once more (refinement, A5.4).
template <int D>
NurbsCurve<D> refine(const NurbsCurve<D>& c, const std::vector<double>& ts);
NurbsSurface refineU(const NurbsSurface& s, const std::vector<double>& us);
NurbsSurface refineV(const NurbsSurface& s, const std::vector<double>& vs);

// The same geometry over the same domain with clamped ends (the end knots
// raised to multiplicity degree + 1 and the poles outside the domain
// dropped); clamped input is returned as is.
template <int D>
NurbsCurve<D> clampEnds(const NurbsCurve<D>& c);
NurbsSurface clampEnds(const NurbsSurface& s);

// Raises the degree by `times` >= 0 (Piegl & Tiller A5.9; unclamped curves
// are clamped first). Interior knot multiplicities grow by `times` too, so
// the continuity is kept.
template <int D>
NurbsCurve<D> elevateDegree(const NurbsCurve<D>& c, int times);

// The Bézier patches of a surface, row-major over its non-empty spans
// (v fastest). spanU, spanV count the non-empty spans from 0.
struct BezierPatch {
  NurbsSurface patch;  // clamped, one span each way, its own part of the domain
  int spanU = 0, spanV = 0;
};
std::vector<BezierPatch> bezierPatches(const NurbsSurface& s);
template <int D>
std::vector<NurbsCurve<D>> bezierSegments(const NurbsCurve<D>& c);

}  // namespace silimp
