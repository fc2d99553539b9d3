#include "core/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <mutex>
#include <new>
#include <vector>

namespace silimp {

namespace {

constexpr std::uintptr_t kSmallPage = 4096;

std::size_t mappedBytes(std::size_t bytes) { return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes; }

// A few freed mappings kept for reuse by an allocation of the same length
// (repeated builds of one mesh): reuse then costs neither faults nor the
// kernel's zeroing. They are MADV_FREE, so the kernel takes their pages back
// whenever it needs memory, and the scratch they serve is uninitialised anyway.
class FreedMappings {
 public:
  void* take(std::size_t len) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < kept_.size(); ++i) {
      if (kept_[i].len != len) continue;
      void* p = kept_[i].p;
      kept_.erase(kept_.begin() + static_cast<std::ptrdiff_t>(i));
      return p;
    }
    return nullptr;
  }
  void give(void* p, std::size_t len) {
#ifdef MADV_FREE
    if (madvise(p, len, MADV_FREE) == 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (kept_.size() == kMax) {  // the oldest goes
        munmap(kept_.front().p, kept_.front().len);
        kept_.erase(kept_.begin());
      }
      kept_.push_back({p, len});
      return;
    }
#endif
    munmap(p, len);
  }

 private:
  static constexpr std::size_t kMax = 8;
  struct Mapping {
    void* p;
    std::size_t len;
  };
  std::mutex mutex_;
  std::vector<Mapping> kept_;
};

// Never destroyed: HugeArrays may be freed during static destruction.
FreedMappings& freedMappings() {
  static FreedMappings* m = new FreedMappings;
  return *m;
}

}  // namespace

void adviseHugePages(void* p, std::size_t bytes) noexcept {
#ifdef MADV_HUGEPAGE
  if (!p || bytes == 0) return;
  const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p) & ~(kSmallPage - 1);
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + bytes + kSmallPage - 1) & ~(kSmallPage - 1);
  (void)madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);  // a hint: EINVAL without THP is fine
#else
  (void)p;
  (void)bytes;
#endif
}

void adviseHugeBlock(void* p, std::size_t bytes) noexcept {
  adviseHugePages(p, bytes);
#if defined(MADV_HUGEPAGE) && defined(__linux__)
  // The allocator has written its header on the block's first 4 KiB page, so
  // the first 2 MiB would fault 4 KiB at a time: collapse it into a huge page
  // now (Linux >= 6.1; elsewhere the call fails and nothing changes).
  constexpr int kMadvCollapse = 25;  // MADV_COLLAPSE, not in older headers
  const std::uintptr_t head = reinterpret_cast<std::uintptr_t>(p) & ~(std::uintptr_t(kHugePageBytes) - 1);
  if (head + kHugePageBytes <= reinterpret_cast<std::uintptr_t>(p) + bytes)
    (void)madvise(reinterpret_cast<void*>(head), kHugePageBytes, kMadvCollapse);
#endif
}

void* allocateHuge(std::size_t bytes) {
  if (bytes < kHugeArrayMinBytes) return ::operator new(bytes);
  // Map 2 MiB more than needed and trim to a 2 MiB boundary, so every block
  // of the array is a whole huge page whatever address the kernel picks.
  const std::size_t len = mappedBytes(bytes);
  if (void* kept = freedMappings().take(len)) return kept;
  void* raw = mmap(nullptr, len + kHugePageBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const std::uintptr_t r = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t start = (r + kHugePageBytes - 1) & ~(std::uintptr_t(kHugePageBytes) - 1);
  if (start > r) munmap(raw, start - r);
  const std::uintptr_t end = start + len, rawEnd = r + len + kHugePageBytes;
  if (rawEnd > end) munmap(reinterpret_cast<void*>(end), rawEnd - end);
  void* p = reinterpret_cast<void*>(start);
  adviseHugePages(p, len);
  return p;
}

void freeHuge(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kHugeArrayMinBytes) {
    ::operator delete(p);
    return;
  }
  freedMappings().give(p, mappedBytes(bytes));
}

}  // namespace silimp
