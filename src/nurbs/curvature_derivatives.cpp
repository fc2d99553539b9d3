#include "nurbs/curvature_derivatives.hpp"

#include <cmath>

namespace silimp {
namespace {

// A value with its parameter gradient: forward-mode differentiation of the
// curvature formulas. Each input's gradient is the next derivative up
// (d/du of S_u is S_uu, and so on), so the results are exact.
struct Jet {
  double v = 0.0, du = 0.0, dv = 0.0;
};
Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.du + b.du, a.dv + b.dv}; }
Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.du - b.du, a.dv - b.dv}; }
Jet operator*(Jet a, Jet b) { return {a.v * b.v, a.du * b.v + a.v * b.du, a.dv * b.v + a.v * b.dv}; }
Jet operator*(double s, Jet a) { return {s * a.v, s * a.du, s * a.dv}; }
Jet operator/(Jet a, Jet b) {
  const double q = a.v / b.v;
  return {q, (a.du - q * b.du) / b.v, (a.dv - q * b.dv) / b.v};
}
Jet sqrt(Jet a) {
  const double r = std::sqrt(a.v);
  return {r, 0.5 * a.du / r, 0.5 * a.dv / r};
}

struct JetVec {
  Jet x, y, z;
};
// The vector a with gradient (au, av).
JetVec jet(const Vec3& a, const Vec3& au, const Vec3& av) {
  return {{a.x(), au.x(), av.x()}, {a.y(), au.y(), av.y()}, {a.z(), au.z(), av.z()}};
}
Jet dot(const JetVec& a, const JetVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
JetVec cross(const JetVec& a, const JetVec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
JetVec operator-(const JetVec& a, const JetVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
JetVec scaled(const JetVec& a, Jet s) { return {a.x * s, a.y * s, a.z * s}; }

// The fundamental forms with their gradients, and N.
struct JetForms {
  Jet E, F, G, L, M, N;
  JetVec p, su, sv, n;
  bool valid = false;
};

JetForms jetForms(const SurfaceJet3& j) {
  const SurfaceDerivs& d = j.d;
  JetForms f;
  f.p = jet(d.p, d.su, d.sv);
  f.su = jet(d.su, d.suu, d.suv);
  f.sv = jet(d.sv, d.suv, d.svv);
  const JetVec suu = jet(d.suu, j.suuu, j.suuv), suv = jet(d.suv, j.suuv, j.suvv), svv = jet(d.svv, j.suvv, j.svvv);
  const JetVec m = cross(f.su, f.sv);
  const Jet len2 = dot(m, m);
  const double s2 = std::max(d.su.squaredNorm(), d.sv.squaredNorm());
  if (!(std::sqrt(len2.v) > 1e-10 * s2) || !(s2 > 0.0)) return f;  // isDegenerate's test
  f.n = scaled(m, Jet{1.0} / sqrt(len2));
  f.E = dot(f.su, f.su);
  f.F = dot(f.su, f.sv);
  f.G = dot(f.sv, f.sv);
  f.L = dot(suu, f.n);
  f.M = dot(suv, f.n);
  f.N = dot(svv, f.n);
  f.valid = f.E.v * f.G.v - f.F.v * f.F.v > 0.0;
  return f;
}

Vec3 value(const JetVec& a) { return {a.x.v, a.y.v, a.z.v}; }

}  // namespace

CurvatureDerivatives curvatureDerivatives(const SurfaceJet3& j) {
  CurvatureDerivatives out;
  const JetForms f = jetForms(j);
  if (!f.valid) return out;
  out.c = curvature(j.d, value(f.n));
  // The shape operator's eigenvalues H +- sqrt(((W11 - W22) / 2)^2 + W12 W21),
  // as curvature() computes them.
  const Jet det = f.E * f.G - f.F * f.F;
  const Jet w11 = (f.G * f.L - f.F * f.M) / det, w12 = (f.G * f.M - f.F * f.N) / det;
  const Jet w21 = (f.E * f.M - f.F * f.L) / det, w22 = (f.E * f.N - f.F * f.M) / det;
  const Jet H = 0.5 * (w11 + w22), half = 0.5 * (w11 - w22);
  const Jet disc = half * half + w12 * w21;
  if (out.c.umbilic || !(disc.v > 0.0)) return out;
  const Jet r = sqrt(disc);
  const Jet k1 = H + r, k2 = H - r;
  out.gradK1 = Vec2(k1.du, k1.dv);
  out.gradK2 = Vec2(k2.du, k2.dv);
  out.dk1 = out.gradK1.dot(out.c.dir1);
  out.dk2 = out.gradK2.dot(out.c.dir2);
  out.valid = std::isfinite(out.dk1) && std::isfinite(out.dk2);
  return out;
}

RadialCurvature radialCurvature(const SurfaceJet3& j, const Vec3& towardsViewer, const std::optional<Vec3>& eye) {
  RadialCurvature out;
  const JetForms f = jetForms(j);
  if (!f.valid) return out;
  JetVec v = jet(towardsViewer, Vec3::Zero(), Vec3::Zero());
  if (eye) {
    const JetVec e = jet(*eye, Vec3::Zero(), Vec3::Zero()) - f.p;
    const Jet len = sqrt(dot(e, e));
    if (!(len.v > 0.0)) return out;
    v = scaled(e, Jet{1.0} / len);
  }
  // w = a S_u + b S_v, the tangential part of v: I (a, b) = (S_u.v, S_v.v).
  const Jet bu = dot(f.su, v), bv = dot(f.sv, v);
  const Jet det = f.E * f.G - f.F * f.F;
  const Jet a = (f.G * bu - f.F * bv) / det, b = (f.E * bv - f.F * bu) / det;
  const Jet I = f.E * a * a + 2.0 * f.F * a * b + f.G * b * b;
  const Jet II = f.L * a * a + 2.0 * f.M * a * b + f.N * b * b;
  out.nDotV = dot(f.n, v).v;
  out.wNorm = std::sqrt(std::max(0.0, I.v));
  out.w = Vec2(a.v, b.v);
  if (!(out.wNorm > 1e-9)) return out;
  const Jet kr = II / I;
  out.kr = kr.v;
  out.gradKr = Vec2(kr.du, kr.dv);
  out.dwkr = kr.du * a.v + kr.dv * b.v;
  out.valid = std::isfinite(out.kr) && std::isfinite(out.dwkr);
  return out;
}

}  // namespace silimp
