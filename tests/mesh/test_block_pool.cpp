// core/block_pool: the storage of importance maps (plumbing). Values must
// survive growth and copies; live blocks must not overlap; a freed block of
// one size serves the next request of that size.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/block_pool.hpp"

namespace silimp {
namespace {

class PoolVectorSizes : public ::testing::TestWithParam<std::size_t> {};

TEST_P(PoolVectorSizes, KeepsValuesThroughGrowthAndCopies) {
  const std::size_t n = GetParam();
  PoolVector<std::uint32_t> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<std::uint32_t>(i * 2654435761u));
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % alignof(std::max_align_t), 0u);
  const PoolVector<std::uint32_t> w = v;
  v.assign(n, 7u);  // assign and the value-taking resize still fill
  v.resize(n + 3, 9u);
  ASSERT_EQ(w.size(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(w[i], static_cast<std::uint32_t>(i * 2654435761u));
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(v[i], 7u);
  for (std::size_t i = n; i < n + 3; ++i) ASSERT_EQ(v[i], 9u);
}

INSTANTIATE_TEST_SUITE_P(Sizes, PoolVectorSizes, ::testing::Values(0, 1, 1000, 16384, 65537, 300000));

TEST(BlockPool, LiveBlocksAreDisjointAndFreedOnesAreReused) {
  constexpr std::size_t kBytes = std::size_t(256) << 10;  // one 256 x 256 float map
  std::vector<unsigned char*> live;
  for (int k = 0; k < 40; ++k) {
    auto* p = static_cast<unsigned char*>(poolAllocate(kBytes));
    for (std::size_t i = 0; i < kBytes; i += 4096) p[i] = static_cast<unsigned char>(k);
    live.push_back(p);
  }
  for (int k = 0; k < 40; ++k)  // no block was written over by another
    for (std::size_t i = 0; i < kBytes; i += 4096) ASSERT_EQ(live[k][i], static_cast<unsigned char>(k));
  void* last = live.back();
  poolFree(last, kBytes);
  EXPECT_EQ(poolAllocate(kBytes - 100), last);  // rounds to the same size
  live.back() = static_cast<unsigned char*>(last);
  for (unsigned char* p : live) poolFree(p, kBytes);
}

}  // namespace
}  // namespace silimp
