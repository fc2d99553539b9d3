#include "core/parallel.hpp"

#include <algorithm>

#if defined(__SANITIZE_THREAD__)
#include <atomic>
#include <thread>
#include <vector>
#else
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#endif

namespace silimp {

#if defined(__SANITIZE_THREAD__)
// ThreadSanitizer builds (scripts/tsan.sh): oneTBB's library is not
// instrumented, so ThreadSanitizer cannot see its scheduler's hand-offs and
// reports them as races. These builds run the same chunks on std::threads
// instead, whose start and join it sees: what it reports is then a race
// between the loop bodies, which is what the run is for.
namespace {
std::atomic<int> gThreadLimit{0};
}

struct ThreadLimit::Impl {
  int previous = 0;
};

ThreadLimit::ThreadLimit(int n) : impl_(std::make_unique<Impl>()) {
  impl_->previous = gThreadLimit.exchange(n > 0 ? n : 0);
}

ThreadLimit::~ThreadLimit() { gThreadLimit.store(impl_->previous); }

namespace {
void runChunks(std::size_t chunks, const std::function<void(std::size_t)>& chunk) {
  const int limit = gThreadLimit.load();
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min(chunks, limit > 0 ? static_cast<std::size_t>(limit) : cores);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t c; (c = next.fetch_add(1)) < chunks;) chunk(c);
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < workers; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
}
}  // namespace
#else
struct ThreadLimit::Impl {
  std::unique_ptr<tbb::global_control> control;
};

ThreadLimit::ThreadLimit(int n) : impl_(std::make_unique<Impl>()) {
  if (n > 0)
    impl_->control = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(n));
}

ThreadLimit::~ThreadLimit() = default;

namespace {
void runChunks(std::size_t chunks, const std::function<void(std::size_t)>& chunk) {
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) { chunk(c); });
}
}  // namespace
#endif

void parallelFor(std::size_t n, std::size_t grain,
                 const std::function<void(std::size_t, std::size_t)>& body) {
  if (n == 0) return;
  if (grain == 0) grain = 1;
  const std::size_t chunks = (n + grain - 1) / grain;
  if (chunks == 1) {
    body(0, n);
    return;
  }
  runChunks(chunks, [&](std::size_t c) {
    const std::size_t b = c * grain;
    body(b, std::min(n, b + grain));
  });
}

}  // namespace silimp
