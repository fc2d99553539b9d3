// Memory for large working sets: one allocator that picks by size, an owned
// uninitialised scratch array, and a thread-safe owner of result arrays. Plumbing.
//
// The first touch of a fresh 4 KiB page costs a page fault, and faults are
// slow on some systems (virtual machines above all), so a 100 MB working set
// may pay tens of thousands of them; on 2 MiB transparent huge pages it pays
// about fifty. Blocks that are freed are also kept for the next request of
// the same size, so repeated passes fault nothing. Where the kernel offers no
// huge pages, every step falls back silently to ordinary pages.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <mutex>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace silimp {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;
// Smaller blocks come from operator new.
inline constexpr std::size_t kPooledMinBytes = std::size_t(64) << 10;
// Blocks of at least a huge page get a mapping of their own; smaller ones
// would waste most of one, so they share huge-page arenas.
inline constexpr std::size_t kMappedMinBytes = kHugePageBytes;

// Uninitialised storage of `bytes`, aligned for any type, by size:
//  * below kPooledMinBytes: operator new;
//  * below kMappedMinBytes: a block (rounded up to 4 KiB) carved from 32 MiB
//    arenas on huge pages and, once freed, kept for the next request of the
//    same rounded size. The arenas are never returned to the system and are
//    capped at 256 MiB in all; beyond that, blocks come from operator new;
//  * larger: its own 2 MiB-aligned mapping advised for huge pages; the last
//    few freed are kept (MADV_FREE: the kernel may take their pages back) for
//    the next request of the same length.
// Thread-safe. Throws std::bad_alloc. Release with freeBlock(p, bytes), the
// same `bytes`.
void* allocateBlock(std::size_t bytes);
void freeBlock(void* p, std::size_t bytes) noexcept;

// Bytes handed out by allocateBlock and not freed yet (all size classes).
std::size_t liveBlockBytes() noexcept;

// An owned array of n default-initialised T on allocateBlock: for scalars and
// structs of them that leaves the values unset. Scratch inside a .cpp that is
// fully written before it is read (a std::vector would zero it first: a
// wasted pass over fresh pages).
template <class T>
class ScratchArray {
  static_assert(std::is_trivially_destructible_v<T>);
  static_assert(alignof(T) <= alignof(std::max_align_t));

 public:
  ScratchArray() = default;
  explicit ScratchArray(std::size_t n)
      : data_(n ? static_cast<T*>(allocateBlock(n * sizeof(T))) : nullptr), size_(n) {
    std::uninitialized_default_construct_n(data_, n);
  }
  ScratchArray(ScratchArray&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
  ScratchArray& operator=(ScratchArray&& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    return *this;
  }
  ~ScratchArray() {
    if (data_) freeBlock(data_, size_ * sizeof(T));
  }

  T* data() const { return data_; }
  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) const { return data_[i]; }
  T* begin() const { return data_; }
  T* end() const { return data_ + size_; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

// Owns the blocks it hands out, as spans of default-initialised (for scalars:
// unset) elements, and frees them all when it goes: the storage of results
// that views keep alive (importance maps, the depth buffer). Thread-safe, so
// parallel tasks may take from one arena.
class BlockArena {
 public:
  BlockArena() = default;
  BlockArena(const BlockArena&) = delete;
  BlockArena& operator=(const BlockArena&) = delete;
  ~BlockArena();

  template <class T>
  std::span<T> take(std::size_t n) {
    static_assert(std::is_trivially_destructible_v<T>);
    static_assert(alignof(T) <= alignof(std::max_align_t));
    if (n == 0) return {};
    T* p = static_cast<T*>(takeBytes(n * sizeof(T)));
    std::uninitialized_default_construct_n(p, n);
    return {p, n};
  }

 private:
  void* takeBytes(std::size_t bytes);

  struct Block {
    void* p;
    std::size_t bytes;
  };
  std::mutex mutex_;
  std::vector<Block> blocks_;
};

// Asks for huge pages on a block fresh from malloc (std::vector storage not
// yet written; a hint, failures are ignored). Its first 4 KiB page holds the
// allocator's header, so its first 2 MiB is made a huge page at once; it
// could only fault in 4 KiB pages otherwise.
void adviseHugeBlock(void* p, std::size_t bytes) noexcept;

// Gives an empty std::vector room for n elements laid out for huge pages, so
// the resize(n) that follows faults 2 MiB at a time (for outputs that must
// be ordinary vectors). glibc serves a request of at least its mmap
// threshold (at most 32 MiB, however it has adapted) with its own mapping of
// the request plus a 16-byte header rounded up to 4 KiB; asking for at least
// that, a whole number of 2 MiB blocks less one 4 KiB page, makes the mapping
// a multiple of 2 MiB, which Linux (>= 6.7) places on a 2 MiB boundary. The
// capacity beyond n is address space only (never touched, so never backed),
// at most 4x n. When glibc uses its heap instead (a small array after it
// raised its threshold), only the aligned interior of the block gets huge
// pages. Arrays under 1 MiB are reserved as usual.
template <class T>
void reserveHuge(std::vector<T>& v, std::size_t n) {
  constexpr std::size_t kMinBytes = std::size_t(1) << 20;
  const std::size_t bytes = n * sizeof(T);
  if (bytes < kMinBytes || v.capacity() >= n) {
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
