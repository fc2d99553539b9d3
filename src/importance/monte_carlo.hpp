// Monte Carlo over uniformly random view directions on S^2, the independent
// check of Theorem 1 (edges) and Theorem 2 (cells) of paper §2: count the
// directions from which a set of normals shows mixed signs of V.N.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.hpp"

namespace silimp {

// K directions from Rng(seed, stream).direction(), stored as separate
// coordinate arrays so that the counting loops vectorise.
struct ViewDirections {
  std::vector<double> x, y, z;
  std::size_t size() const { return x.size(); }
};
ViewDirections randomViewDirections(std::size_t count, std::uint64_t seed, std::uint64_t stream = 0);

// Number of directions V for which the V.n_k are not all of one sign: the
// edge (two face normals) is a silhouette, the cell (four corner normals)
// holds one. Zero-length normals are ignored.
std::size_t countMixedSigns(const ViewDirections& dirs, std::span<const Vec3> normals);

// Standard score (count - K p) / sqrt(K p (1 - p)). p is clamped to [0, 1];
// when p is 0 or 1 the score is 0 if the count agrees and +-1e9 otherwise.
double zScore(std::size_t count, std::size_t trials, double p);

}  // namespace silimp
