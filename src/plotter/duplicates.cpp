#include "plotter/duplicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "plotter/plane_grid.hpp"

namespace silimp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Ink covers a stretch only when it runs the same way, either direction,
// within 30 degrees: two lines crossing at a steeper angle share no more
// than 2 tolerances / sin 30° of length, and a crossing is not a duplicate.
constexpr double kParallelCos = 0.86602540378443865;

struct Segment {
  Vec2 a, b;
};

// A piece of kept ink with what every lookup of it needs.
struct Kept {
  Segment s;
  Vec2 dir;     // its unit direction
  Vec2 lo, hi;  // its box
};

Kept keptFrom(const Segment& s) { return {s, (s.b - s.a).normalized(), s.a.cwiseMin(s.b), s.a.cwiseMax(s.b)}; }

// The u in [0, len] where p + u·dir (dir of unit length) lies within r of
// segment ab. The capsule around ab is convex, so the line meets it in one
// interval: the hull of where it meets the two end discs and the rectangle
// between them. False when it misses [0, len].
bool capsuleInterval(const Vec2& p, const Vec2& dir, double len, const Segment& s, double r, double& lo, double& hi) {
  double l = kInf, h = -kInf;
  for (const Vec2* c : {&s.a, &s.b}) {
    const Vec2 w = *c - p;
    const double t = w.dot(dir);
    const double q = r * r - (w.squaredNorm() - t * t);
    if (q >= 0.0) {
      const double root = std::sqrt(q);
      l = std::min(l, t - root);
      h = std::max(h, t + root);
    }
  }
  const Vec2 ab = s.b - s.a;
  const double length = ab.norm();
  if (length > 0.0) {
    const Vec2 along = ab / length, across(-along.y(), along.x());
    const Vec2 w = p - s.a;
    double ulo = -kInf, uhi = kInf;
    // Where p + u·dir has its coordinate (w + u·dir)·axis in [lo, hi].
    auto slab = [&](const Vec2& axis, double from, double to) {
      const double w0 = w.dot(axis), dw = dir.dot(axis);
      if (dw == 0.0) return w0 >= from && w0 <= to;
      double u0 = (from - w0) / dw, u1 = (to - w0) / dw;
      if (u0 > u1) std::swap(u0, u1);
      ulo = std::max(ulo, u0);
      uhi = std::min(uhi, u1);
      return true;
    };
    if (slab(along, 0.0, length) && slab(across, -r, r) && ulo <= uhi) {
      l = std::min(l, ulo);
      h = std::max(h, uhi);
    }
  }
  lo = std::max(l, 0.0);
  hi = std::min(h, len);
  return lo <= hi;
}

// One layer path at a time: walks it in short steps, finds exactly where
// kept ink covers it, cuts covered runs longer than the tolerance, and keeps
// the rest as ink for what comes after.
class Remover {
 public:
  Remover(const Vec2& lo, const Vec2& hi, double tolerance, double minCut, double totalLength, std::size_t points)
      : tol_(tolerance),
        minCut_(std::max(tolerance, minCut)),
        // A hair wider than the tolerance, so rounding never leaves a
        // stretch within the tolerance uncut.
        radius_(tolerance * (1.0 + 1e-9)),
        step_(tolerance),
        back_(3.0 * tolerance),
        eps_(1e-9 * tolerance),
        bridge_(kBridge * tolerance),
        block_(kBlockCells * (step_ + 2.0 * radius_)),
        longest_(kJoinCells * (step_ + 2.0 * radius_)),
        // Cells as wide as a step grown by the radius; memory linear in the ink.
        grid_(lo, hi, step_ + 2.0 * radius_, std::size_t(std::min(4.0 * totalLength / step_, 1e8)) + 4096) {
    // While a path is walked its ink is kept step by step (a step at most
    // twice, in two parts), before coalescing shrinks it: this bounds it.
    const std::size_t items = std::size_t(std::min(totalLength / step_, 1e8)) + points;
    kept_.reserve(items);
    grid_.reserve(2 * items);
  }

  const DuplicateRemoval& result() const { return result_; }

  // Appends to `out` what is left of `path`: itself when nothing was cut,
  // else its pieces no shorter than the tolerance, in order.
  // `path` is moved from when it is kept whole.
  void run(PlotPath& path, std::vector<PlotPath>& out) {
    path_ = &path;
    out_ = &out;
    makeSteps();
    // A closed path's end meets its own start, which is far back along the
    // arc but near along the loop: measure "back" around the loop. Once cut,
    // its pieces are open paths, so it is walked again as one.
    const double gap = path.size() >= 2 ? (path.back() - path.front()).norm() : kInf;
    loop_ = gap <= tol_ ? arc_.back() + gap : 0.0;
    const std::size_t keptBefore = kept_.size(), gridBefore = grid_.mark(), outBefore = out.size();
    walk();
    if (loop_ > 0.0 && cutsHere_ > 0) {
      kept_.resize(keptBefore);
      grid_.rollback(gridBefore);
      out.resize(outBefore);
      loop_ = 0.0;
      walk();
    }
    coalesce(keptBefore, gridBefore);
    if (cutsHere_ > 0) {
      double left = 0.0;
      for (std::size_t i = outBefore; i < out.size(); ++i) left += pathLength(out[i]);
      result_.removedMm += pathLength(path) - left;  // (cut, so not moved from)
      result_.cuts += cutsHere_;
    }
  }

 private:
  struct Step {
    Vec2 a, b;
    double s0, s1;       // arc length along the path at a and b
    std::uint32_t side;  // the path's segment it lies on
  };

  // The path's ink was kept step by step, as the walk needs; for the paths
  // after it, steps in a row along one of its segments are one segment (the
  // same capsule), up to a few cells long: fewer, longer pieces to look up.
  void coalesce(std::size_t keptBefore, std::size_t gridBefore) {
    if (kept_.size() - keptBefore < 2) return;
    grid_.rollback(gridBefore);
    std::size_t to = keptBefore;
    for (std::size_t i = keptBefore; i < kept_.size(); ++i) {
      const std::size_t own = i - firstOwn_;
      if (to > keptBefore) {
        const std::size_t last = to - 1 - firstOwn_;
        Segment& s = kept_[to - 1].s;
        if (ownSide_[last] == ownSide_[own] && ownEnd_[last] == ownStart_[own] &&
            (kept_[i].s.b - s.a).norm() <= longest_) {
          s.b = kept_[i].s.b;
          ownEnd_[last] = ownEnd_[own];
          continue;
        }
      }
      ownSide_[to - firstOwn_] = ownSide_[own];
      ownStart_[to - firstOwn_] = ownStart_[own];
      ownEnd_[to - firstOwn_] = ownEnd_[own];
      kept_[to++] = kept_[i];
    }
    kept_.resize(to);
    for (std::size_t i = keptBefore; i < to; ++i) {
      kept_[i] = keptFrom(kept_[i].s);
      grid_.insert(kept_[i].lo, kept_[i].hi, std::uint32_t(i));
    }
  }

  void walk() {
    inPiece_ = true;
    keptEarly_ = false;
    inRun_ = false;
    pieceStart_ = 0.0;
    done_ = 0.0;
    nextInsert_ = 0;
    keptTo_ = 0.0;
    cutsHere_ = 0;
    firstOwn_ = std::uint32_t(kept_.size());
    ownEnd_.clear();
    ownStart_.clear();
    ownSide_.clear();
    blockEnd_ = 0;
    for (std::size_t k = 0; k < steps_.size(); ++k) {
      if (k == blockEnd_) startBlock(k);
      // The path's own ink counts up to 3 tolerances back from the step's
      // end, to the point (a step kept in part): for each point of the step,
      // at most a step sooner than 3 tolerances back, never later. Never into
      // a run of cover still open (a cut may yet start there), so it is the
      // piece's for sure.
      const double ownTo = std::min(steps_[k].s1 - back_, inRun_ ? runStart_ : kInf);
      while (inPiece_ && nextInsert_ < k && keptTo_ < ownTo) {
        const double to = std::min(steps_[nextInsert_].s1, ownTo);
        keepStep(nextInsert_, keptTo_, to);
        keptTo_ = to;
        keptEarly_ = true;
        if (to < steps_[nextInsert_].s1) break;
        ++nextInsert_;
      }
      // Cutting makes the piece before the cut kept ink, which may cover
      // the rest of this step: look again.
      while (true) {
        cover(k);
        if (!advance(k)) break;
      }
    }
    if (inPiece_ && inRun_ && runEnd_ >= arc_.back() - bridge_ && runEnd_ - runStart_ > tol_) {
      ++cutsHere_;  // a duplicate at the path's end, too short to cut in the middle: trimmed
      finishPiece(std::max(runStart_, keptTo_), false);
    } else if (inPiece_) {
      finishPiece(arc_.back(), true);
    }
  }

  // Splits every segment of nonzero length into steps of at most step_
  // (segments of no length are no ink: they cover nothing).
  void makeSteps() {
    const PlotPath& p = *path_;
    steps_.clear();
    arc_.assign(1, 0.0);
    for (std::size_t i = 1; i < p.size(); ++i) {
      const double len = (p[i] - p[i - 1]).norm(), s = arc_.back();
      arc_.push_back(s + len);
      if (!(len > 0.0)) continue;
      const int m = int(std::ceil(len / step_));
      Vec2 a = p[i - 1];
      double s0 = s;
      for (int j = 1; j <= m; ++j) {
        const Vec2 b = j == m ? p[i] : Vec2(p[i - 1] + (p[i] - p[i - 1]) * (double(j) / m));
        const double s1 = j == m ? arc_.back() : s + len * (double(j) / m);
        steps_.push_back({a, b, s0, s1, std::uint32_t(i)});
        a = b;
        s0 = s1;
      }
    }
  }

  // Point of step k at arc length s (within it).
  Vec2 stepPoint(const Step& st, double s) const {
    const double len = st.s1 - st.s0;
    return len > 0.0 ? Vec2(st.a + (st.b - st.a) * ((s - st.s0) / len)) : st.a;
  }

  // Starts a block of steps from step k, about a cell long: near_ = the
  // kept ink within the radius of it. One grid lookup per block, not per
  // step, and the steps then test a short local list.
  void startBlock(std::size_t k) {
    Vec2 lo = steps_[k].a, hi = lo;
    std::size_t e = k;
    for (; e < steps_.size() && (e == k || steps_[e].s1 - steps_[k].s0 <= block_); ++e) {
      lo = lo.cwiseMin(steps_[e].b);
      hi = hi.cwiseMax(steps_[e].b);
    }
    blockEnd_ = e;
    blockLo_ = lo - Vec2::Constant(radius_);
    blockHi_ = hi + Vec2::Constant(radius_);
    near_.clear();
    lastHit_ = 0;
    grid_.queryOnce(
        blockLo_, blockHi_, [&](std::uint32_t id) { return kept_[id].lo; }, [&](std::uint32_t id) { addNear(id); });
  }

  // Adds kept segment `id` to near_ if its box meets the block's.
  void addNear(std::uint32_t id) {
    const Kept& k = kept_[id];
    if ((k.lo.array() > blockHi_.array()).any() || (k.hi.array() < blockLo_.array()).any()) return;
    near_.push_back({k, id >= firstOwn_ ? ownEnd_[id - firstOwn_] : kInf});
  }

  // cover_ = the arc intervals of step k within the radius of kept ink,
  // sorted and disjoint.
  void cover(std::size_t k) {
    const Step& st = steps_[k];
    const double len = st.s1 - st.s0;
    const Vec2 dir = (st.b - st.a) / len;
    const Vec2 lo = st.a.cwiseMin(st.b) - Vec2::Constant(radius_), hi = st.a.cwiseMax(st.b) + Vec2::Constant(radius_);
    // Around a loop, this path's ink near its start lies less than 3
    // tolerances ahead of its end (generous again: a segment counts when
    // any of it is far enough).
    const double ownAfter = loop_ > 0.0 ? st.s0 + back_ - loop_ : -kInf;
    cover_.clear();
    // Most covered steps lie within one kept segment's reach: try the one
    // that covered the last step first, and stop when one covers all that
    // is left of this step.
    const double from = std::max(st.s0, done_) - st.s0;
    for (std::size_t i = 0; i < near_.size(); ++i) {
      const std::size_t j = i == 0 ? lastHit_ : i == lastHit_ ? 0 : i;
      if (j >= near_.size()) continue;
      const Near& n = near_[j];
      if (n.k.lo.x() > hi.x() || n.k.lo.y() > hi.y() || n.k.hi.x() < lo.x() || n.k.hi.y() < lo.y()) continue;
      if (n.ownEnd <= ownAfter) continue;
      if (!(std::abs(dir.dot(n.k.dir)) >= kParallelCos)) continue;
      double u0, u1;
      if (!capsuleInterval(st.a, dir, len, n.k.s, radius_, u0, u1)) continue;
      if (u0 <= from && u1 >= len) {
        lastHit_ = j;
        cover_.assign(1, {st.s0 + u0, st.s1});
        return;
      }
      cover_.push_back({st.s0 + u0, u1 >= len ? st.s1 : st.s0 + u1});
    }
    std::sort(cover_.begin(), cover_.end());
    std::size_t m = 0;
    for (const auto& c : cover_) {
      if (m > 0 && c.first <= cover_[m - 1].second + bridge_)
        cover_[m - 1].second = std::max(cover_[m - 1].second, c.second);
      else
        cover_[m++] = c;
    }
    cover_.resize(m);
  }

  // Feeds cover_ (step k) to the run of covered arc being followed. Returns
  // true when it cut, which changes the kept ink: then cover step k again.
  bool advance(std::size_t k) {
    for (auto [lo, hi] : cover_) {
      if (hi <= done_) continue;
      lo = std::max(lo, done_);
      if (inRun_ && lo <= runEnd_ + bridge_) {
        runEnd_ = std::max(runEnd_, hi);
      } else {
        if (inRun_) endRun(k);
        inRun_ = true;
        runStart_ = lo;
        runEnd_ = hi;
      }
      done_ = runEnd_;
      // A duplicate: cut from the run's start. In the middle of a piece only
      // when it is at least minCut_ long, as a cut there costs a pen lift.
      const bool atStart = runStart_ <= pieceStart_ + eps_;
      if (inPiece_ && runEnd_ - runStart_ > (atStart ? tol_ : minCut_)) {
        ++cutsHere_;
        finishPiece(std::max(runStart_, keptTo_), false);
        inPiece_ = false;
        return true;
      }
    }
    if (inRun_ && runEnd_ < steps_[k].s1 - bridge_) endRun(k);
    done_ = steps_[k].s1;
    return false;
  }

  // The run of covered arc stopped at runEnd_ (in step k, or within a
  // bridge before it, in the step before): after a cut, a new piece begins
  // there.
  void endRun(std::size_t k) {
    inRun_ = false;
    if (!inPiece_) {
      inPiece_ = true;
      keptEarly_ = false;
      pieceStart_ = runEnd_;
      keptTo_ = runEnd_;
      nextInsert_ = k > 0 && runEnd_ < steps_[k].s0 ? k - 1 : k;
    }
  }

  // The current piece ends at arc length `end`. Its ink not yet kept is kept
  // now, and it goes to the output, unless it is a leftover shorter than the
  // tolerance. (Such a leftover has no ink kept early, which takes about 2
  // tolerances of piece, but say so rather than rely on it.)
  void finishPiece(double end, bool last) {
    const double start = pieceStart_;
    if (cutsHere_ == 0 && last) {
      for (; nextInsert_ < steps_.size(); ++nextInsert_) keepStep(nextInsert_, keptTo_, kInf);
      out_->push_back(std::move(*path_));
      return;
    }
    if (end - start < tol_ && !keptEarly_) return;
    for (; nextInsert_ < steps_.size() && steps_[nextInsert_].s0 < end; ++nextInsert_)
      keepStep(nextInsert_, keptTo_, end);
    // The piece: its two (interpolated) ends and the vertices between, with
    // no segment of next to no length (an end that falls on a vertex): it
    // would have no direction to speak of.
    const PlotPath& p = *path_;
    PlotPath piece;
    const auto first = std::upper_bound(arc_.begin(), arc_.end(), start) - arc_.begin();
    const auto past = std::lower_bound(arc_.begin(), arc_.end(), end) - arc_.begin();
    auto add = [&](const Vec2& q) {
      if (piece.empty() || (q - piece.back()).norm() > eps_) piece.push_back(q);
    };
    add(pointAt(start));
    for (auto i = first; i < past; ++i) add(p[std::size_t(i)]);
    const Vec2 tail = pointAt(end);
    if (piece.size() >= 2 && (tail - piece.back()).norm() <= eps_) piece.pop_back();
    piece.push_back(tail);
    out_->push_back(std::move(piece));
  }

  // Point of the path at arc length s.
  Vec2 pointAt(double s) const {
    const PlotPath& p = *path_;
    const std::size_t i = std::size_t(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
    if (i == 0) return p.front();
    if (i >= arc_.size()) return p.back();
    const double len = arc_[i] - arc_[i - 1];
    return len > 0.0 ? Vec2(p[i - 1] + (p[i] - p[i - 1]) * ((s - arc_[i - 1]) / len)) : p[i];
  }

  // Adds the part of step k between arc lengths from and to to the kept ink.
  void keepStep(std::size_t k, double from, double to) {
    const Step& st = steps_[k];
    const double s0 = std::max(st.s0, from), s1 = std::min(st.s1, to);
    if (!(s1 > s0)) return;
    const Segment s{s0 > st.s0 ? stepPoint(st, s0) : st.a, s1 < st.s1 ? stepPoint(st, s1) : st.b};
    const auto id = std::uint32_t(kept_.size());
    kept_.push_back(keptFrom(s));
    ownStart_.push_back(s0);
    ownEnd_.push_back(s1);
    ownSide_.push_back(st.side);
    grid_.insert(kept_.back().lo, kept_.back().hi, id);
    addNear(id);
  }

  struct Near {
    Kept k;
    double ownEnd;  // this path's own ink: arc length at its end; else infinity
  };
  // Block length, in cells: one lookup for two cells of path, a list not
  // much longer than one cell's (measured fastest of 0.5 to 4).
  static constexpr double kBlockCells = 2.0;
  // The longest coalesced piece, in cells.
  static constexpr double kJoinCells = 4.0;
  // Cover runs on across gaps shorter than this, in tolerances: where the
  // ink beside a path turns past 30 degrees its capsule leaves a notch of a
  // few thousandths of a tolerance, which would break a run drawn twice
  // into two runs too short to cut.
  static constexpr double kBridge = 0.05;

  const double tol_, minCut_, radius_, step_, back_, eps_, bridge_, block_, longest_;
  std::vector<Kept> kept_;         // the kept ink, in the order it was kept
  PlaneGrid<std::uint32_t> grid_;  // of kept_
  DuplicateRemoval result_;

  // The path being walked.
  PlotPath* path_ = nullptr;
  std::vector<PlotPath>* out_ = nullptr;
  std::vector<Step> steps_;
  std::vector<double> arc_;  // arc length at each vertex
  std::vector<std::pair<double, double>> cover_;
  std::vector<Near> near_;    // kept ink near the current block
  std::size_t lastHit_ = 0;   // the one of near_ that covered a whole step last
  std::size_t blockEnd_ = 0;  // first step after the current block
  Vec2 blockLo_, blockHi_;    // the block's box grown by the radius
  bool inPiece_ = true;       // false between a cut's start and the end of its run
  bool keptEarly_ = false;    // some of the current piece is kept ink already
  bool inRun_ = false;        // following a run of covered arc [runStart_, runEnd_]
  double runStart_ = 0.0, runEnd_ = 0.0;
  double pieceStart_ = 0.0;     // arc length where the current piece began
  double done_ = 0.0;           // coverage before this arc length is fed already
  std::size_t nextInsert_ = 0;  // first step of the current piece not kept whole yet
  // The current piece is kept ink from its start up to here (its own ink
  // joins 3 tolerances behind the walk): a cut cannot start before it.
  double keptTo_ = 0.0;
  int cutsHere_ = 0;
  double loop_ = 0.0;                      // a closed path: its length around the loop; else 0
  std::uint32_t firstOwn_ = 0;             // kept segments from here on are this path's
  std::vector<double> ownStart_, ownEnd_;  // arc length at the start and end of each of them
  std::vector<std::uint32_t> ownSide_;     // the path's segment each lies on
};

}  // namespace

DuplicateRemoval removeDuplicates(std::vector<PenLayer>& layers, double tolerance, double minCut) {
  if (!(tolerance > 0.0)) return {};
  Vec2 lo = Vec2::Constant(kInf), hi = -lo;
  double total = 0.0;
  std::size_t points = 0;
  for (const PenLayer& layer : layers)
    for (const PlotPath& p : layer.paths) {
      points += p.size();
      for (const Vec2& q : p) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      total += pathLength(p);
    }
  if (!(total > 0.0)) return {};

  // Wider pens first: their ink covers the narrower pens' ink, not back.
  std::vector<std::size_t> order(layers.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return layers[a].pen.widthMm > layers[b].pen.widthMm; });

  Remover remover(lo, hi, tolerance, minCut, total, points);
  for (std::size_t l : order) {
    std::vector<PlotPath> kept;
    kept.reserve(layers[l].paths.size());
    for (PlotPath& p : layers[l].paths) remover.run(p, kept);
    layers[l].paths = std::move(kept);
  }
  return remover.result();
}

}  // namespace silimp
