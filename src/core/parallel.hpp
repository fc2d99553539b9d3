// Thread control and deterministic parallel loops (oneTBB). Work is split into
// chunks that depend only on the input size; callers write each chunk's
// results to its own slots (and combine them in index order), so output does
// not depend on the number of threads. Plumbing.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace silimp {

// Limits oneTBB to n threads while alive (n <= 0: all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int n);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Calls body(begin, end) on disjoint chunks covering [0, n), possibly in
// parallel. Chunk boundaries depend only on n and grain.
void parallelFor(std::size_t n, std::size_t grain,
                 const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace silimp
