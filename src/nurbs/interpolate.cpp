// GCC 12 with AVX-512 reports false -Wmaybe-uninitialized inside Eigen's
// vectorised reductions and GEMM kernels, which the LU solve instantiates;
// the pragma has to precede Eigen's headers. This file holds nothing else.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "nurbs/interpolate.hpp"

#include <Eigen/LU>
#include <string>

#include "core/error.hpp"
#include "nurbs/basis.hpp"
#include "nurbs/knots.hpp"

namespace silimp {

std::vector<double> averagedKnots(const std::vector<double>& params, int degree) {
  const int n = static_cast<int>(params.size());
  if (degree < 1 || n < degree + 1)
    throw InputError("averagedKnots: " + std::to_string(n) + " parameters are too few for degree " +
                     std::to_string(degree));
  std::vector<double> k(degree + 1, params.front());
  for (int j = 1; j < n - degree; ++j) {
    double s = 0.0;
    for (int i = j; i < j + degree; ++i) s += params[i];
    k.push_back(s / degree);
  }
  k.insert(k.end(), degree + 1, params.back());
  return k;
}

Eigen::MatrixXd interpolatePoles(const std::vector<double>& knots, int degree, const std::vector<double>& params,
                                 const Eigen::MatrixXd& points) {
  const int n = static_cast<int>(params.size());
  if (points.rows() != n)
    throw InputError("interpolatePoles: " + std::to_string(points.rows()) + " points for " + std::to_string(n) +
                     " parameters");
  validateKnots(knots, degree, n, "interpolatePoles knots");
  // Collocation matrix N(k, l) = N_l(params[k]).
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> ders(degree + 1);
  for (int k = 0; k < n; ++k) {
    const int span = findSpan(knots, degree, n, params[k]);
    basisDerivsAny(knots, degree, span, params[k], 0, ders.data());
    for (int j = 0; j <= degree; ++j) N(k, span - degree + j) = ders[j];
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(N);
  if (!lu.isInvertible()) throw InputError("interpolatePoles: singular system (parameters do not fit the knots)");
  Eigen::MatrixXd P = lu.solve(points);
  if (!P.allFinite()) throw InputError("interpolatePoles: the solution is not finite");
  return P;
}

}  // namespace silimp
