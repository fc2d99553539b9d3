// Large scratch and output arrays on 2 MiB transparent huge pages.
// No paper section (plumbing): a first touch of a 4 KiB page costs microseconds
// on a VM, so a 100 MB working set pays tens of thousands of faults; on 2 MiB
// pages it pays ~50. Every step falls back silently to ordinary pages.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace silimp {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;
// Smaller arrays would waste most of a huge page: they use ordinary memory.
inline constexpr std::size_t kHugeArrayMinBytes = std::size_t(1) << 20;

// Uninitialised storage of `bytes`: its own 2 MiB-aligned mapping advised for
// huge pages when at least kHugeArrayMinBytes, else operator new. Throws
// std::bad_alloc. Release with freeHuge(p, bytes), the same `bytes`; the last
// few mappings freed are kept (MADV_FREE, reclaimable by the kernel) for the
// next allocation of the same size.
void* allocateHuge(std::size_t bytes);
void freeHuge(void* p, std::size_t bytes) noexcept;

// Asks for huge pages on the pages of [p, p + bytes) (a hint: failures are
// ignored). Only 2 MiB blocks that lie wholly in one mapping can use them.
void adviseHugePages(void* p, std::size_t bytes) noexcept;

// adviseHugePages for a block fresh from malloc (std::vector storage not yet
// written), whose first 4 KiB page holds the allocator's header; that first
// 2 MiB is made a huge page at once, else it could only fault in 4 KiB pages.
void adviseHugeBlock(void* p, std::size_t bytes) noexcept;

// An owned array of n default-initialised T: for ints, structs of them and
// Eigen vectors that leaves the values unset (scratch that every user fully
// overwrites; a std::vector would zero it first: a wasted pass).
template <class T>
class HugeArray {
  static_assert(std::is_trivially_destructible_v<T>);

 public:
  HugeArray() = default;
  explicit HugeArray(std::size_t n)
      : data_(n ? static_cast<T*>(allocateHuge(n * sizeof(T))) : nullptr), size_(n) {
    std::uninitialized_default_construct_n(data_, n);
  }
  HugeArray(HugeArray&& o) noexcept : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  HugeArray& operator=(HugeArray&& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    return *this;
  }
  ~HugeArray() {
    if (!data_) return;
    std::destroy_n(data_, size_);
    freeHuge(data_, size_ * sizeof(T));
  }

  T* get() const { return data_; }
  T& operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return size_; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

// Gives an empty std::vector room for n elements laid out for huge pages, so
// the resize(n) that follows faults 2 MiB at a time. glibc serves a request
// of at least its mmap threshold (at most 32 MiB, however it has adapted)
// with its own mapping of the request plus a 16-byte header rounded up to
// 4 KiB; asking for at least that, a whole number of 2 MiB blocks less one
// 4 KiB page, makes the mapping a multiple of 2 MiB, which Linux (>= 6.7)
// places on a 2 MiB boundary. The capacity beyond n is address space only
// (never touched, so never backed), at most 4x n. When glibc uses its heap
// instead (a small array after it raised its threshold), only the aligned
// interior of the block gets huge pages.
template <class T>
void reserveHuge(std::vector<T>& v, std::size_t n) {
  const std::size_t bytes = n * sizeof(T);
  if (bytes < kHugeArrayMinBytes || v.capacity() >= n) {
    v.reserve(n);
    return;
  }
  // At most 4x the array in address space (strict-overcommit systems count it).
  constexpr std::size_t kGlibcMmapThresholdMax = std::size_t(32) << 20;
  const std::size_t wanted = std::max(bytes, std::min(kGlibcMmapThresholdMax, 4 * bytes)) + 4096;
  const std::size_t mapped = (wanted + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  v.reserve((mapped - 4096) / sizeof(T));
  adviseHugeBlock(v.data(), v.capacity() * sizeof(T));
}

// reserveHuge, then resize (value-initialised, as std::vector::resize).
template <class T>
void resizeHuge(std::vector<T>& v, std::size_t n) {
  reserveHuge(v, n);
  v.resize(n);
}

}  // namespace silimp
