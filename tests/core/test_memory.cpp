// core/memory (plumbing): every size class holds its values and is aligned,
// freed blocks serve the next request of the same size only, arenas return
// their blocks, nothing leaks, parallel use is safe, and without huge pages
// everything still works. Huge pages themselves are a kernel hint; what the
// kernel was asked for (the mapping's advice flag) can be checked.
#include <gtest/gtest.h>
#include <sys/prctl.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/memory.hpp"
#include "core/parallel.hpp"

namespace silimp {
namespace {

std::uint32_t pattern(std::size_t i) { return static_cast<std::uint32_t>(i * 2654435761u); }

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// The VmFlags of the mapping that holds p (/proc/self/smaps); found =
// false where there is no smaps.
struct MappingInfo {
  bool found = false;
  std::set<std::string> flags;
};

MappingInfo mappingOf(const void* p) {
  MappingInfo info;
  std::ifstream in("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    std::uintptr_t a = 0, b = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> a >> dash >> b && dash == '-' && line.find(':') > line.find(' ')) {
      inside = address(p) >= a && address(p) < b;
      continue;
    }
    if (!inside) continue;
    info.found = true;
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == "VmFlags:")
      for (std::string f; fields >> f;) info.flags.insert(f);
  }
  return info;
}

bool kernelHasHugePages() { return std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled"); }

// Sizes in every class, at and around the class limits, and not a whole page.
const std::vector<std::size_t> kByteSizes = {
    1, 1000, kPooledMinBytes - 1, kPooledMinBytes, kPooledMinBytes + 1, kMappedMinBytes - 1,
    kMappedMinBytes, 3 * kHugePageBytes + 12345};

class ScratchArraySizes : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ScratchArraySizes, HoldsEveryElementIsAlignedAndMoves) {
  const std::size_t n = GetParam() / sizeof(std::uint32_t);
  ScratchArray<std::uint32_t> a(n);
  ASSERT_EQ(a.size(), n);
  if (n) {
    EXPECT_EQ(address(a.data()) % alignof(std::max_align_t), 0u);
  }
  if (n * sizeof(std::uint32_t) >= kMappedMinBytes) {
    EXPECT_EQ(address(a.data()) % kHugePageBytes, 0u);
  }
  for (std::size_t i = 0; i < n; ++i) a[i] = pattern(i);
  ScratchArray<std::uint32_t> b(std::move(a));  // ownership moves, the values stay
  EXPECT_EQ(a.data(), nullptr);
  EXPECT_EQ(a.size(), 0u);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(b[i], pattern(i));
  const std::span<std::uint32_t> view = b;  // a contiguous range
  EXPECT_EQ(view.size(), n);
}

INSTANTIATE_TEST_SUITE_P(Sizes, ScratchArraySizes, ::testing::Values(0, 4, 1000, kPooledMinBytes - 4, kPooledMinBytes,
                                                                     kMappedMinBytes - 4, kMappedMinBytes,
                                                                     3 * kHugePageBytes / 4 + 12345));

TEST(AllocateBlock, LivePooledBlocksAreDisjointAndAFreedOneServesItsSizeOnly) {
  constexpr std::size_t kBytes = std::size_t(256) << 10;  // one 256 x 256 float map
  std::vector<unsigned char*> live;
  for (int k = 0; k < 40; ++k) {
    auto* p = static_cast<unsigned char*>(allocateBlock(kBytes));
    for (std::size_t i = 0; i < kBytes; i += 4096) p[i] = static_cast<unsigned char>(k);
    p[kBytes - 1] = static_cast<unsigned char>(k);
    live.push_back(p);
  }
  for (int k = 0; k < 40; ++k) {  // no block was written over by another
    for (std::size_t i = 0; i < kBytes; i += 4096) ASSERT_EQ(live[k][i], static_cast<unsigned char>(k));
    ASSERT_EQ(live[k][kBytes - 1], static_cast<unsigned char>(k));
  }
  unsigned char* last = live.back();
  freeBlock(last, kBytes);
  void* larger = allocateBlock(2 * kBytes);  // another size: not the freed block
  EXPECT_NE(larger, last);
  EXPECT_EQ(allocateBlock(kBytes - 100), last);  // rounds to the same size
  freeBlock(larger, 2 * kBytes);
  for (unsigned char* p : live) freeBlock(p, kBytes);
}

// A freed mapping serves the next block of the same size; its old contents
// may or may not survive (MADV_FREE), so only writing through it is checked.
TEST(AllocateBlock, FreedMappingIsReusedForTheSameSize) {
  const std::size_t n = 3 * kHugePageBytes / sizeof(double);
  const void* first = nullptr;
  {
    ScratchArray<double> a(n);
    first = a.data();
    a[n - 1] = 1.0;
  }
  ScratchArray<double> b(n);
  EXPECT_EQ(b.data(), first);
  b[0] = 2.0;
  b[n - 1] = 3.0;
  EXPECT_EQ(b[0] + b[n - 1], 5.0);
  ScratchArray<double> c(n);  // b still holds that one
  EXPECT_NE(c.data(), b.data());
  ScratchArray<double> d(2 * n);  // another size
  EXPECT_NE(d.data(), first);
}

TEST(AllocateBlock, LargeAndPooledBlocksAreAdvisedForHugePages) {
  if (!kernelHasHugePages()) GTEST_SKIP() << "this kernel has no transparent huge pages";
  for (const std::size_t bytes : {kPooledMinBytes, kMappedMinBytes, 5 * kHugePageBytes + 1}) {
    void* p = allocateBlock(bytes);
    static_cast<char*>(p)[0] = 1;
    const MappingInfo m = mappingOf(p);
    ASSERT_TRUE(m.found) << bytes;
    EXPECT_TRUE(m.flags.count("hg")) << bytes << " bytes: not advised for huge pages";
    freeBlock(p, bytes);
  }
}

// The process's memory on huge pages (kB), -1 where the kernel does not say.
long processHugeKb() {
  std::ifstream in("/proc/self/smaps_rollup");
  for (std::string key; in >> key;) {
    if (key == "AnonHugePages:") {
      long kb = -1;
      in >> kb;
      return kb;
    }
  }
  return -1;
}

// With huge pages turned off for the process (as where the kernel has
// none), every class still allocates, aligns and holds its values, on
// ordinary pages.
TEST(AllocateBlock, WorksWithoutHugePages) {
  if (prctl(PR_SET_THP_DISABLE, 1, 0, 0, 0) != 0) GTEST_SKIP() << "cannot turn huge pages off here";
  const long hugeBefore = processHugeKb();
  for (const std::size_t bytes : kByteSizes) {
    const std::size_t n = bytes / sizeof(std::uint32_t);
    {
      ScratchArray<std::uint32_t> a(n);
      if (bytes >= kMappedMinBytes) {
        EXPECT_EQ(address(a.data()) % kHugePageBytes, 0u);
      }
      for (std::size_t i = 0; i < n; ++i) a[i] = pattern(i);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(a[i], pattern(i)) << bytes;
    }
    BlockArena arena;
    const std::span<std::uint32_t> s = arena.take<std::uint32_t>(n);
    std::iota(s.begin(), s.end(), 7u);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(s[i], 7u + i);
  }
  // A size no other test uses: a fresh mapping, every page of it touched.
  const std::size_t fresh = 7 * kHugePageBytes + 4321;
  ScratchArray<unsigned char> big(fresh);
  for (std::size_t i = 0; i < fresh; i += 4096) big[i] = 1;
  if (hugeBefore >= 0) {
    EXPECT_LE(processHugeKb(), hugeBefore) << "new huge pages although they are off";
  }
  prctl(PR_SET_THP_DISABLE, 0, 0, 0, 0);
}

TEST(BlockArena, TakesDisjointSpansAndReturnsThemWhenItGoes) {
  const std::size_t before = liveBlockBytes();
  std::vector<std::uintptr_t> firstAddresses;
  for (int round = 0; round < 3; ++round) {
    BlockArena arena;
    std::vector<std::span<std::uint32_t>> spans;
    for (const std::size_t bytes : kByteSizes) spans.push_back(arena.take<std::uint32_t>(bytes / 4));
    EXPECT_TRUE(arena.take<double>(0).empty());
    for (std::size_t k = 0; k < spans.size(); ++k)
      for (std::size_t i = 0; i < spans[k].size(); ++i) spans[k][i] = pattern(i + k);
    for (std::size_t k = 0; k < spans.size(); ++k) {
      ASSERT_EQ(spans[k].size(), kByteSizes[k] / 4);
      for (std::size_t i = 0; i < spans[k].size(); ++i) ASSERT_EQ(spans[k][i], pattern(i + k));
    }
    std::size_t taken = 0;
    for (const std::size_t bytes : kByteSizes) taken += bytes / 4 * 4;
    EXPECT_EQ(liveBlockBytes(), before + taken);
    // Pooled and mapped blocks come back: the next arena gets the same ones.
    std::vector<std::uintptr_t> addresses;
    for (std::size_t k = 0; k < spans.size(); ++k)
      if (kByteSizes[k] >= kPooledMinBytes) addresses.push_back(address(spans[k].data()));
    std::sort(addresses.begin(), addresses.end());
    if (round == 0) firstAddresses = addresses;
    EXPECT_EQ(addresses, firstAddresses) << "round " << round;
  }
  EXPECT_EQ(liveBlockBytes(), before);
}

TEST(AllocateBlock, RepeatedUseDoesNotGrow) {
  const std::size_t before = liveBlockBytes();
  std::set<void*> pooled, mapped;
  for (int k = 0; k < 2000; ++k) {
    void* a = allocateBlock(kPooledMinBytes + 12345);
    void* b = allocateBlock(kMappedMinBytes + 12345);
    pooled.insert(a);
    mapped.insert(b);
    freeBlock(b, kMappedMinBytes + 12345);
    freeBlock(a, kPooledMinBytes + 12345);
  }
  EXPECT_EQ(pooled.size(), 1u);
  EXPECT_EQ(mapped.size(), 1u);
  EXPECT_EQ(liveBlockBytes(), before);
}

// Threads allocating and freeing blocks of every class at once, and parallel
// tasks taking from one arena: no block is handed out twice, no value is
// lost, and every byte comes back.
TEST(AllocateBlock, IsThreadSafe) {
  const std::size_t before = liveBlockBytes();
  std::vector<std::thread> threads;
  std::vector<int> failures(8, 0);
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([t, &failures] {
      for (int round = 0; round < 30; ++round) {
        std::vector<std::pair<std::uint32_t*, std::size_t>> held;
        for (std::size_t k = 0; k < kByteSizes.size(); ++k) {
          const std::size_t n = kByteSizes[(k + t + round) % kByteSizes.size()] / 4;
          auto* p = static_cast<std::uint32_t*>(allocateBlock(n * 4));
          for (std::size_t i = 0; i < n; i += 97) p[i] = pattern(i + t);
          held.emplace_back(p, n);
        }
        for (const auto& [p, n] : held) {
          for (std::size_t i = 0; i < n; i += 97) failures[t] += p[i] != pattern(i + t);
          freeBlock(p, n * 4);
        }
      }
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 8; ++t) EXPECT_EQ(failures[t], 0) << "thread " << t;

  {
    BlockArena arena;
    constexpr std::size_t kTasks = 64;
    std::vector<std::span<std::uint32_t>> spans(kTasks);
    parallelFor(kTasks, 1, [&](std::size_t k0, std::size_t k1) {
      for (std::size_t k = k0; k < k1; ++k) {
        spans[k] = arena.take<std::uint32_t>(kByteSizes[k % kByteSizes.size()] / 4);
        for (std::size_t i = 0; i < spans[k].size(); ++i) spans[k][i] = pattern(i + k);
      }
    });
    std::vector<std::pair<std::uintptr_t, std::uintptr_t>> ranges;
    for (std::size_t k = 0; k < kTasks; ++k) {
      for (std::size_t i = 0; i < spans[k].size(); ++i) ASSERT_EQ(spans[k][i], pattern(i + k)) << k;
      ranges.emplace_back(address(spans[k].data()), address(spans[k].data() + spans[k].size()));
    }
    std::sort(ranges.begin(), ranges.end());
    for (std::size_t k = 1; k < ranges.size(); ++k) EXPECT_LE(ranges[k - 1].second, ranges[k].first);
  }
  EXPECT_EQ(liveBlockBytes(), before);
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
                         ::testing::Values(0, 17, (std::size_t(1) << 20) / sizeof(int) + 1,
                                           5 * kHugePageBytes / sizeof(int)));

}  // namespace
}  // namespace silimp
