// Which faces meet along which pieces of their edges, on trims of many short
// curves: a lone face has nothing across any piece however finely its loop
// is sampled, and two faces sharing a finely sampled border find each other
// along all of it (truth: the construction).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "nurbs/construct.hpp"
#include "nurbs/face_adjacency.hpp"

namespace silimp {
namespace {

// As coarse as a render's of a picture about 1000 pixels across: pieces
// shorter than the tolerance come from a few thousand sides on.
constexpr double kChordTol = 1e-3;

Face planarFace(const std::vector<std::vector<Vec2>>& loops) {
  Face f;
  f.surface = std::make_shared<NurbsSurface>(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)));
  std::vector<TrimLoop> out;
  for (const std::vector<Vec2>& pts : loops) {
    TrimLoop l;
    for (std::size_t i = 0; i < pts.size(); ++i) l.curves.push_back({lineSegment2(pts[i], pts[(i + 1) % pts.size()])});
    l.polyline = loopPolyline(l.curves, *f.surface, 1e-7);
    out.push_back(std::move(l));
  }
  f.trim = std::make_shared<Trim>(std::move(out), 1e-7);
  return f;
}

// A circle about (0.5, 0.5) as a polygon of n sides, counter-clockwise.
std::vector<Vec2> circle(int n, double r) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    pts.emplace_back(0.5 + r * std::cos(a), 0.5 + r * std::sin(a));
  }
  return pts;
}

class FinelySampledLoop : public testing::TestWithParam<int> {};

// Before, sides shorter than about twice the tolerance were "across" the
// sides they go on from, and a loop of 10,000 points lost its whole outline.
TEST_P(FinelySampledLoop, LoneFaceHasNothingAcross) {
  const int n = GetParam();
  const std::vector<Face> faces{planarFace({circle(n, 0.4)})};
  const std::vector<FaceEdge> edges = faceEdges(faces, kChordTol);
  ASSERT_EQ(edges.size(), static_cast<std::size_t>(n));
  double length = 0.0;
  for (const FaceEdge& e : edges) {
    for (std::size_t i = 0; i + 1 < e.p.size(); ++i) {
      EXPECT_FALSE(e.across[i].has_value()) << "edge " << e.index << " piece " << i;
      length += (e.p[i + 1] - e.p[i]).norm();
    }
  }
  EXPECT_NEAR(length, 2 * n * 0.4 * std::sin(M_PI / n), 1e-9);  // the polygon's perimeter
}

// Two faces either side of a wavy border of n short sides (u = 0.5 + a
// small wave in v): every piece of each side of the border has the other
// face across; the other sides have nothing across.
TEST_P(FinelySampledLoop, SharedBorderFoundAlongAllOfIt) {
  const int n = GetParam();
  std::vector<Vec2> border;  // from (.., 0) up to (.., 1)
  for (int i = 0; i <= n; ++i) {
    const double v = double(i) / n;
    border.emplace_back(0.5 + 0.02 * std::sin(6 * M_PI * v), v);
  }
  std::vector<Vec2> left{Vec2(0, 1), Vec2(0, 0)}, right{Vec2(1, 0), Vec2(1, 1)};
  left.insert(left.end(), border.begin(), border.end());    // ccw: down the left, up the border
  right.insert(right.end(), border.rbegin(), border.rend());  // ccw: up the right, down the border
  const std::vector<Face> faces{planarFace({left}), planarFace({right})};
  const std::vector<FaceEdge> edges = faceEdges(faces, kChordTol);
  int borderPieces[2] = {0, 0};
  for (const FaceEdge& e : edges) {
    // Sides of the border are the curves from index 2 on (after the two outer sides).
    const bool onBorder = e.index >= 2 && e.index < 2 + n;
    for (std::size_t i = 0; i + 1 < e.p.size(); ++i) {
      ASSERT_EQ(e.across[i].has_value(), onBorder) << "face " << e.face << " edge " << e.index << " piece " << i;
      if (!onBorder) continue;
      EXPECT_EQ(edges[e.across[i]->edge].face, 1 - e.face);
      ++borderPieces[e.face];
    }
  }
  EXPECT_GE(borderPieces[0], n);
  EXPECT_GE(borderPieces[1], n);
}

INSTANTIATE_TEST_SUITE_P(Sides, FinelySampledLoop, testing::Values(3, 12, 500, 10000, 100000));

}  // namespace
}  // namespace silimp
