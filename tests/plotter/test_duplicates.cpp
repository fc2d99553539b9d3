#include "plotter/duplicates.hpp"

#include "duplicate_reference.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace silimp {
namespace {

using test::longestDuplicate;
using test::Sample;
using test::samples;
using test::segmentDistance;

double distanceToInk(const Vec2& p, const std::vector<PenLayer>& layers) {
  double d = 1e300;
  for (const PenLayer& layer : layers)
    for (const PlotPath& q : layer.paths)
      for (std::size_t i = 1; i < q.size(); ++i) d = std::min(d, segmentDistance(p, q[i - 1], q[i]));
  return d;
}

// The longest stretch of input ink farther than tol from every output ink:
// only leftover pieces shorter than tol may go without cover.
double longestLost(const std::vector<PenLayer>& in, const std::vector<PenLayer>& out, double tol) {
  double longest = 0.0;
  for (const PenLayer& layer : in)
    for (const PlotPath& path : layer.paths) {
      double runStart = -1.0;
      for (const Sample& x : samples(path, tol / 10)) {
        if (distanceToInk(x.p, out) <= tol * (1 + 1e-6)) {
          runStart = -1.0;
          continue;
        }
        if (runStart < 0.0) runStart = x.s;
        longest = std::max(longest, x.s - runStart);
      }
    }
  return longest;
}

double inkLength(const std::vector<PenLayer>& layers) {
  double s = 0.0;
  for (const PenLayer& layer : layers)
    for (const PlotPath& p : layer.paths) s += pathLength(p);
  return s;
}

PenLayer layer(double width, std::vector<PlotPath> paths) {
  PenLayer l;
  l.pen.widthMm = width;
  l.paths = std::move(paths);
  return l;
}

PlotPath reversed(PlotPath p) {
  std::reverse(p.begin(), p.end());
  return p;
}

PlotPath shifted(PlotPath p, const Vec2& by) {
  for (Vec2& q : p) q += by;
  return p;
}

// ---- Random drawings full of ink drawn twice.

// A smooth wandering line: `n` points about `step` apart, turning gently.
PlotPath wander(std::mt19937_64& rng, Vec2 at, int n, double step) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double heading = M_PI * unit(rng), turn = 0.0;
  PlotPath p{at};
  for (int k = 1; k < n; ++k) {
    turn = 0.7 * turn + 0.25 * unit(rng);
    heading += turn;
    at += step * Vec2(std::cos(heading), std::sin(heading));
    p.push_back(at);
  }
  return p;
}

std::vector<PenLayer> randomDrawing(std::uint64_t seed, double tol) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> page(0.0, 25.0), unit(0.0, 1.0);
  std::vector<PlotPath> base, all;
  for (int k = 0; k < 8; ++k) base.push_back(wander(rng, {page(rng), page(rng)}, 10 + int(rng() % 30), 0.3));
  all = base;
  for (int k = 0; k < 14; ++k) {
    const PlotPath& b = base[rng() % base.size()];
    const double a = 2 * M_PI * unit(rng);
    const Vec2 side(std::cos(a), std::sin(a));
    switch (rng() % 7) {
      case 0:
        all.push_back(b);
        break;
      case 1:
        all.push_back(reversed(b));
        break;
      case 2:
        all.push_back(shifted(b, 0.5 * tol * side));
        break;
      case 3: {  // part of it, then off on its own
        const std::size_t from = rng() % (b.size() - 2), to = from + 2 + rng() % (b.size() - from - 2);
        PlotPath p(b.begin() + std::ptrdiff_t(from), b.begin() + std::ptrdiff_t(to) + 1);
        const PlotPath tail = wander(rng, p.back(), 8, 0.3);
        p.insert(p.end(), tail.begin() + 1, tail.end());
        all.push_back(rng() % 2 ? reversed(p) : p);
        break;
      }
      case 4: {  // goes out and comes back over itself, a little aside
        PlotPath p = wander(rng, {page(rng), page(rng)}, 12, 0.4);
        const PlotPath back = shifted(reversed(p), 0.3 * tol * side);
        p.insert(p.end(), back.begin(), back.end());
        all.push_back(p);
        break;
      }
      case 5: {  // a copy peeling off slowly, to 3 tol aside
        PlotPath p = b;
        for (std::size_t j = 0; j < p.size(); ++j) p[j] += (3.0 * tol * double(j) / double(p.size())) * side;
        all.push_back(p);
        break;
      }
      default: {  // a closed loop, drawn once more in part
        PlotPath p;
        const Vec2 c(page(rng), page(rng));
        const double r = 1.0 + 3.0 * unit(rng);
        for (int j = 0; j <= 40; ++j) p.push_back(c + r * Vec2(std::cos(j * M_PI / 20), std::sin(j * M_PI / 20)));
        all.push_back(p);
        if (rng() % 2) all.push_back(PlotPath(p.begin() + 5, p.begin() + 25));
      }
    }
  }
  std::shuffle(all.begin(), all.end(), rng);
  // Three pens, two of them of one width.
  std::vector<PenLayer> layers{layer(0.3, {}), layer(0.5, {}), layer(0.3, {})};
  for (PlotPath& p : all) layers[rng() % 3].paths.push_back(std::move(p));
  return layers;
}

class DuplicatesRandom : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(DuplicatesRandom, NoDuplicateLeftUnionKept) {
  const double tol = 0.2;
  const std::vector<PenLayer> in = randomDrawing(GetParam(), tol);
  ASSERT_GT(longestDuplicate(in, tol, tol / 40), 3 * tol);  // there is something to remove
  std::vector<PenLayer> out = in;
  const DuplicateRemoval r = removeDuplicates(out, tol);
  EXPECT_GT(r.cuts, 0);
  EXPECT_LE(longestDuplicate(out, tol, tol / 40), tol);
  EXPECT_LT(longestLost(in, out, tol), tol);
  EXPECT_NEAR(r.removedMm, inkLength(in) - inkLength(out), 1e-6 * inkLength(in));
  for (const PenLayer& l : out)
    for (const PlotPath& p : l.paths) EXPECT_GE(p.size(), 2u);
  // Deterministic.
  std::vector<PenLayer> again = in;
  const DuplicateRemoval r2 = removeDuplicates(again, tol);
  EXPECT_EQ(r2.cuts, r.cuts);
  EXPECT_EQ(r2.removedMm, r.removedMm);
  for (std::size_t l = 0; l < out.size(); ++l) EXPECT_EQ(again[l].paths, out[l].paths);
}

INSTANTIATE_TEST_SUITE_P(Seeds, DuplicatesRandom, ::testing::Range<std::uint64_t>(1, 13));

TEST(Duplicates, ZeroToleranceChangesNothing) {
  std::vector<PenLayer> layers{layer(0.3, {{{0, 0}, {5, 0}}, {{0, 0}, {5, 0}}})};
  const auto before = layers[0].paths;
  const DuplicateRemoval r = removeDuplicates(layers, 0.0);
  EXPECT_EQ(r.cuts, 0);
  EXPECT_EQ(r.removedMm, 0.0);
  EXPECT_EQ(layers[0].paths, before);
}

TEST(Duplicates, ExactAndReversedCopiesGo) {
  const PlotPath a{{0, 0}, {4, 1}, {8, 0}, {9, 5}};
  for (const PlotPath& copy : {a, reversed(a), shifted(a, {0.05, -0.05})}) {
    std::vector<PenLayer> layers{layer(0.3, {a, copy})};
    const DuplicateRemoval r = removeDuplicates(layers, 0.1);
    ASSERT_EQ(layers[0].paths.size(), 1u);
    EXPECT_EQ(layers[0].paths[0], a);
    EXPECT_EQ(r.cuts, 1);
    EXPECT_NEAR(r.removedMm, pathLength(copy), 1e-9);
  }
}

TEST(Duplicates, ParallelLinesTwoTolerancesApartStay) {
  const double tol = 0.15;
  std::vector<PlotPath> lines;
  for (int k = 0; k < 20; ++k) lines.push_back({{0, 2 * tol * k}, {3, 2 * tol * k + 0.001}, {20, 2 * tol * k}});
  // And smooth curves, a circle among them: their own neighbourhood never counts.
  PlotPath circle;
  for (int j = 0; j <= 64; ++j)
    circle.push_back(Vec2(10, -5) + 1.5 * tol * Vec2(std::cos(j * M_PI / 32), std::sin(j * M_PI / 32)));
  lines.push_back(circle);
  std::vector<PenLayer> layers{layer(0.3, lines), layer(0.3, {shifted(lines[3], {0, 20})})};
  const auto before = layers;
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  EXPECT_EQ(r.cuts, 0);
  EXPECT_EQ(r.removedMm, 0.0);
  for (std::size_t l = 0; l < layers.size(); ++l) EXPECT_EQ(layers[l].paths, before[l].paths);
}

// Lines crossing at right angles are not drawn twice, though each passes
// through the other's band: nothing goes.
TEST(Duplicates, CrossingsAreNotDuplicates) {
  const double tol = 0.1;
  std::vector<PlotPath> across, down;
  for (int k = 0; k < 5; ++k) {
    across.push_back({{0, 2.0 + 3 * k}, {20, 2.0 + 3 * k}});
    down.push_back({{1.3 + 4 * k, 0}, {1.3 + 4 * k, 20}});
  }
  std::vector<PenLayer> layers{layer(0.3, across), layer(0.3, down)};
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  EXPECT_EQ(r.cuts, 0);
  EXPECT_EQ(r.removedMm, 0.0);
  EXPECT_EQ(layers[0].paths, across);
  EXPECT_EQ(layers[1].paths, down);
  EXPECT_LE(longestDuplicate(layers, tol, tol / 40), tol);
}

// A line crossing another at 20° (under the 30° of "the same way") runs
// within tol of it over 2 tol / sin 20°: that stretch goes.
TEST(Duplicates, ShallowCrossingLosesItsSharedStretch) {
  const double tol = 0.1, angle = 20 * M_PI / 180;
  const PlotPath a{{0, 0}, {20, 0}};
  const PlotPath b{{10 - 5 * std::cos(angle), -5 * std::sin(angle)}, {10 + 5 * std::cos(angle), 5 * std::sin(angle)}};
  std::vector<PenLayer> layers{layer(0.3, {a, b})};
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  EXPECT_EQ(r.cuts, 1);
  EXPECT_NEAR(r.removedMm, 2 * tol / std::sin(angle), 1e-6);
  ASSERT_EQ(layers[0].paths.size(), 3u);
  EXPECT_LE(longestDuplicate(layers, tol, tol / 40), tol);
}

// A line on a 0.3 mm pen drawn again on a 0.5 mm pen goes from the 0.3 mm
// layer, whichever layer comes first.
TEST(Duplicates, WiderPenKeepsTheLine) {
  const PlotPath line{{0, 0}, {10, 0}, {10, 10}};
  const PlotPath other{{0, 5}, {5, 5}};
  for (bool thinFirst : {true, false}) {
    PenLayer thin = layer(0.3, {other, reversed(line)}), wide = layer(0.5, {line});
    std::vector<PenLayer> layers = thinFirst ? std::vector<PenLayer>{thin, wide} : std::vector<PenLayer>{wide, thin};
    const DuplicateRemoval r = removeDuplicates(layers, 0.1);
    const PenLayer& t = layers[thinFirst ? 0 : 1];
    const PenLayer& w = layers[thinFirst ? 1 : 0];
    EXPECT_EQ(w.paths, std::vector<PlotPath>{line});
    EXPECT_EQ(t.paths, std::vector<PlotPath>{other});
    EXPECT_NEAR(r.removedMm, 20.0, 1e-9);
  }
}

// A path running over the middle of an earlier one is split around it; its
// pieces stay where it was in the layer's order.
TEST(Duplicates, PartialOverlapSplitsInPlace) {
  const double tol = 0.1;
  const PlotPath a{{0, 0}, {10, 0}};
  const PlotPath b{{2, -3}, {3, 0.05}, {7, 0.05}, {8, -3}};
  const PlotPath c{{0, 20}, {5, 20}};
  std::vector<PenLayer> layers{layer(0.3, {a, b, c})};
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  const auto& out = layers[0].paths;
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0], a);
  EXPECT_EQ(out[3], c);
  EXPECT_EQ(r.cuts, 1);
  // The pieces: b up to where it turns to run along a (its steep legs cross
  // a's band, which is no duplicate), and from where it turns away.
  EXPECT_EQ(out[1].front(), b.front());
  EXPECT_EQ(out[2].back(), b.back());
  EXPECT_LT((out[1].back() - Vec2(3, 0.05)).norm(), 1e-9);
  EXPECT_LT((out[2].front() - Vec2(7, 0.05)).norm(), 1e-9);
  EXPECT_NEAR(r.removedMm, pathLength(b) - pathLength(out[1]) - pathLength(out[2]), 1e-9);
  EXPECT_NEAR(r.removedMm, 4.0, 1e-9);
}

// Out and back along the same line: the way back goes, all but what lies
// within 3 tolerances of the turn (along the path) and the leftover rule.
TEST(Duplicates, SelfRetracingPathLosesTheWayBack) {
  const double tol = 0.1;
  const PlotPath p{{0, 0}, {10, 0}, {0, 0.02}};
  std::vector<PenLayer> layers{layer(0.3, {p})};
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  ASSERT_EQ(layers[0].paths.size(), 1u);
  const double kept = pathLength(layers[0].paths[0]);
  EXPECT_GT(kept, 10.0);
  EXPECT_LT(kept, 10.0 + 2 * tol);
  EXPECT_EQ(r.cuts, 1);
  EXPECT_LE(longestDuplicate(layers, tol, tol / 40), tol);
}

// A closed loop is not a duplicate of itself where its end meets its start;
// a copy of it still goes.
TEST(Duplicates, ClosedLoopKeepsItsClosure) {
  const double tol = 0.2;
  const PlotPath triangle{{0, 0}, {10, 0}, {5, 5 * std::sqrt(3.0)}, {0, 0}};
  std::vector<PenLayer> layers{layer(0.3, {triangle, reversed(triangle)})};
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  ASSERT_EQ(layers[0].paths.size(), 1u);
  EXPECT_EQ(layers[0].paths[0], triangle);
  EXPECT_NEAR(r.removedMm, pathLength(triangle), 1e-9);
}

// Once a loop is cut, its pieces are open paths; the last piece's end comes
// back to the first piece's start at 60°, which is a crossing, not a
// duplicate: one cut only.
TEST(Duplicates, CutLoopIsOpen) {
  const double tol = 0.2;
  const PlotPath triangle{{0, 0}, {10, 0}, {5, 5 * std::sqrt(3.0)}, {0, 0}};
  std::vector<PenLayer> layers{layer(0.3, {{{3, 0.05}, {6, 0.05}}, triangle})};
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  EXPECT_EQ(layers[0].paths.size(), 3u);
  EXPECT_EQ(r.cuts, 1);
  EXPECT_LE(longestDuplicate(layers, tol, tol / 40), tol);
}

// With a minimum cut, a stretch drawn twice in a path's middle stays unless
// longer than it (a cut there is a pen lift); at the path's ends it goes.
TEST(Duplicates, MinimumCutSparesShortStretchesInTheMiddle) {
  const double tol = 0.1;
  const PlotPath a{{0, 0}, {3, 0}};
  // Steep legs (62°: crossings), then 3 mm along a.
  const PlotPath middle{{-0.5, 1}, {0, 0.05}, {3, 0.05}, {3.5, 1}};
  const PlotPath end{{-0.5, 1}, {0, 0.05}, {3, 0.05}};
  for (double minCut : {2.0, 4.0}) {
    std::vector<PenLayer> layers{layer(0.3, {a, middle})};
    const DuplicateRemoval r = removeDuplicates(layers, tol, minCut);
    if (minCut < 3.0) {
      EXPECT_EQ(r.cuts, 1);
      EXPECT_EQ(layers[0].paths.size(), 3u);
      EXPECT_NEAR(r.removedMm, 3.0, 1e-6);
    } else {
      EXPECT_EQ(r.cuts, 0);
      EXPECT_EQ(layers[0].paths, (std::vector<PlotPath>{a, middle}));
    }
    std::vector<PenLayer> ends{layer(0.3, {a, end})};
    const DuplicateRemoval e = removeDuplicates(ends, tol, minCut);
    EXPECT_EQ(e.cuts, 1) << minCut;
    ASSERT_EQ(ends[0].paths.size(), 2u);
    EXPECT_NEAR(e.removedMm, 3.0, 1e-6) << minCut;  // trimmed from where it meets a
  }
}

// What is left beside a cut shorter than the tolerance is dropped too.
TEST(Duplicates, ShortLeftoverDropped) {
  const double tol = 0.1;
  const PlotPath a{{0, 0}, {10, 0}};
  const PlotPath b{{1, 0.01}, {10 + 1.6 * tol, 0.01}};  // leaves a's band 0.6 tol before its end
  std::vector<PenLayer> layers{layer(0.3, {a, b})};
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  ASSERT_EQ(layers[0].paths.size(), 1u);
  EXPECT_NEAR(r.removedMm, pathLength(b), 1e-9);
  EXPECT_EQ(r.cuts, 1);
}

// Two short pieces of ink just under the tolerance above a line, a
// micrometre apart along it: each covers 0.068 mm of it, together 0.138 mm
// but for the gap between their capsules. A gap that small is not ink drawn
// once: the line loses the whole stretch (closed forms: the half chord of a
// capsule at height h is sqrt(tol² - h²)).
TEST(Duplicates, CoverRunsAcrossMicrometreGaps) {
  const double tol = 0.1, h = 0.099, c = std::sqrt(tol * tol - h * h);
  const PlotPath a1{{0.3, h}, {0.34, h}};
  const double gap = 0.001, start = 0.34 + c + gap + c;  // a3's capsule begins `gap` after a1's ends
  const PlotPath a3{{start, h}, {0.41, h}};
  const PlotPath b{{-0.5, 0}, {1, 0}};
  std::vector<PenLayer> layers{layer(0.3, {a1, a3, b})};
  const DuplicateRemoval r = removeDuplicates(layers, tol);
  ASSERT_EQ(layers[0].paths.size(), 4u);
  EXPECT_NEAR(r.removedMm, (0.41 + c) - (0.3 - c), 1e-6);
  EXPECT_NEAR(layers[0].paths[2].back().x(), 0.3 - c, 1e-6);
  EXPECT_NEAR(layers[0].paths[3].front().x(), 0.41 + c, 1e-6);
  EXPECT_LE(longestDuplicate(layers, tol, tol / 40), tol);
}

TEST(Duplicates, EmptyAndDegenerateInputs) {
  std::vector<PenLayer> none;
  EXPECT_EQ(removeDuplicates(none, 0.1).cuts, 0);
  std::vector<PenLayer> odd{layer(0.3, {}), layer(0.3, {{}, {{1, 1}}, {{2, 2}, {2, 2}}, {{0, 0}, {0.05, 0}}})};
  const auto before = odd;
  const DuplicateRemoval r = removeDuplicates(odd, 0.1);
  EXPECT_EQ(r.cuts, 0);
  EXPECT_EQ(odd[1].paths, before[1].paths);
}

}  // namespace
}  // namespace silimp
