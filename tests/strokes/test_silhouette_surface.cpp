// Silhouettes of smooth faces (paper Eq. 1; docs/strokes.md): every point on the
// curve to 1e-9, the sphere's great and small circles, and nothing missed
// against a brute-force sign scan on a fine grid.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "nurbs/construct.hpp"
#include "strokes/silhouette_surface.hpp"
#include "stroke_test_support.hpp"

namespace silimp {
namespace {

ViewSpec ortho(const Vec3& d) {
  ViewSpec v;
  v.direction = d.normalized();
  return v;
}
ViewSpec persp(const Vec3& eye, const Vec3& target) {
  ViewSpec v;
  v.projection = Projection::Perspective;
  v.eye = eye;
  v.direction = (target - eye).normalized();
  return v;
}

// Orthographic: the great circle orthogonal to d. Perspective from an eye
// at distance D: the tangent cone's circle, (p - c).(p - eye) = 0, on the
// plane at r^2 / D from the centre towards the eye.
TEST(SurfaceSilhouette, SphereSilhouettesAreTheExpectedCircles) {
  const Vec3 c(0.3, -0.2, 0.1);
  const double r = 2.0;
  const Face f = test::makeFace(sphere(c, r));
  Rng rng(11, 1);
  for (int k = 0; k < 12; ++k) {
    const bool perspective = k % 2;
    const double D = 3.0 + 4.0 * rng.uniform();
    const Vec3 toward = rng.direction();
    const ViewSpec view = perspective ? persp(c + D * toward, c) : ortho(-toward);
    const double offset = perspective ? r * r / D : 0.0;
    SilhouetteOptions o;
    o.chordTol = 1e-5;
    const auto lines = surfaceSilhouettes(f, view, o);
    ASSERT_FALSE(lines.empty());
    for (const auto& l : lines)
      for (const StrokeVertex& v : l) {
        EXPECT_NEAR((v.p - c).norm(), r, 1e-9);
        EXPECT_NEAR((v.p - c).dot(toward), offset, 1e-8);  // closed form, normal (p - c) / r
        EXPECT_NEAR(silhouetteFunction(view, f.surface->evaluate(v.uv.x(), v.uv.y())), 0.0, 1e-9);
      }
    // The whole circle, once (chords are a little shorter than the arc).
    EXPECT_NEAR(test::totalLength(lines), 2 * M_PI * std::sqrt(r * r - offset * offset), 1e-3);
  }
}

// Every sign change of the silhouette function on a fine grid edge has a
// silhouette vertex or chord nearby: nothing is missed.
void expectComplete(const Face& f, const ViewSpec& view, const std::vector<std::vector<StrokeVertex>>& lines,
                    double reach) {
  const ParametricSurface& s = *f.surface;
  const Domain d = s.domain();
  const int n = 160;
  auto g = [&](double u, double v) { return silhouetteFunction(view, s.evaluate(u, v)); };
  auto distance = [&](const Vec3& q) { return test::distanceToLines(q, lines); };
  int crossings = 0;
  for (int j = 1; j < n; ++j) {
    const double v = d.v0 + d.height() * j / n;
    double prevU = d.u0, prev = g(prevU, v);
    for (int i = 1; i <= n; ++i) {
      const double u = d.u0 + d.width() * i / n, cur = g(u, v);
      if ((prev >= 0) != (cur >= 0) && f.inside(u, v) && f.inside(prevU, v)) {
        double lo = prevU, hi = u;  // bisection: an independent root
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          ((g(mid, v) >= 0) == (prev >= 0) ? lo : hi) = mid;
        }
        EXPECT_LT(distance(s.point(lo, v)), reach) << "missed a crossing at u=" << lo << " v=" << v;
        ++crossings;
      }
      prev = cur;
      prevU = u;
    }
  }
  EXPECT_GT(crossings, 0);
}

class FaceSilhouettes : public ::testing::TestWithParam<test::SurfaceCase> {};

TEST_P(FaceSilhouettes, PointsLieOnTheCurveAndNoneAreMissed) {
  const Face f = GetParam().make();
  const double size = f.surface->bounds().diagonal();
  Rng rng(13, 1);
  int views = 0;
  for (int k = 0; k < 8 && views < 3; ++k) {
    const bool perspective = k % 2;
    const Vec3 centre = f.surface->bounds().center();
    const ViewSpec view = perspective ? persp(centre + 2.0 * size * rng.direction(), centre) : ortho(rng.direction());
    SilhouetteOptions o;
    o.chordTol = 1e-4 * size;
    const auto lines = surfaceSilhouettes(f, view, o);
    if (lines.empty()) continue;
    ++views;
    for (const auto& l : lines) {
      ASSERT_GE(l.size(), 2u);
      for (const StrokeVertex& v : l) {
        const SurfacePoint sp = f.surface->evaluate(v.uv.x(), v.uv.y());
        EXPECT_NEAR(silhouetteFunction(view, sp), 0.0, 1e-9);
        EXPECT_LT((sp.d.p - v.p).norm(), 1e-12 * size);
        EXPECT_NEAR(v.n.dot(f.outward(sp.f.n)), 1.0, 1e-12);
      }
    }
    expectComplete(f, view, lines, 0.02 * size);
  }
  EXPECT_GT(views, 0);
}

INSTANTIATE_TEST_SUITE_P(Faces, FaceSilhouettes, ::testing::ValuesIn(test::surfaceCases()),
                         [](const auto& info) { return info.param.name; });

TEST(SurfaceSilhouette, CutAtTheTrim) {
  // A sphere with its upper cap trimmed away (v > 0.5 of the latitude range
  // removed): the silhouette seen from the side stops on the trim line.
  Face f = test::makeFace(sphere(Vec3::Zero(), 1.0));
  const Domain d = f.surface->domain();
  const double vc = 0.3;
  f.trim = test::makeTrim(f, {{lineSegment2(Vec2(d.u0, d.v0), Vec2(d.u1, d.v0)), lineSegment2(Vec2(d.u1, d.v0), Vec2(d.u1, vc)),
                               lineSegment2(Vec2(d.u1, vc), Vec2(d.u0, vc)), lineSegment2(Vec2(d.u0, vc), Vec2(d.u0, d.v0))}});
  const ViewSpec view = ortho(Vec3(1, 0.2, 0));
  const auto lines = surfaceSilhouettes(f, view);
  ASSERT_FALSE(lines.empty());
  double top = -1e300;
  for (const auto& l : lines)
    for (const StrokeVertex& v : l) {
      EXPECT_LE(v.uv.y(), vc + 1e-7);
      EXPECT_NEAR(f.surface->evaluate(v.uv.x(), v.uv.y()).f.n.dot(view.direction), 0.0, 1e-9);
      top = std::max(top, v.uv.y());
    }
  EXPECT_NEAR(top, vc, 1e-6);  // the cut ends on the trim
}

TEST(SurfaceSilhouette, NoneFromAboveAFlatPatch) {
  const Face f = test::makeFace(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0.1)));
  EXPECT_TRUE(surfaceSilhouettes(f, ortho(Vec3(0, 0, -1))).empty());
}

}  // namespace
}  // namespace silimp
