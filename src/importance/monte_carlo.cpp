#include "importance/monte_carlo.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/rng.hpp"

namespace silimp {

ViewDirections randomViewDirections(std::size_t count, std::uint64_t seed, std::uint64_t stream) {
  ViewDirections d;
  d.x.resize(count);
  d.y.resize(count);
  d.z.resize(count);
  Rng rng(seed, stream);
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 v = rng.direction();
    d.x[k] = v.x();
    d.y[k] = v.y();
    d.z[k] = v.z();
  }
  return d;
}

namespace {

// The counting loop for a fixed number of normals (so it unrolls and vectorises).
template <int N>
std::size_t countFixed(const ViewDirections& d, const Vec3* n) {
  const double* X = d.x.data();
  const double* Y = d.y.data();
  const double* Z = d.z.data();
  std::array<double, N> nx, ny, nz;
  for (int i = 0; i < N; ++i) nx[i] = n[i].x(), ny[i] = n[i].y(), nz[i] = n[i].z();
  std::size_t count = 0;
  for (std::size_t k = 0, K = d.size(); k < K; ++k) {
    double lo = 1.0, hi = -1.0;
    for (int i = 0; i < N; ++i) {
      const double s = X[k] * nx[i] + Y[k] * ny[i] + Z[k] * nz[i];
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    count += (lo < 0.0) & (hi > 0.0);
  }
  return count;
}

}  // namespace

std::size_t countMixedSigns(const ViewDirections& dirs, std::span<const Vec3> normals) {
  std::vector<Vec3> n;
  n.reserve(normals.size());
  for (const Vec3& v : normals)
    if (v.squaredNorm() > 0.0) n.push_back(v.normalized());
  switch (n.size()) {
    case 0:
    case 1:
      return 0;
    case 2:
      return countFixed<2>(dirs, n.data());
    case 3:
      return countFixed<3>(dirs, n.data());
    case 4:
      return countFixed<4>(dirs, n.data());
    default:
      break;
  }
  std::size_t count = 0;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const Vec3 v(dirs.x[k], dirs.y[k], dirs.z[k]);
    double lo = 1.0, hi = -1.0;
    for (const Vec3& m : n) {
      const double s = v.dot(m);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    count += lo < 0.0 && hi > 0.0;
  }
  return count;
}

double zScore(std::size_t count, std::size_t trials, double p) {
  p = std::clamp(p, 0.0, 1.0);
  const double K = static_cast<double>(trials), c = static_cast<double>(count);
  const double var = K * p * (1.0 - p);
  if (!(var > 0.0)) {
    const double expected = K * p;
    return c == expected ? 0.0 : (c > expected ? 1e9 : -1e9);
  }
  return (c - K * p) / std::sqrt(var);
}

}  // namespace silimp
