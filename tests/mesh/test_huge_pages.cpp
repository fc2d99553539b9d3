// core/huge_pages: the arrays the topology build uses (plumbing). Huge pages
// themselves are a kernel hint and cannot be asserted; the layout and the
// values can.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "core/huge_pages.hpp"

namespace silimp {
namespace {

class HugeArraySizes : public ::testing::TestWithParam<std::size_t> {};

TEST_P(HugeArraySizes, HoldsEveryElementAndLargeOnesAre2MiBAligned) {
  const std::size_t n = GetParam();
  HugeArray<std::uint32_t> a(n);
  ASSERT_EQ(a.size(), n);
  if (n * sizeof(std::uint32_t) >= kHugeArrayMinBytes) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.get()) % kHugePageBytes, 0u);
  }
  for (std::size_t i = 0; i < n; ++i) a[i] = static_cast<std::uint32_t>(i * 2654435761u);
  HugeArray<std::uint32_t> b(std::move(a));  // ownership moves, the values stay
  EXPECT_EQ(a.get(), nullptr);
  for (std::size_t i = 0; i < n; i += 997) ASSERT_EQ(b[i], static_cast<std::uint32_t>(i * 2654435761u));
  if (n) {
    EXPECT_EQ(b[n - 1], static_cast<std::uint32_t>((n - 1) * 2654435761u));
  }
}

// Sizes below, at and above the huge threshold, and not a whole page.
INSTANTIATE_TEST_SUITE_P(Sizes, HugeArraySizes,
                         ::testing::Values(0, 1, 1000, kHugeArrayMinBytes / 4 - 1, kHugeArrayMinBytes / 4,
                                           3 * kHugePageBytes / 4 + 12345));

// A freed mapping serves the next array of the same size; its old contents
// may or may not survive (MADV_FREE), so only writing through it is checked.
TEST(HugeArray, FreedMappingIsReusedForTheSameSize) {
  const std::size_t n = 3 * kHugePageBytes / sizeof(double);
  const void* first = nullptr;
  {
    HugeArray<double> a(n);
    first = a.get();
    a[n - 1] = 1.0;
  }
  HugeArray<double> b(n);
  EXPECT_EQ(b.get(), first);
  b[0] = 2.0;
  b[n - 1] = 3.0;
  EXPECT_EQ(b[0] + b[n - 1], 5.0);
  HugeArray<double> c(n);  // b still holds that one
  EXPECT_NE(c.get(), b.get());
}

class ResizeHuge : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ResizeHuge, ValueInitialisesLikeResize) {
  const std::size_t n = GetParam();
  std::vector<int> v;
  resizeHuge(v, n);
  ASSERT_EQ(v.size(), n);
  EXPECT_GE(v.capacity(), n);
  EXPECT_EQ(std::accumulate(v.begin(), v.end(), 0LL), 0LL);
  std::iota(v.begin(), v.end(), 0);
  std::vector<int> w = v;  // an ordinary vector afterwards: copies, frees as usual
  EXPECT_EQ(w, v);
  resizeHuge(v, n / 2);  // already has room: a plain resize
  EXPECT_EQ(v.size(), n / 2);
  for (std::size_t i = 0; i < v.size(); i += 4099) ASSERT_EQ(v[i], static_cast<int>(i));
}

INSTANTIATE_TEST_SUITE_P(Sizes, ResizeHuge,
                         ::testing::Values(0, 17, kHugeArrayMinBytes / sizeof(int) + 1, 5 * kHugePageBytes / sizeof(int)));

}  // namespace
}  // namespace silimp
