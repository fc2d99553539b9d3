// Pen passes against the rule of docs/plotting.md worked out by hand: the
// number and offsets of passes for a stroke of constant width, where the
// outer passes of a tapered stroke end (the taper's smoothstep solved by
// bisection), dash lengths, and clipping against dense sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "plotter/pen_passes.hpp"

namespace silimp::test {
namespace {

// 1 mm per pixel on a 1 m page, so widths in pixels are millimetres.
PageFit unitFit() {
  PageFit f;
  f.widthMm = f.heightMm = 1000;
  f.scale = 1;
  f.pictureMm = Vec2(1000, 1000);
  return f;
}

// A straight piece from (100, 500) to (200, 500) with n vertices, importance 1.
std::vector<StrokePiece> straightPiece(int n, bool visible = true) {
  StrokePiece p;
  p.stroke = 0;
  p.visible = visible;
  for (int i = 0; i < n; ++i) {
    const double t = double(i) / (n - 1);
    StrokeVertex v;
    v.importance = 1.0f;
    v.tone = 1.0f;
    p.points.push_back(v);
    p.screen.push_back({100 + 100 * t, 500, 1});
    p.arc.push_back(t);
  }
  return {p};
}

std::vector<Stroke> oneStroke(StrokeKind k) {
  Stroke s;
  s.kind = k;
  return {s};
}

class ConstantWidth : public ::testing::TestWithParam<double> {};

TEST_P(ConstantWidth, PassCountAndOffsetsFollowTheRule) {
  const double w = GetParam(), pen = 0.5;  // pen 1 draws silhouettes
  Style style;
  style.silhouetteWidth = w;
  const PenPlot plot = penPasses(straightPiece(50), oneStroke(StrokeKind::Silhouette), strokeStyleFor(style),
                                 defaultPens(), unitFit(), 0.2);
  ASSERT_EQ(plot.layers.size(), 1u);
  EXPECT_EQ(plot.layers[0].pen.number, 1);
  const int pairs = static_cast<int>(std::floor(w / (2 * pen) + 1e-12));
  const auto& paths = plot.layers[0].paths;
  ASSERT_EQ(paths.size(), static_cast<std::size_t>(2 * pairs + 1)) << "width " << w;
  std::vector<double> offsets;
  for (const PlotPath& p : paths) {
    for (const Vec2& q : p) EXPECT_NEAR(q.y(), p.front().y(), 1e-9);
    EXPECT_NEAR(p.front().x(), 100, 1e-9);
    EXPECT_NEAR(p.back().x(), 200, 1e-9);
    offsets.push_back(p.front().y() - 500);
  }
  std::sort(offsets.begin(), offsets.end());
  for (int j = -pairs; j <= pairs; ++j) EXPECT_NEAR(offsets[j + pairs], j * pen, 1e-9);
  // The ink spans the stroke's width to within half a pen on each side.
  const double ink = 2 * pairs * pen + pen;
  EXPECT_LE(std::abs(ink - w), pen + 1e-9) << "width " << w;
}

INSTANTIATE_TEST_SUITE_P(Widths, ConstantWidth, ::testing::Values(0.2, 0.5, 0.99, 1.0, 1.7, 2.0, 2.5, 4.2, 7.0));

// The taper's smoothstep inverted: the fraction e of the taper length where
// the width reaches `level` of the full width.
double taperFraction(double level) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 100; ++i) {
    const double e = 0.5 * (lo + hi);
    (e * e * (3 - 2 * e) < level ? lo : hi) = e;
  }
  return 0.5 * (lo + hi);
}

TEST(PenPasses, TaperedEndsShortenTheOuterPasses) {
  Style style;
  style.lineWidth = 2.0;  // isoclines at full importance: 2 mm in the middle
  const StrokeStyle st = strokeStyleFor(style);
  const double pen = 0.3;  // pen 2
  const PenPlot plot =
      penPasses(straightPiece(20001), oneStroke(StrokeKind::Isocline), st, defaultPens(), unitFit(), 0.2);
  ASSERT_EQ(plot.layers.size(), 1u);
  const auto& paths = plot.layers[0].paths;
  const int pairs = static_cast<int>(std::floor(2.0 / (2 * pen)));  // 3
  ASSERT_EQ(paths.size(), static_cast<std::size_t>(2 * pairs + 1));
  for (const PlotPath& p : paths) {
    const int j = static_cast<int>(std::lround(std::abs(p.front().y() - 500) / pen));
    const double expected = j == 0 ? 100.0 : 100.0 * (1 - 2 * st.taper * taperFraction(2 * j * pen / 2.0));
    EXPECT_NEAR(p.back().x() - p.front().x(), expected, 0.02) << "pass " << j;
    EXPECT_NEAR(p.front().x() - 100, 200 - p.back().x(), 0.02) << "pass " << j << " is symmetric";
  }
}

TEST(PenPasses, HiddenLinesBecomeDashesOnTheHiddenPen) {
  Style style;
  style.hidden = HiddenStyle::Dashed;
  const StrokeStyle st = strokeStyleFor(style);
  ASSERT_EQ(st.hiddenDash, (std::vector<double>{4.0, 3.0}));
  const PenPlot plot =
      penPasses(straightPiece(7, false), oneStroke(StrokeKind::Silhouette), st, defaultPens(), unitFit(), 0.2);
  ASSERT_EQ(plot.layers.size(), 1u);
  EXPECT_EQ(plot.layers[0].pen.number, 4);
  const auto& dashes = plot.layers[0].paths;
  ASSERT_EQ(dashes.size(), 15u);  // a dash every 7 mm over 100 mm
  for (std::size_t i = 0; i < dashes.size(); ++i) {
    EXPECT_NEAR(dashes[i].front().x(), 100 + 7.0 * i, 1e-9);
    EXPECT_NEAR(pathLength(dashes[i]), i + 1 < dashes.size() ? 4.0 : 2.0, 1e-9);
  }
  // Dropped hidden lines give nothing.
  style.hidden = HiddenStyle::Drop;
  EXPECT_TRUE(penPasses(straightPiece(7, false), oneStroke(StrokeKind::Silhouette), strokeStyleFor(style),
                        defaultPens(), unitFit(), 0.2)
                  .layers.empty());
}

// Distance from q to the polyline set.
double distanceTo(const std::vector<PlotPath>& paths, const Vec2& q) {
  double best = 1e300;
  for (const PlotPath& p : paths)
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const Vec2 d = p[i + 1] - p[i];
      const double t = d.squaredNorm() > 0 ? std::clamp((q - p[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (p[i] + t * d - q).norm());
    }
  return best;
}

TEST(PenPasses, ClippingKeepsExactlyThePartsInsideTheBox) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-5, 15);
  const Vec2 lo(0, 0), hi(10, 8);
  for (int trial = 0; trial < 200; ++trial) {
    PlotPath path;
    const int n = 2 + trial % 6;
    for (int i = 0; i < n; ++i) path.emplace_back(u(rng), u(rng));
    if (trial % 10 == 0) path[1] = Vec2(path[0].x(), 4);  // axis-parallel pieces
    const std::vector<PlotPath> out = clipToBox(path, lo, hi);
    for (const PlotPath& p : out) {
      ASSERT_GE(p.size(), 2u);
      for (const Vec2& q : p) {
        EXPECT_GE(q.x(), lo.x() - 1e-12);
        EXPECT_LE(q.x(), hi.x() + 1e-12);
        EXPECT_GE(q.y(), lo.y() - 1e-12);
        EXPECT_LE(q.y(), hi.y() + 1e-12);
      }
    }
    // Every sample of the input inside the box (clear of its edges) is drawn,
    // and every drawn sample lies on the input.
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      for (int s = 0; s <= 200; ++s) {
        const Vec2 q = path[i] + (s / 200.0) * (path[i + 1] - path[i]);
        const bool inside = q.x() > 1e-6 && q.x() < 10 - 1e-6 && q.y() > 1e-6 && q.y() < 8 - 1e-6;
        if (inside) {
          EXPECT_LT(distanceTo(out, q), 1e-9) << "trial " << trial;
        }
      }
    for (const PlotPath& p : out)
      for (std::size_t i = 0; i + 1 < p.size(); ++i)
        EXPECT_LT(distanceTo({path}, 0.5 * (p[i] + p[i + 1])), 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace silimp::test
