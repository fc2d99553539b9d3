#include "core/block_pool.hpp"

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <unordered_map>

#include "core/huge_pages.hpp"

namespace silimp {
namespace {

constexpr std::size_t kGrain = 4096;                          // block sizes round up to pages
constexpr std::size_t kArenaBytes = std::size_t(32) << 20;    // one huge-page arena
constexpr std::size_t kMaxArenaBytes = std::size_t(256) << 20;  // all arenas together (then malloc)

std::size_t rounded(std::size_t bytes) { return (bytes + kGrain - 1) / kGrain * kGrain; }

class BlockPool {
 public:
  void* take(std::size_t len) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = free_.find(len); it != free_.end() && !it->second.empty()) {
      void* p = it->second.back();
      it->second.pop_back();
      return p;
    }
    if (len > kArenaBytes) return nullptr;
    if (top_ + len > end_) {
      if (arenaBytes_ + kArenaBytes > kMaxArenaBytes) return nullptr;
      // The arena's tail (smaller than len) is left unused: it was never touched, so never backed.
      top_ = static_cast<char*>(allocateHuge(kArenaBytes));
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
  struct Range {
    const char *a, *b;
  };
  std::mutex mutex_;
  std::unordered_map<std::size_t, std::vector<void*>> free_;  // freed blocks by rounded size
  std::vector<Range> arenas_;
  char *top_ = nullptr, *end_ = nullptr;
  std::size_t arenaBytes_ = 0;
};

// Never destroyed: pooled vectors may be freed during static destruction.
BlockPool& pool() {
  static BlockPool* p = new BlockPool;
  return *p;
}

}  // namespace

void* poolAllocate(std::size_t bytes) {
  if (bytes < kPoolMinBytes) return ::operator new(bytes);
  if (void* p = pool().take(rounded(bytes))) return p;
  return ::operator new(bytes);
}

void poolFree(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kPoolMinBytes || !pool().give(p, rounded(bytes))) ::operator delete(p);
}

}  // namespace silimp
