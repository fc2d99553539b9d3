// Test-only surfaces with closed-form derivatives (trigonometric, not NURBS),
// the independent truth for the importance tests (paper §2.2; docs/importance.md).
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "core/rng.hpp"
#include "nurbs/parametric.hpp"
#include "nurbs/surface.hpp"

namespace silimp::test {

// S(u, v) = r (cos v cos u, cos v sin u, sin v), u in [0, 2pi], v in [-pi/2, pi/2]:
// |N_u| = cos v, |N_v| = 1, k1 = k2 = -1/r w.r.t. the outward normal.
class TrigSphere : public ParametricSurface {
 public:
  explicit TrigSphere(double r = 1.0) : r_(r) {}
  Domain domain() const override { return {0.0, 2.0 * M_PI, -0.5 * M_PI, 0.5 * M_PI}; }
  bool periodicU() const override { return true; }
  SurfaceDerivs derivs(double u, double v, int order) const override {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    SurfaceDerivs d;
    d.p = r_ * Vec3(cv * cu, cv * su, sv);
    d.su = r_ * Vec3(-cv * su, cv * cu, 0.0);
    d.sv = r_ * Vec3(-sv * cu, -sv * su, cv);
    if (order >= 2) {
      d.suu = r_ * Vec3(-cv * cu, -cv * su, 0.0);
      d.suv = r_ * Vec3(sv * su, -sv * cu, 0.0);
      d.svv = r_ * Vec3(-cv * cu, -cv * su, -sv);
    }
    return d;
  }
  Box3 bounds() const override { return {Vec3::Constant(-r_), Vec3::Constant(r_)}; }

 private:
  double r_;
};

// Torus about z: ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), both periodic.
// N = (cos v cos u, cos v sin u, sin v): |N_u| = |cos v|, |N_v| = 1.
class TrigTorus : public ParametricSurface {
 public:
  TrigTorus(double R, double r) : R_(R), r_(r) {}
  Domain domain() const override { return {0.0, 2.0 * M_PI, 0.0, 2.0 * M_PI}; }
  bool periodicU() const override { return true; }
  bool periodicV() const override { return true; }
  SurfaceDerivs derivs(double u, double v, int order) const override {
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    const double rho = R_ + r_ * cv;
    SurfaceDerivs d;
    d.p = Vec3(rho * cu, rho * su, r_ * sv);
    d.su = Vec3(-rho * su, rho * cu, 0.0);
    d.sv = Vec3(-r_ * sv * cu, -r_ * sv * su, r_ * cv);
    if (order >= 2) {
      d.suu = Vec3(-rho * cu, -rho * su, 0.0);
      d.suv = Vec3(r_ * sv * su, -r_ * sv * cu, 0.0);
      d.svv = Vec3(-r_ * cv * cu, -r_ * cv * su, -r_ * sv);
    }
    return d;
  }
  Box3 bounds() const override { return {Vec3(-R_ - r_, -R_ - r_, -r_), Vec3(R_ + r_, R_ + r_, r_)}; }

 private:
  double R_, r_;
};

// Cylinder (r cos u, r sin u, v), v in [0, h]: sigma = 1 / (pi r).
class TrigCylinder : public ParametricSurface {
 public:
  TrigCylinder(double r, double h) : r_(r), h_(h) {}
  Domain domain() const override { return {0.0, 2.0 * M_PI, 0.0, h_}; }
  bool periodicU() const override { return true; }
  SurfaceDerivs derivs(double u, double v, int order) const override {
    SurfaceDerivs d;
    d.p = Vec3(r_ * std::cos(u), r_ * std::sin(u), v);
    d.su = Vec3(-r_ * std::sin(u), r_ * std::cos(u), 0.0);
    d.sv = Vec3(0.0, 0.0, 1.0);
    if (order >= 2) d.suu = Vec3(-r_ * std::cos(u), -r_ * std::sin(u), 0.0);
    return d;
  }
  Box3 bounds() const override { return {Vec3(-r_, -r_, 0.0), Vec3(r_, r_, h_)}; }

 private:
  double r_, h_;
};

// A random rational bicubic Bezier patch over [0,1]^2: a gently curved sheet
// (poles on a random quadric plus noise) with weights in [0.5, 2].
inline std::shared_ptr<NurbsSurface> randomRationalPatch(std::uint64_t seed) {
  Rng rng(seed, 77);
  const double a = rng.uniform(-1.5, 1.5), b = rng.uniform(-1.5, 1.5), c = rng.uniform(-1.0, 1.0);
  std::vector<Vec3> poles;
  std::vector<double> weights;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = i / 3.0 - 0.5, y = j / 3.0 - 0.5;
      poles.emplace_back(x + rng.uniform(-0.05, 0.05), y + rng.uniform(-0.05, 0.05),
                         a * x * x + b * y * y + c * x * y + rng.uniform(-0.1, 0.1));
      weights.push_back(rng.uniform(0.5, 2.0));
    }
  const std::vector<double> k = {0, 0, 0, 0, 1, 1, 1, 1};
  return std::make_shared<NurbsSurface>(3, 3, k, k, 4, 4, poles, weights);
}

}  // namespace silimp::test
