#include "importance/quantile.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/parallel.hpp"

namespace silimp {
namespace {

// Non-negative finite floats order like their bit patterns.
constexpr int kHighBins = 1 << 15;  // bits 16..30 (the sign bit is 0)
constexpr int kLowBins = 1 << 16;   // bits 0..15
constexpr std::size_t kMaxChunks = 64;

bool usable(float x, float w) { return std::isfinite(x) && x >= 0.0f && std::isfinite(w) && w > 0.0f; }

// Histograms of `bins` doubles per chunk of groups, summed over the chunks
// in order; key(x) < 0 skips x. A chunk keeps only the bins it touched
// (dense per-chunk arrays would be tens of megabytes of fresh pages for a
// few hundred thousand values); adding the untouched bins' zeros changed
// nothing, so the sums are the dense ones bit for bit.
template <class Key>
std::vector<double> histogram(std::span<const std::span<const float>> values,
                              std::span<const std::span<const float>> weights, int bins, const Key& key) {
  const std::size_t G = values.size();
  const std::size_t grain = std::max<std::size_t>(1, (G + kMaxChunks - 1) / kMaxChunks);
  const std::size_t chunks = (G + grain - 1) / grain;
  std::vector<std::vector<std::pair<int, double>>> per(chunks);
  parallelFor(G, grain, [&](std::size_t g0, std::size_t g1) {
    thread_local std::vector<double> h;
    thread_local std::vector<int> touched;
    h.resize(static_cast<std::size_t>(bins), 0.0);
    touched.clear();
    for (std::size_t g = g0; g < g1; ++g) {  // one chunk (parallelFor's ranges are its grains)
      const std::span<const float> x = values[g], w = weights[g];
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!usable(x[i], w[i])) continue;
        const int k = key(std::bit_cast<std::uint32_t>(x[i]));
        if (k < 0) continue;
        if (h[k] == 0.0) touched.push_back(k);
        h[k] += w[i];
      }
    }
    auto& out = per[g0 / grain];
    out.reserve(touched.size());
    for (int k : touched) {
      out.emplace_back(k, h[k]);
      h[k] = 0.0;
    }
  });
  std::vector<double> total(bins, 0.0);
  for (const auto& chunk : per)
    for (const auto& [k, v] : chunk) total[k] += v;
  return total;
}

}  // namespace

double weightedQuantile(std::span<const std::span<const float>> values, std::span<const std::span<const float>> weights,
                        double q) {
  q = std::clamp(q, 0.0, 1.0);
  const std::vector<double> high =
      histogram(values, weights, kHighBins, [](std::uint32_t b) { return static_cast<int>(b >> 16); });
  double total = 0.0;
  for (double h : high) total += h;
  if (!(total > 0.0)) return 0.0;
  const double target = q * total;
  double below = 0.0;
  int hb = 0;
  for (; hb < kHighBins; ++hb) {
    if (high[hb] > 0.0 && below + high[hb] >= target) break;
    below += high[hb];
  }
  if (hb == kHighBins) {  // rounding left the target just above the sum: the last non-empty bin
    for (hb = kHighBins - 1; hb > 0 && high[hb] == 0.0; --hb) {
    }
    below = total - high[hb];
  }
  const std::uint32_t top = static_cast<std::uint32_t>(hb);
  const std::vector<double> low = histogram(values, weights, kLowBins, [top](std::uint32_t b) {
    return (b >> 16) == top ? static_cast<int>(b & 0xFFFFu) : -1;
  });
  int lb = 0, last = 0;
  for (; lb < kLowBins; ++lb) {
    if (low[lb] == 0.0) continue;
    last = lb;
    below += low[lb];
    if (below >= target) break;
  }
  if (lb == kLowBins) lb = last;
  return static_cast<double>(std::bit_cast<float>((top << 16) | static_cast<std::uint32_t>(lb)));
}

}  // namespace silimp
