#include "plotter/path_merge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace silimp {
namespace {

PlotPath reversed(PlotPath p) {
  std::reverse(p.begin(), p.end());
  return p;
}

// How an output path is made of inputs: (input index, drawn backwards) in
// order, found by brute force, each input at most once over all outputs.
struct Piece {
  std::size_t input;
  bool backwards;
};

// Matches inputs (either way round) against out[pos..] by depth-first
// search, each joined to the one before across a gap of at most `tol`. After
// the first piece, a piece's first point is absent from out when it lies
// within 1e-9 of the previous piece's last (the join drops it).
bool decompose(const PlotPath& out, std::size_t pos, const std::vector<PlotPath>& in, double tol,
               std::vector<char>& used, std::vector<Piece>& pieces) {
  if (pos == out.size()) return !pieces.empty();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (used[i] || in[i].empty()) continue;
    const PlotPath& p = in[i];
    for (bool back : {false, true}) {
      auto point = [&](std::size_t k) -> const Vec2& { return back ? p[p.size() - 1 - k] : p[k]; };
      const double gap = pos > 0 ? (point(0) - out[pos - 1]).norm() : 0.0;
      if (gap > tol) continue;
      const std::size_t skip = pos > 0 && gap <= 1e-9 ? 1 : 0;
      if (pos > 0 && skip == p.size()) continue;  // a single point that adds nothing
      const std::size_t n = p.size() - skip;
      if (out.size() - pos < n) continue;
      bool same = true;
      for (std::size_t k = 0; k < n && same; ++k) same = point(skip + k) == out[pos + k];
      if (!same) continue;
      used[i] = 1;
      pieces.push_back({i, back});
      if (decompose(out, pos + n, in, tol, used, pieces)) return true;
      pieces.pop_back();
      used[i] = 0;
    }
  }
  return false;
}

// Checks that `out` (from merging `in`, `joins` joins reported) consists of
// the inputs, each once, joined only across gaps of at most `tol` (the
// decomposition allows no wider gap, so a wider join leaves it no way), and that
// merging stopped only where it had to: two outputs with ends within `tol`
// means the earlier one closed as a loop.
void expectValidMerge(const std::vector<PlotPath>& in, const std::vector<PlotPath>& out, int joins, double tol) {
  ASSERT_EQ(out.size() + std::size_t(joins), in.size());
  std::vector<char> used(in.size(), 0);
  for (std::size_t o = 0; o < out.size(); ++o) {
    if (out[o].empty()) continue;
    std::vector<Piece> pieces;
    ASSERT_TRUE(decompose(out[o], 0, in, tol, used, pieces))
        << "output " << o << " is not a chain of unused inputs with gaps of at most " << tol;
  }
  for (std::size_t i = 0; i < in.size(); ++i)
    if (!in[i].empty()) {
      EXPECT_TRUE(used[i]) << "input " << i << " missing";
    }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].empty()) continue;
    const bool loop = (out[i].front() - out[i].back()).norm() <= tol;
    for (std::size_t j = i + 1; j < out.size(); ++j) {
      if (out[j].empty()) continue;
      for (const Vec2& e : {out[i].front(), out[i].back()})
        for (const Vec2& f : {out[j].front(), out[j].back()})
          if ((e - f).norm() <= tol) {
            EXPECT_TRUE(loop) << "outputs " << i << " and " << j << " could have joined";
          }
    }
  }
}

PlotPath randomWalk(std::mt19937_64& rng, Vec2 at, int points, double step) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  PlotPath p{at};
  for (int k = 1; k < points; ++k) {
    const double a = angle(rng);
    at += step * Vec2(std::cos(a), std::sin(a));
    p.push_back(at);
  }
  return p;
}

TEST(PathMerge, NoToleranceNoMerging) {
  std::vector<PlotPath> paths{{{0, 0}, {1, 0}}, {{1, 0}, {2, 0}}};
  const auto before = paths;
  EXPECT_EQ(mergePaths(paths, 0.0), 0);
  EXPECT_EQ(paths, before);
  EXPECT_EQ(mergePaths(paths, -1.0), 0);
  EXPECT_EQ(paths, before);
}

// A polyline cut into pieces, shuffled, some reversed: one path again, the
// original (or its reverse) point for point.
TEST(PathMerge, CutPolylineMergesBack) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    // A spiral: points 1 mm apart, never nearer each other than the tolerance.
    PlotPath line;
    for (int k = 0; k < 200; ++k) {
      const double t = 0.2 * k;
      line.push_back(Vec2(100, 100) + (5.0 + 0.8 * t) * Vec2(std::cos(t), std::sin(t)));
    }
    std::vector<std::size_t> cuts{0, line.size() - 1};
    std::uniform_int_distribution<std::size_t> at(1, line.size() - 2);
    for (int k = 0; k < 15; ++k) cuts.push_back(at(rng));
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<PlotPath> pieces;
    for (std::size_t k = 1; k < cuts.size(); ++k) {
      PlotPath p(line.begin() + std::ptrdiff_t(cuts[k - 1]), line.begin() + std::ptrdiff_t(cuts[k]) + 1);
      pieces.push_back(rng() % 2 ? reversed(p) : p);
    }
    std::shuffle(pieces.begin(), pieces.end(), rng);
    std::vector<PlotPath> merged = pieces;
    const int joins = mergePaths(merged, 0.05);
    EXPECT_EQ(joins, int(pieces.size()) - 1);
    ASSERT_EQ(merged.size(), 1u);
    EXPECT_TRUE(merged[0] == line || merged[0] == reversed(line)) << "seed " << seed;
    expectValidMerge(pieces, merged, joins, 0.05);
  }
}

TEST(PathMerge, CutLoopMergesIntoOneClosedPath) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    PlotPath loop;
    for (int k = 0; k <= 100; ++k) {
      const double t = 2.0 * M_PI * (k % 100) / 100.0;
      loop.push_back(Vec2(50, 50) + 20.0 * Vec2(std::cos(t), std::sin(t)));
    }
    std::vector<PlotPath> pieces;
    for (std::size_t from = 0; from + 1 < loop.size();) {
      const std::size_t to = std::min(loop.size() - 1, from + 2 + rng() % 15);
      PlotPath p(loop.begin() + std::ptrdiff_t(from), loop.begin() + std::ptrdiff_t(to) + 1);
      pieces.push_back(rng() % 2 ? reversed(p) : p);
      from = to;
    }
    std::shuffle(pieces.begin(), pieces.end(), rng);
    std::vector<PlotPath> merged = pieces;
    const int joins = mergePaths(merged, 0.1);
    ASSERT_EQ(merged.size(), 1u);
    EXPECT_EQ(merged[0].front(), merged[0].back());
    EXPECT_EQ(merged[0].size(), loop.size());  // every point once, the closing one twice
    expectValidMerge(pieces, merged, joins, 0.1);
  }
}

// Three ends at one point: one join there (the lowest path wins the tie), the
// third path left alone; the same whichever way round the paths are.
TEST(PathMerge, JunctionJoinsOnce) {
  const Vec2 x(10, 10);
  const PlotPath a{x, {20, 10}}, b{x, {10, 20}}, c{x, {0, 10}};
  std::vector<PlotPath> paths{a, b, c};
  EXPECT_EQ(mergePaths(paths, 0.1), 1);
  ASSERT_EQ(paths.size(), 2u);
  // Seed a grows at its head (x) into b, the nearest tie's lower path.
  EXPECT_EQ(paths[0], (PlotPath{{10, 20}, x, {20, 10}}));
  EXPECT_EQ(paths[1], c);
  for (int flips = 0; flips < 8; ++flips) {
    std::vector<PlotPath> in{flips & 1 ? reversed(a) : a, flips & 2 ? reversed(b) : b, flips & 4 ? reversed(c) : c};
    std::vector<PlotPath> once = in, twice = in;
    const int joins = mergePaths(once, 0.1);
    EXPECT_EQ(joins, 1);
    EXPECT_EQ(mergePaths(twice, 0.1), 1);
    EXPECT_EQ(once, twice);
    expectValidMerge(in, once, joins, 0.1);
    // a and b are joined, c is alone.
    EXPECT_TRUE(once[1] == in[2]);
  }
}

TEST(PathMerge, ToleranceRespected) {
  const double tol = 0.2;
  for (double gap : {0.99 * tol, 1.01 * tol}) {
    for (double angle : {0.0, 0.7, 2.0}) {
      const Vec2 d(std::cos(angle), std::sin(angle));
      const Vec2 end(30, 40);
      std::vector<PlotPath> paths{{{0, 0}, end}, {end + gap * d, end + gap * d + Vec2(5, -7)}};
      const int joins = mergePaths(paths, tol);
      if (gap < tol) {
        EXPECT_EQ(joins, 1);
        ASSERT_EQ(paths.size(), 1u);
        EXPECT_EQ(paths[0].size(), 4u);  // both touching points kept
      } else {
        EXPECT_EQ(joins, 0);
        EXPECT_EQ(paths.size(), 2u);
      }
    }
  }
}

// Nearest first: of two ends in reach, the nearer wins, whatever the order.
TEST(PathMerge, NearestEndWins) {
  const PlotPath seed{{0, 0}, {10, 0}};
  const PlotPath far{{10.15, 0}, {10.15, 5}}, near{{10.05, 0.0}, {15, 0}};
  for (bool swap : {false, true}) {
    std::vector<PlotPath> paths{seed, swap ? near : far, swap ? far : near};
    EXPECT_EQ(mergePaths(paths, 0.2), 1);
    ASSERT_EQ(paths.size(), 2u);
    EXPECT_EQ(paths[0], (PlotPath{{0, 0}, {10, 0}, {10.05, 0}, {15, 0}}));
    EXPECT_EQ(paths[1], far);
  }
}

// A path whose ends meet stays a loop, even with another end in reach, or
// as near as its own (a spur from its corner).
TEST(PathMerge, ClosedPathStaysLoop) {
  for (const Vec2& spur : {Vec2(0.05, 0), Vec2(0, 0)}) {
    std::vector<PlotPath> paths{{{0, 0}, {5, 0}, {5, 5}, {0, 0}}, {spur, {-5, 0}}};
    const auto before = paths;
    EXPECT_EQ(mergePaths(paths, 0.1), 0);
    EXPECT_EQ(paths, before);
  }
  // An open path with a loop's worth of gap closes too: its ends are nearer
  // each other than the other path's end.
  std::vector<PlotPath> paths{{{0, 0}, {5, 0}, {5, 5}, {0.02, 0}}, {{0.05, 0}, {-5, 0}}};
  EXPECT_EQ(mergePaths(paths, 0.1), 0);
}

TEST(PathMerge, CoincidentPointDroppedNearOneKept) {
  std::vector<PlotPath> paths{{{0, 0}, {1, 0}}, {{1 + 1e-10, 0}, {2, 0}}, {{2.001, 0}, {3, 0}}};
  EXPECT_EQ(mergePaths(paths, 0.01), 2);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0], (PlotPath{{0, 0}, {1, 0}, {2, 0}, {2.001, 0}, {3, 0}}));
}

struct MergeCase {
  std::uint64_t seed;
  int paths;
};

class PathMergeRandom : public ::testing::TestWithParam<MergeCase> {};

// Random paths whose ends snap near shared nodes (junctions of any degree,
// gaps up to 1.2 tolerances), some far from anything, some of zero length.
TEST_P(PathMergeRandom, ValidAndDeterministic) {
  const auto [seed, count] = GetParam();
  const double tol = 0.1;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> page(0.0, 30.0), unit(0.0, 1.0);
  std::vector<Vec2> nodes;
  for (int k = 0; k < std::max(1, count / 3); ++k) nodes.push_back({page(rng), page(rng)});
  auto end = [&]() -> Vec2 {
    if (unit(rng) < 0.2) return {page(rng), page(rng)};
    const double a = 2.0 * M_PI * unit(rng), r = unit(rng) < 0.5 ? 0.0 : 0.6 * tol * unit(rng);
    return nodes[rng() % nodes.size()] + r * Vec2(std::cos(a), std::sin(a));
  };
  std::vector<PlotPath> in;
  for (int k = 0; k < count; ++k) {
    const Vec2 a = end();
    if (unit(rng) < 0.1) {
      in.push_back({a, a});  // zero length
      continue;
    }
    PlotPath p = randomWalk(rng, a, 1 + int(rng() % 4), 1.0);
    p.push_back(end());
    in.push_back(p);
  }
  std::vector<PlotPath> once = in, twice = in;
  const int joins = mergePaths(once, tol);
  EXPECT_EQ(mergePaths(twice, tol), joins);
  EXPECT_EQ(once, twice);
  expectValidMerge(in, once, joins, tol);
  if (count >= 30) {
    EXPECT_GT(joins, count / 5);
  }
  if (count <= 1) {
    EXPECT_EQ(once, in);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, PathMergeRandom,
                         ::testing::Values(MergeCase{1, 0}, MergeCase{2, 1}, MergeCase{3, 2}, MergeCase{4, 5},
                                           MergeCase{5, 30}, MergeCase{6, 100}, MergeCase{7, 100},
                                           MergeCase{8, 400}, MergeCase{9, 1000}),
                         [](const auto& info) {
                           return "seed" + std::to_string(info.param.seed) + "_paths" +
                                  std::to_string(info.param.paths);
                         });

}  // namespace
}  // namespace silimp
