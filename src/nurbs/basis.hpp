// B-spline basis functions and their derivatives (Cox–de Boor; Piegl & Tiller
// A2.2/A2.3, eq. 2.9), for degrees up to kMaxDegree. The building block of the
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

// Basis values and derivatives up to order nDerivs (0, 1 or 2) at t in span
// (the fast form below; equal to basisDerivsAny to rounding).
void basisDerivs(const std::vector<double>& knots, int degree, int span, double t, int nDerivs, BasisDerivs& out);

// Derivatives of any order (up to degree) into a caller-sized table
// ders[(k)*(degree+1) + j] (Piegl & Tiller A2.3). Slower; for curves and tests.
void basisDerivsAny(const std::vector<double>& knots, int degree, int span, double t, int nDerivs, double* ders);

// Degrees the evaluators specialise at compile time (CAD surfaces are
// almost all of degree <= 5); higher degrees take the run-time-degree form.
constexpr int kFixedDegreeMax = 5;

// The degree-P basis at t in span s of knots U (P the degree: PC when known
// at compile time, so that the loops unroll, or `pdyn` when PC is 0), as
// ders[k * stride + j] = d^k/dt^k N_{s-P+j,P}(t), k = 0..ORDER (0..2; orders
// above P are 0), j = 0..P. Written for speed, as a single point costs two
// of these:
//   - the P(P+1)/2 knot differences D_j[r] = U_{s+r+1} - U_{s+r+1-j}
//     (level j = 1..P, r < j; > 0 on a non-empty span) are inverted first,
//     all independent, so that the divisions overlap instead of sitting on
//     the Cox–de Boor chain, which then has products only;
//   - the derivatives come from the triangle's last two levels by eq. 2.9,
//       N'_{r,P}  = P (T_{r-1} - T_r),  T_r = N_{r,P-1} / D_P[r],
//       N''_{r,P} = P (e_{r-1} / D_P[r-1] - e_r / D_P[r]),
//       e_r = d/dt N_{r,P-1} = (P-1) (T'_{r-1} - T'_r),  T'_r = N_{r,P-2} / D_{P-1}[r],
//     out-of-range terms zero.
// Equal to basisDerivsAny (A2.3) to rounding.
namespace basis_detail {

// The triangle on inverted differences inv[j][r], in any arithmetic type T
// (double, or Lanes2 holding the u and v directions of a point side by side).
template <int PC, int ORDER, class T>
[[gnu::always_inline]] inline void triangle(int pdyn, const T* left, const T* right, const T (*inv)[(PC > 0 ? PC : kMaxDegree) + 1],
                                            T* ders, int stride) {
  constexpr int S = (PC > 0 ? PC : kMaxDegree) + 1;
  const int P = PC > 0 ? PC : pdyn;
  const double p = P, q = P - 1;
  T N[S], T1[S] = {}, T0[S] = {};  // T1, T0: quotients of levels P-1 and P
  N[0] = T{} + 1.0;
  for (int j = 1; j <= P; ++j) {
    T saved{};
    for (int r = 0; r < j; ++r) {
      const T temp = N[r] * inv[j][r];
      if (j == P - 1) T1[r] = temp;
      if (j == P) T0[r] = temp;
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
  }
  for (int r = 0; r <= P; ++r) ders[r] = N[r];
  if constexpr (ORDER >= 1) {
    T* d1 = ders + stride;
    d1[0] = -p * T0[0];
    for (int r = 1; r < P; ++r) d1[r] = p * (T0[r - 1] - T0[r]);
    d1[P] = p * T0[P - 1];
  }
  if constexpr (ORDER >= 2) {
    T* d2 = ders + 2 * stride;
    if (P < 2) {
      for (int r = 0; r <= P; ++r) d2[r] = T{};
    } else {
      T e[S];
      e[0] = -q * T1[0];
      for (int r = 1; r < P - 1; ++r) e[r] = q * (T1[r - 1] - T1[r]);
      e[P - 1] = q * T1[P - 2];
      const T* iP = inv[P];
      d2[0] = -p * (e[0] * iP[0]);
      for (int r = 1; r < P; ++r) d2[r] = p * (e[r - 1] * iP[r - 1] - e[r] * iP[r]);
      d2[P] = p * (e[P - 1] * iP[P - 1]);
    }
  }
}

}  // namespace basis_detail

template <int PC, int ORDER>
[[gnu::always_inline]] inline void basisFast(const double* U, int pdyn, int span, double t, double* ders,
                                             int stride) {
  constexpr int S = (PC > 0 ? PC : kMaxDegree) + 1;
  const int P = PC > 0 ? PC : pdyn;
  const double* K = U + span + 1;
  double inv[S][S], left[S], right[S];
  for (int j = 1; j <= P; ++j)
    for (int r = 0; r < j; ++r) inv[j][r] = 1.0 / (K[r] - K[r - j]);
  for (int j = 1; j <= P; ++j) {
    left[j] = t - K[-j];
    right[j] = K[j - 1] - t;
  }
  basis_detail::triangle<PC, ORDER>(P, left, right, inv, ders, stride);
}

// Two lanes of doubles (GCC/Clang vector extension: element-wise operators,
// scalars broadcast, compiled to SSE2/AVX registers without Eigen's
// expression machinery).
using Lanes2 = double __attribute__((vector_size(16)));

// basisFast for two directions of the same degree P at once (a surface
// point's u and v): every operation of the triangle, and above all every
// division, handles both lanes in one instruction. d[k * (P + 1) + j] holds
// the entry (k, j) for (Uu, spanU, u) in lane 0 and for (Uv, spanV, v) in
// lane 1. Kept in lanes rather than split into two arrays: narrow stores read
// back by wider loads stall store forwarding.
template <int P, int ORDER>
[[gnu::always_inline]] inline void basisFastPair(const double* Uu, int spanU, double u, const double* Uv, int spanV,
                                                 double v, Lanes2* d) {
  static_assert(P > 0, "the paired form is for compile-time degrees");
  constexpr int S = P + 1;
  const double* Ku = Uu + spanU + 1;
  const double* Kv = Uv + spanV + 1;
  Lanes2 inv[S][S], left[S], right[S];
  for (int j = 1; j <= P; ++j)
    for (int r = 0; r < j; ++r) inv[j][r] = 1.0 / (Lanes2{Ku[r], Kv[r]} - Lanes2{Ku[r - j], Kv[r - j]});
  const Lanes2 t = {u, v};
  for (int j = 1; j <= P; ++j) {
    left[j] = t - Lanes2{Ku[-j], Kv[-j]};
    right[j] = Lanes2{Ku[j - 1], Kv[j - 1]} - t;
  }
  basis_detail::triangle<P, ORDER>(P, left, right, inv, d, S);
}

}  // namespace silimp
