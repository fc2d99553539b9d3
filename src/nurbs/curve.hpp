// Rational B-spline curves in 2-D (trimming curves in (u,v)) and 3-D
// (profiles for surfaces of revolution, lofts). Paper §2.2 background.
#pragma once

#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

template <int D>
class NurbsCurve {
 public:
  using Point = Eigen::Matrix<double, D, 1>;
  using HPoint = Eigen::Matrix<double, D + 1, 1>;  // (w x, w y, [w z,] w)

  NurbsCurve() = default;
  // Throws InputError on bad knots, counts, weights <= 0 or non-finite data.
  NurbsCurve(int degree, std::vector<double> knots, const std::vector<Point>& poles,
             const std::vector<double>& weights = {});
  // From homogeneous poles (weights in the last coordinate, all > 0).
  static NurbsCurve fromHomogeneous(int degree, std::vector<double> knots, std::vector<HPoint> hpoles);

  int degree() const { return degree_; }
  int poleCount() const { return static_cast<int>(hpoles_.size()); }
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<HPoint>& homogeneousPoles() const { return hpoles_; }
  Point pole(int i) const { return hpoles_[i].template head<D>() / hpoles_[i][D]; }
  double weight(int i) const { return hpoles_[i][D]; }
  std::vector<Point> poles() const;
  bool rational() const { return rational_; }
  bool empty() const { return hpoles_.empty(); }
  std::pair<double, double> domain() const { return {knots_[degree_], knots_[hpoles_.size()]}; }

  Point point(double t) const;
  // out[k] = k-th derivative for k = 0..order (order <= degree or 0 beyond).
  void derivs(double t, int order, Point* out) const;

  // Same curve traversed backwards over the same domain.
  NurbsCurve reversed() const;
  // Same curve over [a, b] (affine reparametrisation of the knots).
  NurbsCurve reparametrized(double a, double b) const;

 private:
  int degree_ = 0;
  std::vector<double> knots_;
  std::vector<HPoint> hpoles_;
  bool rational_ = false;
};

using NurbsCurve2 = NurbsCurve<2>;
using NurbsCurve3 = NurbsCurve<3>;

extern template class NurbsCurve<2>;
extern template class NurbsCurve<3>;

}  // namespace silimp
