// B-spline basis functions and their derivatives (Cox–de Boor; Piegl & Tiller
// A2.2/A2.3), for degrees up to kMaxDegree. The building block of the
// rational surface evaluator used for N, N_u, N_v (paper §2.2).
#pragma once

#include <vector>

#include "nurbs/knots.hpp"

namespace silimp {

// ders[k][j] = d^k/dt^k N_{span-degree+j, degree}(t) for k <= nDerivs
// (higher than degree give 0), j = 0..degree. `ders` is row-major with
// stride kMaxDegree + 1.
struct BasisDerivs {
  static constexpr int kStride = kMaxDegree + 1;
  int span = 0;
  int degree = 0;
  int nDerivs = 0;
  double v[3 * kStride];  // up to second derivatives, the common case
  double operator()(int k, int j) const { return v[k * kStride + j]; }
};

// Basis values and derivatives up to order nDerivs (0, 1 or 2) at t in span.
void basisDerivs(const std::vector<double>& knots, int degree, int span, double t, int nDerivs, BasisDerivs& out);

// Derivatives of any order (up to degree) into a caller-sized table
// ders[(k)*(degree+1) + j]. Slower; for curves and tests.
void basisDerivsAny(const std::vector<double>& knots, int degree, int span, double t, int nDerivs, double* ders);

}  // namespace silimp
