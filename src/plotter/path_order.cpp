#include "plotter/path_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace silimp {
namespace {

// Moves must gain more than this (mm): rounding noise is no gain, and it keeps
// the improvement loop from cycling on equal-length orders.
constexpr double kEps = 1e-9;
constexpr int kMaxSegment = 3;  // Or-opt moves runs of up to this many paths

// Path i has ends 2i (its first point) and 2i + 1 (its last). A visit is the
// end a path is entered at: 2i as drawn, 2i + 1 reversed.
using Visits = std::vector<int>;

// Same sum in the same order as penUpTravel, so the two agree to the bit.
double travel(const std::vector<Vec2>& p, const Visits& visits, const Vec2& home) {
  double s = 0.0;
  Vec2 at = home;
  for (int e : visits) {
    s += (p[e] - at).norm();
    at = p[e ^ 1];
  }
  return s + (home - at).norm();
}

// The k nearest candidates offered, by (squared distance, end): the end index
// breaks ties, so equal distances never depend on the order of offers.
class Nearest {
 public:
  explicit Nearest(int k) : k_(k), d2_(static_cast<std::size_t>(k) + 1), end_(static_cast<std::size_t>(k) + 1) {}
  void clear() {
    size_ = 0;
    worst_ = std::numeric_limits<double>::infinity();
  }
  void offer(double d2, int e) {
    int i = size_;
    if (i < k_) {
      ++size_;
    } else {
      if (i == 0 || !before(d2, e, i - 1)) return;
      --i;  // drops the worst
    }
    for (; i > 0 && before(d2, e, i - 1); --i) {
      d2_[i] = d2_[i - 1];
      end_[i] = end_[i - 1];
    }
    d2_[i] = d2;
    end_[i] = e;
    if (size_ == k_) worst_ = d2_[k_ - 1];
  }
  double worst() const { return worst_; }  // infinite until full
  int size() const { return size_; }
  int operator[](int i) const { return end_[i]; }

 private:
  bool before(double d2, int e, int i) const { return d2 < d2_[i] || (d2 == d2_[i] && e < end_[i]); }

  int k_, size_ = 0;
  double worst_ = std::numeric_limits<double>::infinity();
  std::vector<double> d2_;
  std::vector<int> end_;
};

// A uniform grid over the ends 0 .. count-1, about two per cell. Each cell's
// ends are a range of one array (with their points, for a cache-friendly
// scan), its live ones first, so removing one is a swap.
class EndGrid {
 public:
  EndGrid(const std::vector<Vec2>& p, int count) {
    Vec2 lo = p[0], hi = p[0];
    for (int e = 1; e < count; ++e) {
      lo = lo.cwiseMin(p[e]);
      hi = hi.cwiseMax(p[e]);
    }
    double w = hi.x() - lo.x(), h = hi.y() - lo.y();
    if (!std::isfinite(w) || !std::isfinite(h)) w = h = 0.0;  // one cell; still correct, only slow
    const double cells = std::max(1.0, count / 2.0);
    // The second term keeps a thin extent (paths along a line) from getting
    // far more cells than ends.
    cell_ = std::max(std::sqrt(w * h / cells), std::max(w, h) / cells);
    if (!(cell_ > 0.0)) cell_ = 1.0;  // every end at one point
    inv_ = 1.0 / cell_;
    x0_ = lo.x();
    y0_ = lo.y();
    gx_ = static_cast<int>(std::min(cells, w * inv_)) + 1;
    gy_ = static_cast<int>(std::min(cells, h * inv_)) + 1;

    cells_.assign(static_cast<std::size_t>(gx_) * gy_, {0, 0});
    cellOf_.resize(count);
    for (int e = 0; e < count; ++e) ++cells_[cellOf_[e] = cellAt(p[e])].end;
    for (int c = 0, start = 0; c < static_cast<int>(cells_.size()); ++c) {
      cells_[c].begin = start;
      start += cells_[c].end;
      cells_[c].end = cells_[c].begin;
    }
    ends_.resize(count);
    points_.resize(count);
    slot_.resize(count);
    for (int e = 0; e < count; ++e) {
      const int k = cells_[cellOf_[e]].end++;
      slot_[e] = k;
      ends_[k] = e;
      points_[k] = p[e];
    }
  }

  void remove(int e) {
    removed_ = true;
    const int k = slot_[e], last = --cells_[cellOf_[e]].end;
    const int other = ends_[last];
    std::swap(ends_[k], ends_[last]);
    std::swap(points_[k], points_[last]);
    slot_[other] = k;
    slot_[e] = last;
  }

  // Offers the live ends nearest q, except those of path `skip`, until `near`
  // is full and no end not yet offered can be nearer than its worst.
  void search(const Vec2& q, int skip, Nearest& near) const {
    const int cx = axis((q.x() - x0_) * inv_, gx_), cy = axis((q.y() - y0_) * inv_, gy_);
    // The cells x0 .. x1 of row y; their ranges are one while no end is removed.
    auto scan = [&](int y, int x0, int x1) {
      const Cell* row = &cells_[static_cast<std::size_t>(y) * gx_];
      for (int x = x0; x <= x1; x = removed_ ? x + 1 : x1 + 1) {
        for (int k = row[x].begin, end = removed_ ? row[x].end : row[x1].end; k < end; ++k) {
          const double d2 = (points_[k] - q).squaredNorm();
          if (d2 <= near.worst() && (ends_[k] >> 1) != skip) near.offer(d2, ends_[k]);
        }
      }
    };
    constexpr double kNone = std::numeric_limits<double>::infinity();
    for (int r = 0;; ++r) {
      // Ring r: the cells at Chebyshev distance r from q's cell, clipped.
      const int x0 = std::max(cx - r, 0), x1 = std::min(cx + r, gx_ - 1);
      for (int y = std::max(cy - r, 0); y <= std::min(cy + r, gy_ - 1); ++y) {
        if (y == cy - r || y == cy + r) {
          scan(y, x0, x1);
        } else {
          if (cx - r >= 0) scan(y, cx - r, cx - r);
          if (r > 0 && cx + r < gx_) scan(y, cx + r, cx + r);
        }
      }
      // Ends not scanned lie beyond a side of the scanned square that is not
      // the grid's edge.
      double reach = kNone;
      if (cx - r > 0) reach = std::min(reach, q.x() - (x0_ + (cx - r) * cell_));
      if (cx + r < gx_ - 1) reach = std::min(reach, x0_ + (cx + r + 1) * cell_ - q.x());
      if (cy - r > 0) reach = std::min(reach, q.y() - (y0_ + (cy - r) * cell_));
      if (cy + r < gy_ - 1) reach = std::min(reach, y0_ + (cy + r + 1) * cell_ - q.y());
      if (reach == kNone) return;
      reach = std::max(reach, 0.0);  // q a rounding error outside its cell
      if (near.worst() < reach * reach) return;
    }
  }

 private:
  static int axis(double t, int g) { return t >= g - 1 ? g - 1 : t > 0 ? static_cast<int>(t) : 0; }
  int cellAt(const Vec2& q) const { return axis((q.y() - y0_) * inv_, gy_) * gx_ + axis((q.x() - x0_) * inv_, gx_); }

  double x0_ = 0, y0_ = 0, cell_ = 1, inv_ = 1;
  int gx_ = 1, gy_ = 1;
  struct Cell {
    int begin, end;  // its live ends: ends_[begin .. end)
  };
  std::vector<Cell> cells_;
  bool removed_ = false;
  std::vector<int> ends_, slot_, cellOf_;  // slot_[e]: where e is in ends_
  std::vector<Vec2> points_;               // points_[k]: end ends_[k]'s point
};

// Each end's k nearest ends of other paths, nearest first: list[k e ..
// k e + count[e]]. Ends 2n and 2n + 1 are home's.
struct Neighbours {
  int k = 0;
  std::vector<int> list, count;
  int begin(int e) const { return k * e; }
  int end(int e) const { return k * e + count[e]; }
};

Neighbours neighbours(const std::vector<Vec2>& p, const EndGrid& grid, int n, int k) {
  Neighbours nb;
  nb.k = k;
  nb.list.resize(static_cast<std::size_t>(2 * n + 2) * k);
  nb.count.resize(2 * n + 2);
  const int home = 2 * n;
  Nearest near(k);
  auto keep = [&](int e) {
    nb.count[e] = near.size();
    for (int i = 0; i < near.size(); ++i) nb.list[nb.begin(e) + i] = near[i];
  };
  for (int e = 0; e < 2 * n; ++e) {
    near.clear();
    // Home is outside the grid (it may lie off the page): offered directly.
    const double dh = (p[home] - p[e]).squaredNorm();
    near.offer(dh, home);
    near.offer(dh, home + 1);
    grid.search(p[e], e >> 1, near);
    keep(e);
  }
  near.clear();
  for (int e = 0; e < 2 * n; ++e) near.offer((p[e] - p[home]).squaredNorm(), e);
  keep(home);
  keep(home + 1);
  return nb;
}

// Greedy nearest neighbour: from the pen's position, the nearest end of a
// path not yet drawn (its far end: the path reversed).
Visits greedy(const std::vector<Vec2>& p, EndGrid& grid, int n) {
  Visits visits;
  visits.reserve(n);
  const Vec2& home = p[2 * n];
  int e = 0;  // from home by brute force: home may lie outside the grid
  for (int f = 1; f < 2 * n; ++f)
    if ((p[f] - home).squaredNorm() < (p[e] - home).squaredNorm()) e = f;
  Nearest near(1);
  for (;;) {
    visits.push_back(e);
    grid.remove(e);
    grid.remove(e ^ 1);
    if (static_cast<int>(visits.size()) == n) return visits;
    near.clear();
    grid.search(p[e ^ 1], -1, near);
    e = near[0];
  }
}

// The cycle home -> paths -> home: nodes 0 .. m-1, home the last, a path of
// length zero at home (on a cycle its place does not matter, so no move needs
// a special case for it). Node v is entered at end 2v + flipped(v). With a
// plain array, reversing a run costs O(m), and on 10^5 paths the long 2-opt
// reversals would dominate; so the cycle is a chain of blocks of about
// sqrt(m) nodes, each a range of one array with a reversed bit, and a long
// reversal splits the blocks at its two ends and turns the whole blocks
// between: O(sqrt(m)).
class Tour {
 public:
  explicit Tour(const Visits& visits) : m_(static_cast<int>(visits.size()) + 1) {
    blockSize_ = std::max(8, static_cast<int>(std::sqrt(static_cast<double>(m_))));
    maxBlocks_ = 3 * (m_ / blockSize_) + 8;
    blocks_.reserve(maxBlocks_ + 2);
    chain_.reserve(maxBlocks_ + 2);
    nodes_.reserve(m_);
    nodes_.push_back(m_ - 1);
    node_.resize(m_);
    for (int e : visits) {
      nodes_.push_back(e >> 1);
      node_[e >> 1].flip = e & 1;
    }
    build();
  }

  int size() const { return m_; }
  bool flipped(int v) const { return node_[v].flip != blocks_[node_[v].block].reversed; }
  int succ(int v) const { return step(v, 1); }
  int pred(int v) const { return step(v, -1); }

  // Reverses the run from a forward to c, flipping each node: or the rest
  // of the cycle if shorter, the same cycle travelled the other way.
  void reverse(int a, int c) {
    int len = wrap(pos(c) - pos(a)) + 1;
    if (2 * len > m_) {
      const int rest = succ(c);
      c = pred(a);
      a = rest;
      len = m_ - len;
    }
    if (len == 0) return;
    if (node_[a].block == node_[c].block && pos(a) <= pos(c)) {  // within one block
      const int i = std::min(node_[a].slot, node_[c].slot), j = std::max(node_[a].slot, node_[c].slot);
      std::reverse(nodes_.begin() + i, nodes_.begin() + j + 1);
      for (int k = i; k <= j; ++k) {
        node_[nodes_[k]].slot = k;
        node_[nodes_[k]].flip ^= true;
      }
      return;
    }
    splitBefore(a);
    splitBefore(succ(c));  // not a: the run is at most half the cycle
    const int blocks = static_cast<int>(chain_.size());
    int i = blocks_[node_[a].block].rank, j = blocks_[node_[c].block].rank;
    for (int t = 0, count = (j - i + blocks) % blocks + 1; t < count; ++t) {
      if (t < count / 2) std::swap(chain_[i], chain_[j]);
      blocks_[chain_[i]].reversed ^= true;
      i = i + 1 == blocks ? 0 : i + 1;
      j = j == 0 ? blocks - 1 : j - 1;
    }
    if (blocks > maxBlocks_)
      build();  // splits leave many small blocks
    else
      renumber(0);
  }

  // The nodes from home on, as visits.
  Visits visits() const {
    Visits out;
    out.reserve(m_ - 1);
    for (int v = succ(m_ - 1); v != m_ - 1; v = succ(v)) out.push_back(2 * v + flipped(v));
    return out;
  }

 private:
  struct Block {
    int begin, end;  // its nodes: nodes_[begin .. end), in cycle order unless reversed
    bool reversed;
    int rank, start;  // its place in chain_, its first node's in the cycle
  };

  int wrap(int k) const { return k < 0 ? k + m_ : k >= m_ ? k - m_ : k; }
  int pos(int v) const {
    const Block& b = blocks_[node_[v].block];
    return b.start + (b.reversed ? b.end - 1 - node_[v].slot : node_[v].slot - b.begin);
  }
  int step(int v, int dir) const {
    const Block& b = blocks_[node_[v].block];
    const int i = node_[v].slot + (b.reversed ? -dir : dir);
    if (i >= b.begin && i < b.end) return nodes_[i];
    const int blocks = static_cast<int>(chain_.size());
    const Block& next = blocks_[chain_[(b.rank + dir + blocks) % blocks]];
    return nodes_[(dir > 0) != next.reversed ? next.begin : next.end - 1];
  }

  // Lays the nodes out in cycle order again, in blocks of blockSize_.
  void build() {
    if (!chain_.empty()) {
      std::vector<int> order;
      order.reserve(m_);
      for (int id : chain_) {
        const Block& b = blocks_[id];
        if (!b.reversed) {
          order.insert(order.end(), nodes_.begin() + b.begin, nodes_.begin() + b.end);
          continue;
        }
        for (int k = b.end; k-- > b.begin;) {
          node_[nodes_[k]].flip ^= true;
          order.push_back(nodes_[k]);
        }
      }
      nodes_.swap(order);
    }
    blocks_.clear();
    chain_.clear();
    for (int k = 0; k < m_; k += blockSize_) {
      const int id = static_cast<int>(blocks_.size());
      blocks_.push_back({k, std::min(k + blockSize_, m_), false, 0, 0});
      chain_.push_back(id);
      for (int i = k; i < blocks_.back().end; ++i) {
        node_[nodes_[i]].block = id;
        node_[nodes_[i]].slot = i;
      }
    }
    renumber(0);
  }

  // Ranks and starts of the blocks from chain_[from] on.
  void renumber(int from) {
    int start = from > 0 ? blocks_[chain_[from - 1]].start + size(blocks_[chain_[from - 1]]) : 0;
    for (int r = from; r < static_cast<int>(chain_.size()); ++r) {
      Block& b = blocks_[chain_[r]];
      b.rank = r;
      b.start = start;
      start += size(b);
    }
  }
  static int size(const Block& b) { return b.end - b.begin; }

  // Splits v's block so that v comes first in it (in cycle order). The
  // smaller part becomes the new block.
  void splitBefore(int v) {
    Block& b = blocks_[node_[v].block];
    // Parts [begin, cut) and [cut, end): v is the first, in cycle order, of
    // the one that comes second.
    const int cut = b.reversed ? node_[v].slot + 1 : node_[v].slot;
    if (cut == b.begin || cut == b.end) return;
    const bool lowMoves = cut - b.begin < b.end - cut;
    Block part{lowMoves ? b.begin : cut, lowMoves ? cut : b.end, b.reversed, 0, 0};
    (lowMoves ? b.begin : b.end) = cut;
    const int newId = static_cast<int>(blocks_.size());
    for (int i = part.begin; i < part.end; ++i) node_[nodes_[i]].block = newId;
    // In cycle order the low part comes first, unless the block is reversed.
    const int at = b.rank + (lowMoves == b.reversed ? 1 : 0);
    blocks_.push_back(part);  // b is invalid from here
    chain_.insert(chain_.begin() + at, newId);
    renumber(at);
  }

  int m_, blockSize_, maxBlocks_;
  std::vector<Block> blocks_;
  std::vector<int> chain_;  // blocks in cycle order
  std::vector<int> nodes_;  // the blocks' nodes
  struct Node {
    int block = 0, slot = 0;  // its block, its place in nodes_
    bool flip = false;        // relative to its block
  };
  std::vector<Node> node_;  // one struct: a look-up is one cache miss, not three
};

// 2-opt and Or-opt moves on the tour, found from neighbour lists.
class Improver {
 public:
  Improver(const std::vector<Vec2>& p, const Neighbours& nb, const Visits& start, std::int64_t budget)
      : p_(p), nb_(nb), tour_(start), m_(tour_.size()), budget_(budget) {}

  // Don't-look bits as a FIFO of nodes to look at: every node, then the nodes
  // at the edges a move changed, until none is left. A 2-opt move that would
  // gain but splits the cycle is set aside: a reversal elsewhere can make it
  // valid without touching its nodes, so they are looked at again then. When
  // neither finds more, every node again (a move can still gain unnoticed,
  // e.g. where f's edge changed but not e's); ends after a pass in which
  // nothing improved: a local optimum of the moves tried.
  Visits run() {
    queue_.assign(m_, 0);
    queued_.assign(m_, 0);
    for (bool improved = true; improved && evaluated_ < budget_;) {
      improved = false;
      for (int v = 0; v < m_; ++v) touch(v);
      while (size_ > 0 && evaluated_ < budget_) {
        while (size_ > 0 && evaluated_ < budget_) {
          const int v = queue_[head_];
          head_ = head_ + 1 == m_ ? 0 : head_ + 1;
          --size_;
          queued_[v] = 0;
          while (improveFrom(2 * v) || improveFrom(2 * v + 1)) improved = true;
        }
        std::sort(aside_.begin(), aside_.end());
        aside_.erase(std::unique(aside_.begin(), aside_.end()), aside_.end());
        std::erase_if(aside_, [&](const std::pair<int, int>& move) {
          if (isExit(move.first) != isExit(move.second)) return false;
          touch(move.first >> 1);
          return true;
        });
      }
      aside_.clear();  // the next pass finds those still gaining
    }
    return tour_.visits();
  }

 private:
  int entry(int v) const { return 2 * v + tour_.flipped(v); }
  int exit(int v) const { return 2 * v + 1 - tour_.flipped(v); }
  bool isExit(int e) const { return (e & 1) != tour_.flipped(e >> 1); }
  // The end across e's travel edge: the next node's entry, or the previous exit.
  int partner(int e) const { return isExit(e) ? entry(tour_.succ(e >> 1)) : exit(tour_.pred(e >> 1)); }
  double d(int a, int b) const { return (p_[a] - p_[b]).norm(); }

  void touch(int v) {
    if (queued_[v]) return;
    queued_[v] = 1;
    queue_[(head_ + size_++) % m_] = v;
  }

  // Travel edges (e, partner e) and (f, partner f) become (e, f) and (partner
  // e, partner f): e and f must be both exits or both entries, else that
  // would split the cycle in two.
  void twoOpt(int e, int f) {
    if (isExit(e))
      tour_.reverse(tour_.succ(e >> 1), f >> 1);
    else
      tour_.reverse(e >> 1, tour_.pred(f >> 1));
  }

  // The first improving move that adds travel edge (e, f) for a neighbour f,
  // applied. Every such move removes e's edge, so f must be nearer than that.
  bool improveFrom(int e) {
    const bool ex = isExit(e);
    const int pe = partner(e);
    const double g = d(e, pe);
    for (int j = nb_.begin(e); j < nb_.end(e); ++j) {
      const int f = nb_.list[j];
      const double ef = d(e, f);
      if (ef >= g - kEps) return false;
      const int pf = partner(f);
      const double fpf = d(f, pf);

      // 2-opt: edges (e, pe), (f, pf) become (e, f), (pe, pf).
      if (evaluated_++ >= budget_) return false;
      if (ef + d(pe, pf) - g - fpf < -kEps) {
        if (isExit(f) != ex) {
          aside_.emplace_back(e, f);
        } else {
          twoOpt(e, f);
          for (int t : {e, pe, f, pf}) touch(t >> 1);
          return true;
        }
      }

      // Or-opt: the run of k nodes that starts at e's node and leads away
      // from e, to its far end r, leaves (pe and r's partner pr joined) and
      // goes into f's edge, e next to f and r next to pf.
      for (int k = 1, r = e ^ 1; k <= kMaxSegment && k + 2 <= m_; ++k, r = partner(r) ^ 1) {
        if ((r >> 1) == (f >> 1) || (r >> 1) == (pf >> 1)) break;  // f's edge touches the run, and every longer one
        if (evaluated_++ >= budget_) return false;
        const int pr = partner(r);
        if (d(pe, pr) - g - d(r, pr) - fpf + ef + d(r, pf) < -kEps) {
          // As 2-opt moves: e next to f (the run turned first if need be),
          // then pe next to pr.
          if (isExit(e) != isExit(f)) twoOpt(pe, r);
          if (isExit(e) == isExit(f))
            twoOpt(e, f);
          else
            twoOpt(r, pf);
          twoOpt(pe, pr);
          for (int t : {e, r, pe, pr, f, pf}) touch(t >> 1);
          return true;
        }
      }
    }
    return false;
  }

  const std::vector<Vec2>& p_;
  const Neighbours& nb_;
  Tour tour_;
  const int m_;
  const std::int64_t budget_;
  std::int64_t evaluated_ = 0;
  std::vector<int> queue_;  // a ring of size_ nodes from head_
  std::vector<std::uint8_t> queued_;
  int head_ = 0, size_ = 0;
  std::vector<std::pair<int, int>> aside_;  // (e, f): 2-opt moves that gain but split the cycle
};

// The start improved. The paths are renumbered in the start's order first
// (entered at their even end), so that paths near on the page are mostly
// near in memory too: the moves then mostly hit the cache.
Visits improve(const std::vector<Vec2>& p, const Visits& start, int k, std::int64_t budget) {
  const int n = static_cast<int>(start.size());
  std::vector<Vec2> q(2 * n + 2);
  Visits identity(n);
  for (int i = 0; i < n; ++i) {
    q[2 * i] = p[start[i]];
    q[2 * i + 1] = p[start[i] ^ 1];
    identity[i] = 2 * i;
  }
  q[2 * n] = q[2 * n + 1] = p[2 * n];
  const Neighbours nb = neighbours(q, EndGrid(q, 2 * n), n, k);
  Visits visits = Improver(q, nb, identity, budget).run();
  for (int& e : visits) e = start[e >> 1] ^ (e & 1);
  return visits;
}

}  // namespace

void orderPaths(std::vector<PlotPath>& paths, const Vec2& home, const OrderOptions& options) {
  // Empty paths add no travel (penUpTravel skips them): they go last.
  std::vector<int> source;
  for (std::size_t i = 0; i < paths.size(); ++i)
    if (!paths[i].empty()) source.push_back(static_cast<int>(i));
  const int n = static_cast<int>(source.size());
  if (n == 0) return;

  std::vector<Vec2> p(2 * n + 2);
  for (int i = 0; i < n; ++i) {
    p[2 * i] = paths[source[i]].front();
    p[2 * i + 1] = paths[source[i]].back();
  }
  p[2 * n] = p[2 * n + 1] = home;
  for (const Vec2& q : p)
    if (!q.allFinite()) return;  // no travel to shorten

  Visits input(n);
  for (int i = 0; i < n; ++i) input[i] = 2 * i;
  const double inputTravel = travel(p, input, home);

  const int k = std::clamp(options.neighbours, 0, 2 * n);  // 2n: all other ends, home's too
  const std::int64_t perPath = std::max<std::int64_t>(options.movesPerPath, 0);
  const std::int64_t budget =
      perPath > std::numeric_limits<std::int64_t>::max() / n ? std::numeric_limits<std::int64_t>::max() : perPath * n;

  EndGrid grid(p, 2 * n);
  Visits best = greedy(p, grid, n);
  double bestTravel = travel(p, best, home);
  // Improve the shorter start: an order already optimised stays a candidate.
  if (inputTravel < bestTravel) {
    best = input;
    bestTravel = inputTravel;
  }
  if (budget > 0 && k > 0) {
    Visits improved = improve(p, best, k, budget);
    const double t = travel(p, improved, home);
    if (t < bestTravel) {
      best = std::move(improved);
      bestTravel = t;
    }
  }
  if (bestTravel >= inputTravel) return;  // the input order is as short: keep it

  std::vector<PlotPath> out;
  out.reserve(paths.size());
  for (int e : best) {
    out.push_back(std::move(paths[source[e >> 1]]));
    if (e & 1) std::reverse(out.back().begin(), out.back().end());
  }
  out.resize(paths.size());  // the empty paths
  paths = std::move(out);
}

}  // namespace silimp
