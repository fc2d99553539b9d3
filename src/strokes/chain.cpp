#include "strokes/chain.hpp"

#include <algorithm>

namespace silimp {

std::vector<Chain> chainSegments(int pointCount, std::span<const std::pair<int, int>> segments) {
  // Canonical, duplicate-free segment list (a < b), then CSR adjacency.
  std::vector<std::pair<int, int>> seg;
  seg.reserve(segments.size());
  for (auto [a, b] : segments) {
    if (a == b || a < 0 || b < 0 || a >= pointCount || b >= pointCount) continue;
    seg.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(seg.begin(), seg.end());
  seg.erase(std::unique(seg.begin(), seg.end()), seg.end());

  std::vector<int> start(pointCount + 1, 0);
  for (auto [a, b] : seg) {
    ++start[a + 1];
    ++start[b + 1];
  }
  for (int i = 0; i < pointCount; ++i) start[i + 1] += start[i];
  std::vector<int> adj(start[pointCount]), adjSeg(start[pointCount]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int s = 0; s < static_cast<int>(seg.size()); ++s) {
    const auto [a, b] = seg[s];
    adj[fill[a]] = b, adjSeg[fill[a]++] = s;
    adj[fill[b]] = a, adjSeg[fill[b]++] = s;
  }
  // Neighbours in increasing order (segments are sorted, so a's list is
  // sorted by b, but b's list mixes; sort each small list).
  for (int p = 0; p < pointCount; ++p) {
    std::vector<std::pair<int, int>> nb;
    for (int k = start[p]; k < start[p + 1]; ++k) nb.emplace_back(adj[k], adjSeg[k]);
    std::sort(nb.begin(), nb.end());
    for (int k = start[p]; k < start[p + 1]; ++k) adj[k] = nb[k - start[p]].first, adjSeg[k] = nb[k - start[p]].second;
  }
  auto degree = [&](int p) { return start[p + 1] - start[p]; };

  std::vector<char> used(seg.size(), 0);
  std::vector<Chain> out;
  // Walks from p along segment slot k until a point whose degree is not 2
  // (or, for loops, back to the start).
  auto walk = [&](int p, int k) {
    Chain c{p};
    for (;;) {
      used[adjSeg[k]] = 1;
      const int q = adj[k];
      c.push_back(q);
      if (degree(q) != 2 || q == c.front()) break;
      int next = -1;
      for (int j = start[q]; j < start[q + 1]; ++j)
        if (!used[adjSeg[j]]) next = j;
      if (next < 0) break;
      k = next;
    }
    return c;
  };
  for (int p = 0; p < pointCount; ++p) {
    if (degree(p) == 2) continue;
    for (int k = start[p]; k < start[p + 1]; ++k)
      if (!used[adjSeg[k]]) out.push_back(walk(p, k));
  }
  for (int p = 0; p < pointCount; ++p)
    for (int k = start[p]; k < start[p + 1]; ++k)
      if (!used[adjSeg[k]]) out.push_back(walk(p, k));
  return out;
}

}  // namespace silimp
