// A process-wide pool of medium-sized blocks (per-face importance maps), and
// std::vector storage drawn from it that resize() leaves uninitialised.
// No paper section (plumbing): a scene's maps are ~200 blocks of 64 KiB-1 MiB;
// from malloc each one costs fresh-page faults (microseconds per 4 KiB on a VM)
// and a zeroing pass that the map code overwrites anyway.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace silimp {

// Blocks of at least this many bytes come from the pool; smaller ones from operator new.
inline constexpr std::size_t kPoolMinBytes = std::size_t(64) << 10;

// Storage of `bytes` (aligned for any type); release with poolFree(p, bytes),
// the same `bytes`. Pooled blocks are carved from 2 MiB huge-page arenas and,
// once freed, kept for the next request of the same rounded size (they are
// never returned to the system; the arenas are capped, beyond which blocks
// come from operator new). Throws std::bad_alloc.
void* poolAllocate(std::size_t bytes);
void poolFree(void* p, std::size_t bytes) noexcept;

// An allocator over poolAllocate whose value construction (resize, the
// vector(n) constructor) default-initialises: for float that leaves the
// values unset, so callers must write every element they resize into.
template <class T>
struct PoolAllocator {
  using value_type = T;
  PoolAllocator() noexcept = default;
  template <class U>
  PoolAllocator(const PoolAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(poolAllocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { poolFree(p, n * sizeof(T)); }
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    std::construct_at(p, std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const PoolAllocator<U>&) const noexcept {
    return true;
  }
};

// A vector on the pool; resize(n) does not zero (assign(n, 0) does).
template <class T>
using PoolVector = std::vector<T, PoolAllocator<T>>;

}  // namespace silimp
