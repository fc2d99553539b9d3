#include "nurbs/curve.hpp"

#include <cmath>

#include "core/error.hpp"
#include "nurbs/basis.hpp"
#include "nurbs/knots.hpp"

namespace silimp {

template <int D>
NurbsCurve<D>::NurbsCurve(int degree, std::vector<double> knots, const std::vector<Point>& poles,
                          const std::vector<double>& weights) {
  if (!weights.empty() && weights.size() != poles.size())
    throw InputError("curve: " + std::to_string(weights.size()) + " weights for " + std::to_string(poles.size()) +
                     " poles");
  std::vector<HPoint> h(poles.size());
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    h[i].template head<D>() = poles[i] * w;
    h[i][D] = w;
  }
  *this = fromHomogeneous(degree, std::move(knots), std::move(h));
}

template <int D>
NurbsCurve<D> NurbsCurve<D>::fromHomogeneous(int degree, std::vector<double> knots, std::vector<HPoint> hpoles) {
  validateKnots(knots, degree, static_cast<int>(hpoles.size()), "curve");
  NurbsCurve c;
  c.degree_ = degree;
  c.knots_ = std::move(knots);
  for (std::size_t i = 0; i < hpoles.size(); ++i) {
    const double w = hpoles[i][D];
    if (!std::isfinite(w) || !(w > 0.0))
      throw InputError("curve: weight " + std::to_string(i) + " is not positive (" + std::to_string(w) + ")");
    if (!hpoles[i].allFinite()) throw InputError("curve: pole " + std::to_string(i) + " is not finite");
    if (w != 1.0) c.rational_ = true;
  }
  c.hpoles_ = std::move(hpoles);
  return c;
}

template <int D>
std::vector<typename NurbsCurve<D>::Point> NurbsCurve<D>::poles() const {
  std::vector<Point> p(hpoles_.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = pole(static_cast<int>(i));
  return p;
}

template <int D>
typename NurbsCurve<D>::Point NurbsCurve<D>::point(double t) const {
  Point p;
  derivs(t, 0, &p);
  return p;
}

template <int D>
void NurbsCurve<D>::derivs(double t, int order, Point* out) const {
  const int n = poleCount();
  const int span = findSpan(knots_, degree_, n, t);
  const int p = degree_;
  const int m = std::min(order, kMaxDegree);
  double ders[(kMaxDegree + 1) * (kMaxDegree + 1)];
  basisDerivsAny(knots_, p, span, std::min(std::max(t, knots_[p]), knots_[n]), m, ders);
  HPoint a[kMaxDegree + 1];
  for (int k = 0; k <= m; ++k) {
    a[k].setZero();
    for (int j = 0; j <= p; ++j) a[k] += ders[k * (p + 1) + j] * hpoles_[span - p + j];
  }
  // Rational derivatives (Piegl & Tiller A4.2).
  for (int k = 0; k <= order; ++k) {
    Point v = a[k].template head<D>();
    double binom = 1.0;
    for (int i = 1; i <= k; ++i) {
      binom = binom * double(k - i + 1) / double(i);
      v -= binom * a[i][D] * out[k - i];
    }
    out[k] = v / a[0][D];
  }
}

template <int D>
NurbsCurve<D> NurbsCurve<D>::reversed() const {
  const auto [a, b] = domain();
  std::vector<double> k(knots_.size());
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = a + b - knots_[knots_.size() - 1 - i];
  std::vector<HPoint> h(hpoles_.rbegin(), hpoles_.rend());
  return fromHomogeneous(degree_, std::move(k), std::move(h));
}

template <int D>
NurbsCurve<D> NurbsCurve<D>::reparametrized(double a, double b) const {
  const auto [a0, b0] = domain();
  std::vector<double> k = knots_;
  const double s = (b - a) / (b0 - a0);
  for (double& x : k) x = (x == b0) ? b : a + (x - a0) * s;  // the domain ends exactly at b
  return fromHomogeneous(degree_, std::move(k), hpoles_);
}

template class NurbsCurve<2>;
template class NurbsCurve<3>;

}  // namespace silimp
