// Trims of faces on periodic surfaces brought into the surface's domain: a
// face's loops may run across the surface's seam (a cylinder face over
// [-30°, 60°] on a surface whose parameters start at 0), or be given a few
// periods away. Paper §2.2 input (only the trimmed part of a face counts).
//
// Method: the loops are made continuous and moved by whole periods (which
// changes no point of the face), and when they still cross the seam the
// surface's domain is moved instead: one period of the same surface
// starting where the trim starts, made natively by knot insertion
// (refine.hpp) and so exact to rounding, with the same parameters (u, v)
// up to whole periods. The face stays one face with one trim, and the
// even-odd classification of Trim works unchanged because no loop crosses
// the domain's ends any more.
#pragma once

#include <vector>

#include "nurbs/surface.hpp"
#include "nurbs/trim.hpp"

namespace silimp::occt {

// Moves each curve of a loop by whole periods (in the surface's periodic
// directions) so that it starts where the previous one ends: files may
// give every edge's pcurve in the surface's own period, which breaks a
// loop that crosses the seam into pieces.
void joinAcrossSeams(std::vector<TrimCurve>& curves, const NurbsSurface& s);

// One period of the periodic surface `s` in direction u (`alongU`) or v,
// starting at `start` (any value): the same points at the same
// parameters modulo the period, still marked periodic.
NurbsSurface withPeriodStart(const NurbsSurface& s, bool alongU, double start);

enum class PeriodicFit {
  Inside,   // the loops lie in the domain (moved by whole periods where needed)
  Moved,    // the surface's domain was moved to hold them (polylines to recompute)
  TooWide,  // they span more than a period: left as they are
};

// Brings `loops` (curves and polylines; the first one outer) into the
// domain of `s`, replacing `s` when its domain has to move.
PeriodicFit fitToDomain(std::vector<TrimLoop>& loops, NurbsSurface& s);

}  // namespace silimp::occt
