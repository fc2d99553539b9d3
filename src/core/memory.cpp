#include "core/memory.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <new>
#include <unordered_map>

namespace silimp {
namespace {

constexpr std::size_t kSmallPage = 4096;

std::size_t roundUp(std::size_t bytes, std::size_t grain) { return (bytes + grain - 1) / grain * grain; }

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

// A fresh mapping of `len` bytes (a multiple of 2 MiB) on a 2 MiB boundary,
// advised for huge pages: 2 MiB more is mapped and trimmed, so every 2 MiB
// of it can be a huge page whatever address the kernel picks.
void* mapAligned(std::size_t len) {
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

// Large blocks: own mappings. A few freed ones are kept for reuse by a block
// of the same length (repeated builds of one mesh): reuse then costs neither
// faults nor the kernel's zeroing. They are MADV_FREE, so the kernel takes
// their pages back whenever it needs memory.
class Mappings {
 public:
  Mappings() { kept_.reserve(kMax); }  // so that give() never allocates
  void* take(std::size_t len) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (std::size_t i = kept_.size(); i-- > 0;) {  // the latest first: its pages are likelier still there
        if (kept_[i].len != len) continue;
        void* p = kept_[i].p;
        kept_.erase(kept_.begin() + static_cast<std::ptrdiff_t>(i));
        return p;
      }
    }
    return mapAligned(len);
  }
  void give(void* p, std::size_t len) noexcept {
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

// Medium blocks: carved from huge-page arenas and reused by rounded size.
class Pool {
 public:
  // nullptr when the arenas are full (the caller uses operator new).
  void* take(std::size_t len, Mappings& mappings) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = free_.find(len); it != free_.end() && !it->second.empty()) {
      void* p = it->second.back();
      it->second.pop_back();
      return p;
    }
    if (static_cast<std::size_t>(end_ - top_) < len) {  // (no arithmetic on the null top_ of no arena)
      if (arenaBytes_ + kArenaBytes > kMaxArenaBytes) return nullptr;
      // The old arena's tail (smaller than len) stays unused: never touched, so never backed.
      top_ = static_cast<char*>(mappings.take(kArenaBytes));
      end_ = top_ + kArenaBytes;
      arenaBytes_ += kArenaBytes;
      arenas_.push_back({top_, end_});
    }
    void* p = top_;
    top_ += len;
    return p;
  }
  // False when p is not from an arena (it came from operator new).
  bool give(void* p, std::size_t len) {
    std::lock_guard<std::mutex> lock(mutex_);
    const char* c = static_cast<const char*>(p);
    if (std::none_of(arenas_.begin(), arenas_.end(), [&](const Range& r) { return c >= r.a && c < r.b; }))
      return false;
    free_[len].push_back(p);
    return true;
  }

 private:
  static constexpr std::size_t kArenaBytes = std::size_t(32) << 20;
  static constexpr std::size_t kMaxArenaBytes = std::size_t(256) << 20;  // all arenas together
  struct Range {
    const char *a, *b;
  };
  std::mutex mutex_;
  std::unordered_map<std::size_t, std::vector<void*>> free_;  // freed blocks by rounded size
  std::vector<Range> arenas_;
  char *top_ = nullptr, *end_ = nullptr;
  std::size_t arenaBytes_ = 0;
};

struct Memory {
  Mappings mappings;
  Pool pool;
  std::atomic<std::size_t> live{0};
};

// Never destroyed: blocks may be freed during static destruction.
Memory& memory() {
  static Memory* m = new Memory;
  return *m;
}

}  // namespace

void* allocateBlock(std::size_t bytes) {
  Memory& m = memory();
  void* p = nullptr;
  if (bytes >= kMappedMinBytes) {
    p = m.mappings.take(roundUp(bytes, kHugePageBytes));
  } else if (bytes >= kPooledMinBytes) {
    p = m.pool.take(roundUp(bytes, kSmallPage), m.mappings);
  }
  if (!p) p = ::operator new(bytes);
  m.live.fetch_add(bytes, std::memory_order_relaxed);
  return p;
}

void freeBlock(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  Memory& m = memory();
  m.live.fetch_sub(bytes, std::memory_order_relaxed);
  if (bytes >= kMappedMinBytes) {
    m.mappings.give(p, roundUp(bytes, kHugePageBytes));
  } else if (bytes < kPooledMinBytes || !m.pool.give(p, roundUp(bytes, kSmallPage))) {
    ::operator delete(p);
  }
}

std::size_t liveBlockBytes() noexcept { return memory().live.load(std::memory_order_relaxed); }

BlockArena::~BlockArena() {
  for (const Block& b : blocks_) freeBlock(b.p, b.bytes);
}

void* BlockArena::takeBytes(std::size_t bytes) {
  void* p = allocateBlock(bytes);
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    blocks_.push_back({p, bytes});
  } catch (...) {
    freeBlock(p, bytes);
    throw;
  }
  return p;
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

}  // namespace silimp
