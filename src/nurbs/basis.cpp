#include "nurbs/basis.hpp"

#include <algorithm>

namespace silimp {
namespace {

// Piegl & Tiller A2.3. ders[k * stride + j]; derivatives above `degree` are 0.
void basisKernel(const double* U, int p, int span, double t, int n, double* ders, int stride) {
  constexpr int S = kMaxDegree + 1;
  double ndu[S][S];
  double left[S], right[S];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - U[span + 1 - j];
    right[j] = U[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) ders[j] = ndu[j][p];
  const int nk = std::min(n, p);
  for (int k = nk + 1; k <= n; ++k)
    for (int j = 0; j <= p; ++j) ders[k * stride + j] = 0.0;
  if (nk == 0) return;
  double a[2][S];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= nk; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = (rk >= -1) ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k * stride + r] = d;
      std::swap(s1, s2);
    }
  }
  double f = p;
  for (int k = 1; k <= nk; ++k) {
    for (int j = 0; j <= p; ++j) ders[k * stride + j] *= f;
    f *= (p - k);
  }
}

template <int ORDER>
void basisFastAnyDegree(const double* U, int degree, int span, double t, double* v) {
  constexpr int S = BasisDerivs::kStride;
  switch (degree) {
    case 1: return basisFast<1, ORDER>(U, 1, span, t, v, S);
    case 2: return basisFast<2, ORDER>(U, 2, span, t, v, S);
    case 3: return basisFast<3, ORDER>(U, 3, span, t, v, S);
    case 4: return basisFast<4, ORDER>(U, 4, span, t, v, S);
    case 5: return basisFast<5, ORDER>(U, 5, span, t, v, S);
    default: return basisFast<0, ORDER>(U, degree, span, t, v, S);
  }
}

}  // namespace

void basisDerivs(const std::vector<double>& knots, int degree, int span, double t, int nDerivs, BasisDerivs& out) {
  out.span = span;
  out.degree = degree;
  out.nDerivs = std::clamp(nDerivs, 0, 2);
  switch (out.nDerivs) {
    case 0: return basisFastAnyDegree<0>(knots.data(), degree, span, t, out.v);
    case 1: return basisFastAnyDegree<1>(knots.data(), degree, span, t, out.v);
    default: return basisFastAnyDegree<2>(knots.data(), degree, span, t, out.v);
  }
}

void basisDerivsAny(const std::vector<double>& knots, int degree, int span, double t, int nDerivs, double* ders) {
  basisKernel(knots.data(), degree, span, t, nDerivs, ders, degree + 1);
}

}  // namespace silimp
