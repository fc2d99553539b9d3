// plotter/path_order: the result is the input's paths, each as drawn or
// reversed; it is never longer than the input order or the greedy order; it
// is deterministic; it is optimal where the optimum is known (a brute-force
// optimum on tiny inputs, closed forms on a line and on a circle), and on
// random inputs the moves beat greedy by a clear margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "plotter/path_order.hpp"

namespace silimp {
namespace {

using Paths = std::vector<PlotPath>;
using Key = std::vector<std::pair<double, double>>;

// Each path as the lesser of its points and theirs reversed, all sorted: two
// lists are the same paths up to order and direction iff these are equal.
std::vector<Key> canonical(const Paths& paths) {
  std::vector<Key> keys;
  for (const PlotPath& path : paths) {
    Key a, b;
    for (const Vec2& q : path) a.emplace_back(q.x(), q.y());
    b.assign(a.rbegin(), a.rend());
    keys.push_back(std::min(a, b));
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

bool sameOrder(const Paths& a, const Paths& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].size() != b[i].size() || !std::equal(a[i].begin(), a[i].end(), b[i].begin())) return false;
  return true;
}

Paths ordered(Paths paths, const Vec2& home, const OrderOptions& options = {}) {
  orderPaths(paths, home, options);
  return paths;
}

constexpr OrderOptions kGreedyOnly{0, 8};
// Enough moves never to stop on the budget, every other end a neighbour.
constexpr OrderOptions kExhaustive{1'000'000, 1000};

// The shortest pen-up travel over all orders and directions (Held-Karp:
// the best travel to each set drawn and last path's exit end).
double optimum(const Paths& paths, const Vec2& home) {
  const int n = static_cast<int>(paths.size()), all = (1 << n) - 1;
  if (n == 0) return 0.0;
  auto entry = [&](int i, int flip) { return flip ? paths[i].back() : paths[i].front(); };
  auto exit = [&](int i, int flip) { return flip ? paths[i].front() : paths[i].back(); };
  std::vector<double> best(static_cast<std::size_t>(all + 1) * n * 2, std::numeric_limits<double>::infinity());
  auto at = [&](int set, int i, int flip) -> double& {
    return best[(static_cast<std::size_t>(set) * n + i) * 2 + flip];
  };
  for (int i = 0; i < n; ++i)
    for (int flip = 0; flip < 2; ++flip) at(1 << i, i, flip) = (entry(i, flip) - home).norm();
  for (int set = 1; set <= all; ++set)
    for (int i = 0; i < n; ++i)
      for (int flip = 0; flip < 2; ++flip) {
        const double t = at(set, i, flip);
        if (!std::isfinite(t)) continue;
        for (int j = 0; j < n; ++j)
          if (!(set >> j & 1))
            for (int jflip = 0; jflip < 2; ++jflip) {
              double& next = at(set | 1 << j, j, jflip);
              next = std::min(next, t + (entry(j, jflip) - exit(i, flip)).norm());
            }
      }
  double shortest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i)
    for (int flip = 0; flip < 2; ++flip)
      shortest = std::min(shortest, at(all, i, flip) + (home - exit(i, flip)).norm());
  return shortest;
}

// A random walk of 2-10 points from a start anywhere on a 200 x 280 mm page.
PlotPath walk(std::mt19937_64& rng, Vec2 at, double step) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  PlotPath path(2 + rng() % 9);
  for (Vec2& q : path) {
    q = at;
    at += step * Vec2(u(rng), u(rng));
  }
  return path;
}

Vec2 onPage(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Vec2(200.0 * u(rng), 280.0 * u(rng));
}

Paths randomPaths(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Paths paths;
  for (int i = 0; i < n; ++i) paths.push_back(walk(rng, onPage(rng), 2.0));
  return paths;
}

// Inputs of many shapes, with the home the pen starts from.
enum class Shape { Random, Clustered, Identical, ZeroLength, SharedEnd, WithEmpty, HomeOffPage, Gridded };

struct Case {
  std::string name;
  Shape shape;
  int n;
  std::uint64_t seed;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

Paths makePaths(const Case& c) {
  std::mt19937_64 rng(c.seed);
  std::normal_distribution<double> gauss(0.0, 4.0);
  std::vector<Vec2> centres;
  for (int i = 0; i < 5; ++i) centres.push_back(onPage(rng));
  const PlotPath same = walk(rng, onPage(rng), 2.0);
  Paths paths;
  for (int i = 0; i < c.n; ++i) {
    switch (c.shape) {
      case Shape::Random:
      case Shape::HomeOffPage:
        paths.push_back(walk(rng, onPage(rng), 2.0));
        break;
      case Shape::Clustered:
        paths.push_back(walk(rng, centres[rng() % 5] + Vec2(gauss(rng), gauss(rng)), 1.0));
        break;
      case Shape::Identical:
        paths.push_back(same);
        break;
      case Shape::ZeroLength: {
        const Vec2 q = onPage(rng);
        paths.push_back({q, q});
        break;
      }
      case Shape::SharedEnd:
        paths.push_back({Vec2(100, 140), onPage(rng)});
        break;
      case Shape::WithEmpty:
        paths.push_back(rng() % 4 == 0 ? PlotPath{} : walk(rng, onPage(rng), 2.0));
        break;
      case Shape::Gridded: {  // grid points, so many ends coincide and distances tie
        auto node = [&] { return Vec2(10.0 * static_cast<int>(rng() % 20), 10.0 * static_cast<int>(rng() % 28)); };
        paths.push_back({node(), node()});
        break;
      }
    }
  }
  return paths;
}

Vec2 homeOf(const Case& c) { return c.shape == Shape::HomeOffPage ? Vec2(-3000.0, 5000.0) : Vec2::Zero(); }

std::vector<Case> cases() {
  std::vector<Case> all;
  const std::pair<const char*, Shape> shapes[] = {
      {"Random", Shape::Random},           {"Clustered", Shape::Clustered}, {"Identical", Shape::Identical},
      {"ZeroLength", Shape::ZeroLength},   {"SharedEnd", Shape::SharedEnd}, {"WithEmpty", Shape::WithEmpty},
      {"HomeOffPage", Shape::HomeOffPage}, {"Gridded", Shape::Gridded}};
  for (const auto& [name, shape] : shapes)
    for (int n : {0, 1, 2, 3, 7, 50, 500, 3000})
      all.push_back({std::string(name) + "_" + std::to_string(n), shape, n, 1000u + static_cast<std::uint64_t>(n)});
  return all;
}

class OrderPathsCase : public testing::TestWithParam<Case> {};

TEST_P(OrderPathsCase, IsTheSamePathsEachAsDrawnOrReversed) {
  const Paths input = makePaths(GetParam());
  for (const OrderOptions& options : {OrderOptions{}, kGreedyOnly, OrderOptions{1, 8}, OrderOptions{50, 2}}) {
    const Paths out = ordered(input, homeOf(GetParam()), options);
    EXPECT_EQ(canonical(out), canonical(input));
  }
}

TEST_P(OrderPathsCase, NeverLongerThanTheInputOrGreedyOrder) {
  const Paths input = makePaths(GetParam());
  const Vec2 home = homeOf(GetParam());
  const double before = penUpTravel(input, home);
  const double greedy = penUpTravel(ordered(input, home, kGreedyOnly), home);
  EXPECT_LE(greedy, before);
  for (const OrderOptions& options : {OrderOptions{}, OrderOptions{1, 8}, OrderOptions{50, 2}, kExhaustive}) {
    if (GetParam().n > 500 && options.neighbours > 8) continue;  // all pairs: quadratic
    const double after = penUpTravel(ordered(input, home, options), home);
    EXPECT_LE(after, before);
    EXPECT_LE(after, greedy);
  }
}

TEST_P(OrderPathsCase, Deterministic) {
  const Paths input = makePaths(GetParam());
  const Vec2 home = homeOf(GetParam());
  EXPECT_TRUE(sameOrder(ordered(input, home), ordered(input, home)));
}

INSTANTIATE_TEST_SUITE_P(Shapes, OrderPathsCase, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& i) { return i.param.name; });

TEST(OrderPaths, OnePathKeepsItsTravel) {
  const Paths one = randomPaths(1, 5);
  const Paths out = ordered(one, Vec2(3, 4));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(canonical(out), canonical(one));
  EXPECT_DOUBLE_EQ(penUpTravel(out, Vec2(3, 4)), penUpTravel(one, Vec2(3, 4)));
}

TEST(OrderPaths, NonFiniteInputIsLeftAsItIs) {
  Paths paths = randomPaths(20, 6);
  paths[7][0].x() = std::numeric_limits<double>::quiet_NaN();
  const Paths out = ordered(paths, Vec2::Zero());
  ASSERT_EQ(out.size(), paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = 0; j < paths[i].size(); ++j)
      EXPECT_TRUE(out[i][j] == paths[i][j] || (i == 7 && j == 0)) << i << " " << j;
  EXPECT_TRUE(std::isnan(out[7][0].x()));
}

// Tiny random inputs against the brute-force optimum. No bound on a local
// optimum's ratio holds in general, so the bounds are generous ones: 2-opt
// and Or-opt local optima are on average within a few percent of optimal on
// random inputs, closer on tiny ones, while greedy alone is often 30-50% off
// on these (so a broken improvement step fails here).
TEST(OrderPaths, TinyInputsAreNearTheOptimum) {
  double sumRatio = 0.0;
  int count = 0;
  for (int n = 1; n <= 7; ++n)
    for (int seed = 0; seed < 60; ++seed) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(100 * n + seed));
      Paths paths;
      for (int i = 0; i < n; ++i) paths.push_back(walk(rng, onPage(rng), seed % 2 ? 30.0 : 2.0));
      const Vec2 home = onPage(rng);
      const double best = optimum(paths, home);
      for (const OrderOptions& options : {OrderOptions{}, kExhaustive}) {
        const double t = penUpTravel(ordered(paths, home, options), home);
        EXPECT_GE(t, best - 1e-9) << "n " << n << " seed " << seed;  // nothing beats the optimum
        EXPECT_LE(t, 1.25 * best) << "n " << n << " seed " << seed;
        sumRatio += t / best;
        ++count;
      }
    }
  EXPECT_LE(sumRatio / count, 1.02);
}

// Exhaustive options end in a 2-opt local optimum: every end's neighbour list
// holds every other end, and an improving 2-opt move is found from one of its
// ends (if neither new edge at e nor at pf were shorter than the edge it
// replaces there, the move could not gain), so the last pass would find it.
// For points (zero-length paths) in convex position, a tour with crossing
// edges is improved by 2-opt, and the one without is the convex polygon:
// optimal.
TEST(OrderPaths, DotsOnACircleGetTheirPolygon) {
  for (int n : {3, 5, 7, 12, 40, 300}) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(n));
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
    std::vector<double> angles(n + 1);  // the last is home's
    for (double& a : angles) a = angle(rng);
    auto point = [](double a) { return Vec2(100.0 + 80.0 * std::cos(a), 140.0 + 80.0 * std::sin(a)); };
    Paths dots;
    for (int i = 0; i < n; ++i) dots.push_back({point(angles[i]), point(angles[i])});
    const Vec2 home = point(angles[n]);
    std::sort(angles.begin(), angles.end());
    double perimeter = 0.0;
    for (int i = 0; i <= n; ++i) perimeter += (point(angles[(i + 1) % (n + 1)]) - point(angles[i])).norm();
    const double t = penUpTravel(ordered(dots, home, kExhaustive), home);
    EXPECT_NEAR(t, perimeter, 1e-9) << n;
    if (n <= 7) {
      EXPECT_NEAR(optimum(dots, home), perimeter, 1e-9) << n;
    }
  }
}

// With home, three points make three distinct cycles, each one 2-opt move
// from the others: the 2-opt local optimum is the optimum.
TEST(OrderPaths, ThreeDotsGetTheOptimum) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    std::mt19937_64 rng(seed);
    Paths dots;
    for (int i = 0; i < 3; ++i) {
      const Vec2 q = onPage(rng);
      dots.push_back({q, q});
    }
    const Vec2 home = onPage(rng);
    EXPECT_NEAR(penUpTravel(ordered(dots, home, kExhaustive), home), optimum(dots, home), 1e-9) << seed;
  }
}

// Points on a line, home among them: a tour longer than twice their span
// crosses some gap at least four times, twice the same way; those two edges
// overlap, and the 2-opt move uncrossing them gains twice the overlap. So the
// local optimum is the optimum, twice the span. Greedy zig-zags here (the
// points alternate sides of home, farther each time).
TEST(OrderPaths, DotsOnALineGetTwiceTheirSpan) {
  Paths zigzag;
  for (double x : {1.0, -3.0, 9.0, -27.0, 81.0, -243.0}) zigzag.push_back({Vec2(x, 5.0), Vec2(x, 5.0)});
  const Vec2 origin(0.0, 5.0);
  EXPECT_GT(penUpTravel(ordered(zigzag, origin, kGreedyOnly), origin), 2.0 * 324.0 + 1.0);
  EXPECT_NEAR(penUpTravel(ordered(zigzag, origin, kExhaustive), origin), 2.0 * 324.0, 1e-9);
  EXPECT_NEAR(optimum(zigzag, origin), 2.0 * 324.0, 1e-9);

  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 200.0);
    Paths dots;
    double lo = 100.0, hi = 100.0;  // home at x = 100
    for (int i = 0; i < 30; ++i) {
      const Vec2 q(u(rng), 7.0);
      lo = std::min(lo, q.x());
      hi = std::max(hi, q.x());
      dots.push_back({q, q});
    }
    EXPECT_NEAR(penUpTravel(ordered(dots, Vec2(100.0, 7.0), kExhaustive), Vec2(100.0, 7.0)), 2.0 * (hi - lo), 1e-9);
  }
}

// Disjoint segments along a line, shuffled and some reversed, home on the line
// before them all: the pen must reach the far end X and come back, and draws
// a length L of that, so travel >= 2 X - L; drawing them in order does that.
TEST(OrderPaths, SegmentsAlongALineMeetTheClosedForm) {
  for (int n : {1, 4, 1000}) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(77 + n));
    std::uniform_real_distribution<double> u(10.0, 190.0);
    std::vector<double> cuts(2 * n);
    for (double& x : cuts) x = u(rng);
    std::sort(cuts.begin(), cuts.end());
    Paths paths;
    double drawn = 0.0;
    for (int i = 0; i < n; ++i) {
      const double a = cuts[2 * i], b = cuts[2 * i + 1];
      drawn += b - a;
      PlotPath path{Vec2(a, 50.0), Vec2(0.5 * (a + b), 50.0), Vec2(b, 50.0)};
      if (rng() % 2) std::reverse(path.begin(), path.end());
      paths.push_back(path);
    }
    std::shuffle(paths.begin(), paths.end(), rng);
    const Vec2 home(0.0, 50.0);
    const double closedForm = 2.0 * cuts.back() - drawn;
    EXPECT_NEAR(penUpTravel(ordered(paths, home), home), closedForm, 1e-9) << n;
    // Greedy alone gets there too: from each segment's end the next one's
    // near end is the nearest end left.
    EXPECT_NEAR(penUpTravel(ordered(paths, home, kGreedyOnly), home), closedForm, 1e-9) << n;
    if (n <= 4) {
      EXPECT_NEAR(optimum(paths, home), closedForm, 1e-9) << n;
    }
  }
}

// An input already in the best order stays as it is: greedy zig-zags on these
// points (as above), so even without moves the input order is the shorter.
TEST(OrderPaths, KeepsAShorterInputOrder) {
  Paths best;
  for (double x : {-243.0, -27.0, -3.0, 1.0, 9.0, 81.0}) best.push_back({Vec2(x, 0.0), Vec2(x, 0.0)});
  const Vec2 home(0.0, 0.0);
  EXPECT_TRUE(sameOrder(ordered(best, home, kGreedyOnly), best));
  EXPECT_TRUE(sameOrder(ordered(best, home), best));
}

// 2-opt and Or-opt beat greedy clearly on random pages: measured 16-21%
// shorter than greedy (uniform and clustered, 2000 paths, seeds 1-10);
// greedy's long jumps back to paths it passed by are what the moves remove.
// 10% leaves room for harmless changes to move order or tie-breaking.
TEST(OrderPaths, MovesBeatGreedyOnRandomPages) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (Shape shape : {Shape::Random, Shape::Clustered}) {
      const Paths input = makePaths({"", shape, 2000, seed});
      const Vec2 home = Vec2::Zero();
      const double greedy = penUpTravel(ordered(input, home, kGreedyOnly), home);
      const double moved = penUpTravel(ordered(input, home), home);
      EXPECT_LE(moved, 0.90 * greedy) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace silimp
