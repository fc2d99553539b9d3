// A parametric surface moved by an affine map, for surfaces whose control
// data cannot simply be transformed (subdivision limit patches). Plumbing.
#pragma once

#include <memory>

#include "nurbs/parametric.hpp"

namespace silimp {

class TransformedSurface : public ParametricSurface {
 public:
  TransformedSurface(std::shared_ptr<const ParametricSurface> inner, const Eigen::Affine3d& xf)
      : inner_(std::move(inner)), xf_(xf) {}

  Domain domain() const override { return inner_->domain(); }
  bool periodicU() const override { return inner_->periodicU(); }
  bool periodicV() const override { return inner_->periodicV(); }
  SurfaceDerivs derivs(double u, double v, int order = 2) const override { return apply(inner_->derivs(u, v, order)); }
  Vec3 point(double u, double v) const override { return xf_ * inner_->point(u, v); }
  SurfaceJet3 jet3(double u, double v) const override {
    SurfaceJet3 j = inner_->jet3(u, v);
    const Mat3 L = xf_.linear();
    return {apply(j.d), L * j.suuu, L * j.suuv, L * j.suvv, L * j.svvv};
  }
  void derivsGrid(std::span<const double> us, std::span<const double> vs, std::span<SurfaceDerivs> out,
                  int order = 2) const override {
    inner_->derivsGrid(us, vs, out, order);
    for (std::size_t i = 0; i < us.size() * vs.size(); ++i) out[i] = apply(out[i]);
  }
  Box3 bounds() const override { return boxOf(inner_->bounds()); }
  std::vector<double> breaksU() const override { return inner_->breaksU(); }
  std::vector<double> breaksV() const override { return inner_->breaksV(); }
  std::vector<double> kinksU() const override { return inner_->kinksU(); }
  std::vector<double> kinksV() const override { return inner_->kinksV(); }
  // Boxes moved with their corners. S_u x S_v maps to det(L) L^-T (S_u x S_v),
  // which for a similarity L is a positive multiple of sign(det L) L (S_u x S_v):
  // cones turn with it; under any other map they say nothing.
  std::vector<PatchBounds> patches() const override {
    std::vector<PatchBounds> out = inner_->patches();
    const Mat3 L = xf_.linear();
    const Mat3 g = L.transpose() * L;
    const double s2 = g.trace() / 3.0;
    const bool similar = s2 > 0.0 && (g - s2 * Mat3::Identity()).norm() <= 1e-12 * s2;
    const Mat3 normalMap = L.determinant() < 0.0 ? Mat3(-L) : L;
    for (PatchBounds& p : out) {
      p.box = boxOf(p.box);
      if (similar) p.cone.axis = (normalMap * p.cone.axis).normalized();
      else p.cone = NormalCone{};
    }
    return out;
  }

 private:
  Box3 boxOf(const Box3& b) const {
    Box3 r;
    for (int k = 0; k < 8; ++k)
      r.add(Vec3(xf_ * Vec3(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(), k & 4 ? b.hi.z() : b.lo.z())));
    return r;
  }
  SurfaceDerivs apply(const SurfaceDerivs& d) const {
    const Mat3 L = xf_.linear();
    return {xf_ * d.p, L * d.su, L * d.sv, L * d.suu, L * d.suv, L * d.svv};
  }
  std::shared_ptr<const ParametricSurface> inner_;
  Eigen::Affine3d xf_;
};

}  // namespace silimp
