// The one question every smooth surface answers — "differential data at (u,v)" —
// so that importance (paper §2.2), seeding, tracing and silhouettes are written
// once for NURBS faces and subdivision limit patches alike.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/vec.hpp"
#include "nurbs/differential.hpp"
#include "nurbs/domain.hpp"
#include "nurbs/patch_bounds.hpp"

namespace silimp {

class ParametricSurface {
 public:
  virtual ~ParametricSurface() = default;

  virtual Domain domain() const = 0;
  // Closed with continuity across u = u0 ~ u1 (resp. v): tracers wrap there.
  virtual bool periodicU() const { return false; }
  virtual bool periodicV() const { return false; }

  // Position and derivatives up to `order` (1 or 2; second derivatives are
  // zero when order is 1).
  virtual SurfaceDerivs derivs(double u, double v, int order = 2) const = 0;
  virtual Vec3 point(double u, double v) const { return derivs(u, v, 1).p; }
  // Derivatives up to third order. The default differentiates the second
  // derivatives numerically (central differences, one-sided at the domain's
  // ends), for surfaces whose evaluator stops at second order; NURBS are exact.
  virtual SurfaceJet3 jet3(double u, double v) const;

  // out[b * us.size() + a] = derivs(us[a], vs[b], order). Implementations
  // reuse basis rows across the grid; the default calls derivs().
  virtual void derivsGrid(std::span<const double> us, std::span<const double> vs,
                          std::span<SurfaceDerivs> out, int order = 2) const;

  // A box containing the whole surface (control-hull bounds for NURBS).
  virtual Box3 bounds() const = 0;

  // Parameter values strictly inside the domain where derivatives may jump
  // (NURBS knots, joints of subdivision patches), increasing, no repeats:
  // tessellation and silhouette grids put lines there.
  virtual std::vector<double> breaksU() const { return {}; }
  virtual std::vector<double> breaksV() const { return {}; }
  // The breaks where the surface may kink: only C0 there, so the tangent
  // plane may jump (NURBS knots of multiplicity >= degree). A kink line
  // inside a face can be a crease.
  virtual std::vector<double> kinksU() const { return {}; }
  virtual std::vector<double> kinksV() const { return {}; }
  // Pieces covering the domain, each with a box and a normal cone, on the
  // grid of the breaks (each piece's domain a union of its cells). Empty:
  // the surface cannot bound its pieces, and every part of it may hold a
  // silhouette.
  virtual std::vector<PatchBounds> patches() const { return {}; }

  // Derivatives plus N, N_u, N_v. At degenerate points (S_u x S_v = 0, e.g.
  // a pole) N is the limit approached from the domain's interior and N_u,
  // N_v are taken just inside; f.degenerate is set. Never NaN.
  SurfacePoint evaluate(double u, double v) const;
  // Completes the normal frame of derivatives already computed at (u, v).
  NormalFrame frameAt(double u, double v, const SurfaceDerivs& d) const;
  // Principal curvatures with respect to N (the limit normal at degenerate
  // points, where the curvature is taken just inside).
  Curvature curvatureAt(double u, double v) const;

 private:
  // A point a relative distance h from (u, v) towards the domain's centre.
  Vec2 inward(double u, double v, double h) const;
};

// The ends lo and hi with the breaks strictly between them: the spans that
// tessellation and silhouette grids split evenly.
inline std::vector<double> spanEnds(const std::vector<double>& breaks, double lo, double hi) {
  std::vector<double> out{lo};
  for (double k : breaks)
    if (k > out.back() && k < hi) out.push_back(k);
  out.push_back(hi);
  return out;
}

// (u, v) in the surface's domain (to rounding: then clamped into it),
// taken modulo the period in periodic directions; none when outside.
std::optional<Vec2> withinDomain(const ParametricSurface& s, double u, double v);

}  // namespace silimp
