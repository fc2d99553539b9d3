// Tensor-product rational B-spline (NURBS) surfaces: the native evaluator
// whose derivatives give the analytic N_u, N_v of paper §2.2.
#pragma once

#include <vector>

#include "nurbs/parametric.hpp"

namespace silimp {

class NurbsSurface : public ParametricSurface {
 public:
  NurbsSurface() = default;
  // poles[i * nV + j]: i along u (nU of them), j along v. Empty weights mean
  // a polynomial surface. Throws InputError naming the problem on bad knots,
  // counts, non-finite values or weights <= 0.
  NurbsSurface(int degreeU, int degreeV, std::vector<double> knotsU, std::vector<double> knotsV, int nU, int nV,
               const std::vector<Vec3>& poles, const std::vector<double>& weights = {});
  // From homogeneous poles (w x, w y, w z, w).
  static NurbsSurface fromHomogeneous(int degreeU, int degreeV, std::vector<double> knotsU,
                                      std::vector<double> knotsV, int nU, int nV, std::vector<Vec4> hpoles);

  int degreeU() const { return pu_; }
  int degreeV() const { return pv_; }
  int nU() const { return nu_; }
  int nV() const { return nv_; }
  const std::vector<double>& knotsU() const { return ku_; }
  const std::vector<double>& knotsV() const { return kv_; }
  const std::vector<Vec4>& homogeneousPoles() const { return hp_; }
  const Vec4& hpole(int i, int j) const { return hp_[i * nv_ + j]; }
  Vec3 pole(int i, int j) const { return hpole(i, j).head<3>() / hpole(i, j)[3]; }
  double weight(int i, int j) const { return hpole(i, j)[3]; }
  bool rational() const { return rational_; }
  // A Bézier patch: one span in each direction.
  bool isBezier() const { return nu_ == pu_ + 1 && nv_ == pv_ + 1; }

  // Closed with continuity across the seam (set by constructors and readers).
  void setPeriodic(bool u, bool v) { periodicU_ = u; periodicV_ = v; }

  Domain domain() const override { return {ku_[pu_], ku_[nu_], kv_[pv_], kv_[nv_]}; }
  bool periodicU() const override { return periodicU_; }
  bool periodicV() const override { return periodicV_; }
  SurfaceDerivs derivs(double u, double v, int order = 2) const override;
  Vec3 point(double u, double v) const override;
  // Exact: the basis to third order and the rational quotient rule.
  SurfaceJet3 jet3(double u, double v) const override;
  void derivsGrid(std::span<const double> us, std::span<const double> vs, std::span<SurfaceDerivs> out,
                  int order = 2) const override;
  Box3 bounds() const override;
  std::vector<double> breaksU() const override;
  std::vector<double> breaksV() const override;
  std::vector<double> kinksU() const override;
  std::vector<double> kinksV() const override;
  std::vector<PatchBounds> patches() const override;

  // The same surface with every pole mapped by an affine transform (exact:
  // affine maps commute with the rational combination).
  NurbsSurface transformed(const Eigen::Affine3d& xf) const;

 private:
  int pu_ = 1, pv_ = 1, nu_ = 0, nv_ = 0;
  std::vector<double> ku_, kv_;
  std::vector<Vec4> hp_;
  bool rational_ = false;
  bool periodicU_ = false, periodicV_ = false;
};

}  // namespace silimp
