#include "core/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace silimp {

namespace {

constexpr std::uintptr_t kSmallPage = 4096;

std::size_t mappedBytes(std::size_t bytes) { return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes; }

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

void* allocateHuge(std::size_t bytes) {
  if (bytes < kHugeArrayMinBytes) return ::operator new(bytes);
  // Map 2 MiB more than needed and trim to a 2 MiB boundary, so every block
  // of the array is a whole huge page whatever address the kernel picks.
  const std::size_t len = mappedBytes(bytes);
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
  munmap(p, mappedBytes(bytes));
}

}  // namespace silimp
