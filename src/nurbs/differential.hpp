// Differential geometry of a parametric surface at a point: the unit normal N
// and its analytic partials N_u, N_v, fundamental forms and principal
// curvatures (paper §2.2; the formulas: docs/importance.md, "Surfaces").
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vec.hpp"

namespace silimp {

// Position and partial derivatives up to second order.
struct SurfaceDerivs {
  Vec3 p = Vec3::Zero();
  Vec3 su = Vec3::Zero(), sv = Vec3::Zero();
  Vec3 suu = Vec3::Zero(), suv = Vec3::Zero(), svv = Vec3::Zero();
};

// Position and partial derivatives up to third order: what the derivatives
// of the curvatures need (feature lines: ridges, suggestive contours).
struct SurfaceJet3 {
  SurfaceDerivs d;
  Vec3 suuu = Vec3::Zero(), suuv = Vec3::Zero(), suvv = Vec3::Zero(), svvv = Vec3::Zero();
};

// Unit normal N = S_u x S_v / |S_u x S_v| and its partials.
struct NormalFrame {
  Vec3 n = Vec3::UnitZ();
  Vec3 nu = Vec3::Zero(), nv = Vec3::Zero();
  double area = 0.0;        // |S_u x S_v|, the area element
  bool degenerate = false;  // S_u x S_v vanishes here: n is a limit
};

// A point with everything the importance and stroke code asks for.
struct SurfacePoint {
  SurfaceDerivs d;
  NormalFrame f;
};

// True when S_u x S_v is too small against |S_u|, |S_v| to define N.
inline bool isDegenerate(double crossNorm, double suNorm, double svNorm) {
  const double s = std::max(suNorm, svNorm);
  return !(crossNorm > 1e-10 * s * s) || !(s > 0.0);
}

// N, N_u, N_v at a regular point:
//   n_u = S_uu x S_v + S_u x S_uv,  n_v = S_uv x S_v + S_u x S_vv,
//   N_u = (n_u - (N.n_u) N) / |n|,  N_v = (n_v - (N.n_v) N) / |n|.
// At a degenerate point sets `degenerate` and leaves n, nu, nv to the caller
// (ParametricSurface::evaluate supplies the limit).
// Written out in scalars: Eigen's Vec3 cross products can compile to stack
// round trips that stall store forwarding; this form is several times
// faster and equal to rounding.
inline NormalFrame normalFrame(const SurfaceDerivs& d) {
  NormalFrame f;
  const double ax = d.su.x(), ay = d.su.y(), az = d.su.z();
  const double bx = d.sv.x(), by = d.sv.y(), bz = d.sv.z();
  const double nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
  const double len2 = nx * nx + ny * ny + nz * nz;
  const double len = std::sqrt(len2);
  f.area = len;
  // isDegenerate(len, |S_u|, |S_v|) with max(|S_u|, |S_v|)^2 taken from
  // the squared norms: two square roots fewer.
  const double s2 = std::max(ax * ax + ay * ay + az * az, bx * bx + by * by + bz * bz);
  if (!(len > 1e-10 * s2) || !(s2 > 0.0)) {
    f.degenerate = true;
    return f;
  }
  // A single point's frame is one dependency chain: c = 1/|n|^2 is divided
  // in parallel with the square root, 1/|n| = |n| c (one division, and none
  // waits for the root), and N.n_u = (n.n_u) / |n| is folded in:
  //   N_u = (n_u - (m.n_u) c m) / |n|  with m = n.
  // Where |n|^2 nears under- or overflow, m = N and c = 1 instead.
  double il, c, mx = nx, my = ny, mz = nz;
  if (len2 > 1e-280 && len2 < 1e280) [[likely]] {
    c = 1.0 / len2;
    il = len * c;
  } else {
    il = 1.0 / len;
    mx *= il;
    my *= il;
    mz *= il;
    c = 1.0;
  }
  const double uux = d.suu.x(), uuy = d.suu.y(), uuz = d.suu.z();
  const double uvx = d.suv.x(), uvy = d.suv.y(), uvz = d.suv.z();
  const double vvx = d.svv.x(), vvy = d.svv.y(), vvz = d.svv.z();
  // n_u = S_uu x S_v + S_u x S_uv,  n_v = S_uv x S_v + S_u x S_vv
  const double pux = (uuy * bz - uuz * by) + (ay * uvz - az * uvy);
  const double puy = (uuz * bx - uux * bz) + (az * uvx - ax * uvz);
  const double puz = (uux * by - uuy * bx) + (ax * uvy - ay * uvx);
  const double pvx = (uvy * bz - uvz * by) + (ay * vvz - az * vvy);
  const double pvy = (uvz * bx - uvx * bz) + (az * vvx - ax * vvz);
  const double pvz = (uvx * by - uvy * bx) + (ax * vvy - ay * vvx);
  const double ku = (mx * pux + my * puy + mz * puz) * c, kv = (mx * pvx + my * pvy + mz * pvz) * c;
  f.n = Vec3(nx * il, ny * il, nz * il);
  f.nu = Vec3((pux - ku * mx) * il, (puy - ku * my) * il, (puz - ku * mz) * il);
  f.nv = Vec3((pvx - kv * mx) * il, (pvy - kv * my) * il, (pvz - kv * mz) * il);
  return f;
}

// First (E, F, G) and second (L, M, N) fundamental forms with respect to n.
struct FundamentalForms {
  double E = 0, F = 0, G = 0;
  double L = 0, M = 0, N = 0;
};
FundamentalForms fundamentalForms(const SurfaceDerivs& d, const Vec3& n);

// Principal curvatures k1 >= k2 with respect to n, Gaussian K and mean H,
// and principal directions both in (u,v) and as unit 3-D tangents.
struct Curvature {
  double k1 = 0, k2 = 0, K = 0, H = 0;
  Vec2 dir1 = Vec2::UnitX(), dir2 = Vec2::UnitY();  // (du, dv), unit in 3-D
  Vec3 t1 = Vec3::UnitX(), t2 = Vec3::UnitY();
  bool umbilic = false;  // |k1 - k2| below tolerance: directions undefined
};
Curvature curvature(const SurfaceDerivs& d, const Vec3& n);

}  // namespace silimp
