// Strokes traced on smooth faces (paper §3; docs/strokes.md): isoclines keep N.d,
// orthoclines cross isoclines at right angles, curvature lines follow the
// principal directions, lengths and boundaries are respected.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "nurbs/construct.hpp"
#include "strokes/surface_tracer.hpp"
#include "stroke_test_support.hpp"

namespace silimp {
namespace {

using test::SurfaceCase;

class SurfaceStrokes : public ::testing::TestWithParam<SurfaceCase> {
 protected:
  void SetUp() override {
    face = GetParam().make();
    size = face.surface->bounds().diagonal();
    options.length = 0.3 * size;
    options.chordTol = 1e-4 * size;
  }
  // Seeds at random interior points, away from the domain's edges.
  std::vector<Vec2> seeds(int n, std::uint64_t key) const {
    const Domain d = face.surface->domain();
    Rng rng(99, key);
    std::vector<Vec2> out;
    for (int i = 0; i < n; ++i)
      out.emplace_back(rng.uniform(d.u0 + 0.1 * d.width(), d.u1 - 0.1 * d.width()),
                       rng.uniform(d.v0 + 0.1 * d.height(), d.v1 - 0.1 * d.height()));
    return out;
  }
  Face face;
  double size = 1.0;
  TraceOptions options;
};

double polylineLength(const std::vector<StrokeVertex>& p) {
  double len = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) len += (p[i].p - p[i - 1].p).norm();
  return len;
}

// The unit normal from finite differences of positions (a code path
// independent of the analytic N used by the tracer).
Vec3 numericNormal(const ParametricSurface& s, double u, double v) {
  const double h = 1e-6;
  const Vec3 su = s.point(u + h, v) - s.point(u - h, v), sv = s.point(u, v + h) - s.point(u, v - h);
  return su.cross(sv).normalized();
}

TEST_P(SurfaceStrokes, IsoclinesKeepTheInclination) {
  Rng rng(5, 1);
  int traced = 0;
  for (const Vec2& seed : seeds(12, 1)) {
    const Vec3 d = rng.direction();
    DirectionField field{FieldKind::Isocline, d, size};
    const TracedStroke s = traceOnSurface(face, seed, field, options);
    if (s.points.size() < 3) continue;
    ++traced;
    const double f0 = face.surface->evaluate(seed.x(), seed.y()).f.n.dot(d);
    double worst = 0.0, worstNumeric = 0.0;
    for (const StrokeVertex& v : s.points) {
      const SurfacePoint sp = face.surface->evaluate(v.uv.x(), v.uv.y());
      worst = std::max(worst, std::abs(sp.f.n.dot(d) - f0));
      worstNumeric = std::max(worstNumeric, std::abs(numericNormal(*face.surface, v.uv.x(), v.uv.y()).dot(d) - f0));
      EXPECT_LT((sp.d.p - v.p).norm(), 1e-12 * size);
      EXPECT_NEAR(std::abs(v.n.dot(sp.f.n)), 1.0, 1e-12);
    }
    EXPECT_LE(worst, 1e-6) << "seed " << seed.transpose();
    EXPECT_LE(worstNumeric, 1e-5) << "seed " << seed.transpose();
    // Steps are measured along the curve, the last one cut to the remaining
    // length; the pull onto the level set changes chords by far less than 1e-4.
    EXPECT_LE(polylineLength(s.points), options.length * (1.0 + 1e-4));
  }
  EXPECT_GT(traced, 6);
}

TEST_P(SurfaceStrokes, OrthoclinesCrossIsoclinesAtRightAngles) {
  // Fine chords, so that a polyline's tangent is the curve's.
  options.chordTol = 1e-6 * size;
  Rng rng(7, 1);
  int checked = 0;
  for (const Vec2& seed : seeds(10, 3)) {
    const Vec3 d = rng.direction();
    const TracedStroke s = traceOnSurface(face, seed, {FieldKind::Orthocline, d, size}, options);
    for (std::size_t i = 1; i + 1 < s.points.size(); ++i) {
      const Vec3 t = (s.points[i + 1].p - s.points[i - 1].p).normalized();
      // The isocline direction from finite differences of N.d.
      const ParametricSurface& S = *face.surface;
      const double u = s.points[i].uv.x(), v = s.points[i].uv.y(), h = 1e-6;
      auto f = [&](double a, double b) { return S.evaluate(a, b).f.n.dot(d); };
      const double fu = (f(u + h, v) - f(u - h, v)) / (2 * h), fv = (f(u, v + h) - f(u, v - h)) / (2 * h);
      const SurfaceDerivs dd = S.derivs(u, v, 1);
      const Vec3 iso = dd.su * -fv + dd.sv * fu;
      // Next to critical points of f (N = +-d, or any point where grad f
      // vanishes) isoclines are tiny loops and orthoclines turn sharply.
      const SurfaceDerivs d1 = S.derivs(u, v, 1);
      const Mat2 G{{d1.su.dot(d1.su), d1.su.dot(d1.sv)}, {d1.su.dot(d1.sv), d1.sv.dot(d1.sv)}};
      const Vec2 grad = G.inverse() * Vec2(fu, fv);
      if (1.0 - std::abs(f(u, v)) < 1e-2 || (d1.su * grad.x() + d1.sv * grad.y()).norm() * size < 0.1) continue;
      // The polyline's tangent is good to about the angle it turns here.
      const Vec3 s1 = (s.points[i].p - s.points[i - 1].p).normalized(), s2 = (s.points[i + 1].p - s.points[i].p).normalized();
      const double turn = std::acos(std::clamp(s1.dot(s2), -1.0, 1.0));
      EXPECT_LT(std::abs(t.dot(iso.normalized())), 0.01 + turn) << "at " << u << ", " << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST_P(SurfaceStrokes, CurvatureLinesFollowPrincipalDirections) {
  if (GetParam().name == "sphere") {
    // Umbilic everywhere: no principal direction, so no stroke.
    for (const Vec2& seed : seeds(6, 4))
      EXPECT_TRUE(traceOnSurface(face, seed, {FieldKind::Curvature1, Vec3::UnitZ(), size}, options).points.empty());
    return;
  }
  options.chordTol = 1e-6 * size;  // fine chords: a polyline's tangent is the curve's
  int checked = 0;
  for (FieldKind k : {FieldKind::Curvature1, FieldKind::Curvature2}) {
    for (const Vec2& seed : seeds(6, 4)) {
      const TracedStroke s = traceOnSurface(face, seed, {k, Vec3::UnitZ(), size}, options);
      for (std::size_t i = 1; i + 1 < s.points.size(); ++i) {
        const Vec3 t = (s.points[i + 1].p - s.points[i - 1].p).normalized();
        const Curvature c = face.surface->curvatureAt(s.points[i].uv.x(), s.points[i].uv.y());
        if (c.umbilic || c.k1 - c.k2 < 0.05 * std::max(std::abs(c.k1), std::abs(c.k2))) continue;
        const Vec3 expect = (k == FieldKind::Curvature1 ? c.t1 : c.t2).normalized();
        const Vec3 s1 = (s.points[i].p - s.points[i - 1].p).normalized(), s2 = (s.points[i + 1].p - s.points[i].p).normalized();
        const double turn = std::acos(std::clamp(s1.dot(s2), -1.0, 1.0));
        EXPECT_GT(std::abs(t.dot(expect)), std::cos(0.01 + turn)) << "at " << s.points[i].uv.transpose();
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20);
}

TEST_P(SurfaceStrokes, IsoparametricLinesKeepOneParameter) {
  for (FieldKind k : {FieldKind::IsoU, FieldKind::IsoV})
    for (const Vec2& seed : seeds(4, 5)) {
      const TracedStroke s = traceOnSurface(face, seed, {k, Vec3::UnitZ(), size}, options);
      ASSERT_GE(s.points.size(), 2u);
      for (const StrokeVertex& v : s.points) {
        if (k == FieldKind::IsoU) EXPECT_NEAR(v.uv.y(), seed.y(), 1e-9);
        else EXPECT_NEAR(v.uv.x(), seed.x(), 1e-9);
      }
    }
}

TEST_P(SurfaceStrokes, ChordsStayCloseToTheCurve) {
  // On parameter lines the curve between two vertices is known: S along the
  // line. Its point at the middle parameter is within the chord tolerance
  // of the chord (the parameter's middle is not the arc's, hence the factor).
  for (FieldKind k : {FieldKind::IsoU, FieldKind::IsoV})
    for (const Vec2& seed : seeds(6, 6)) {
      const TracedStroke s = traceOnSurface(face, seed, {k, Vec3::UnitZ(), size}, options);
      ASSERT_GE(s.points.size(), 2u);
      const Domain dom = face.surface->domain();
      for (std::size_t i = 1; i < s.points.size(); ++i) {
        const Vec2 a = s.points[i - 1].uv, b = s.points[i].uv;
        if (std::abs(a.x() - b.x()) > 0.5 * dom.width() || std::abs(a.y() - b.y()) > 0.5 * dom.height()) continue;  // seam
        const Vec2 m = 0.5 * (a + b);
        const Vec3 q = face.surface->point(m.x(), m.y());
        const Vec3 pa = s.points[i - 1].p, pb = s.points[i].p;
        const double t = std::clamp((q - pa).dot(pb - pa) / (pb - pa).squaredNorm(), 0.0, 1.0);
        EXPECT_LT((q - (pa + t * (pb - pa))).norm(), 1.5 * options.chordTol);
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Faces, SurfaceStrokes, ::testing::ValuesIn(test::surfaceCases()),
                         [](const auto& info) { return info.param.name; });

TEST(SurfaceTracer, SphereIsoclinesAreCircles) {
  const Vec3 c(0.3, -0.2, 0.1);
  const double r = 2.0;
  const Face face = test::makeFace(sphere(c, r));
  TraceOptions options;
  options.length = 100.0;  // longer than any circle: stops at the poles' boundary or after maxSteps
  options.chordTol = 1e-4;
  Rng rng(6, 1);
  for (int k = 0; k < 8; ++k) {
    const Vec2 seed(rng.uniform(0.5, 5.5), rng.uniform(-1.2, 1.2));
    const Vec3 d = rng.direction();
    const TracedStroke s = traceOnSurface(face, seed, {FieldKind::Isocline, d, 8.0}, options);
    ASSERT_GE(s.points.size(), 3u);
    const double level = (s.points[s.seedIndex].p - c).dot(d) / r;
    for (const StrokeVertex& v : s.points) {
      EXPECT_NEAR((v.p - c).norm(), r, 1e-9);
      EXPECT_NEAR((v.p - c).dot(d) / r, level, 1e-6);
    }
  }
}

TEST(SurfaceTracer, StopsAtTheTrimAndTheDomain) {
  // A plane with a round hole; iso-parametric lines through the hole's row stop at the hole.
  const Face f = test::squareWithHole(0.2);
  TraceOptions o;
  o.length = 4.0;
  o.chordTol = 1e-5;
  const TracedStroke s = traceOnSurface(f, Vec2(0.1, 0.5), {FieldKind::IsoU, Vec3::UnitZ(), 1.4}, o);
  ASSERT_GE(s.points.size(), 2u);
  EXPECT_NEAR(s.points.front().uv.x(), 0.0, 1e-9);
  EXPECT_NEAR(s.points.back().uv.x(), 0.3, 1e-5);  // the hole's left edge
  for (const StrokeVertex& v : s.points) EXPECT_TRUE(f.inside(v.uv.x(), v.uv.y()) || v.uv.x() > 0.299);
  // A seed in the hole gives nothing.
  EXPECT_TRUE(traceOnSurface(f, Vec2(0.5, 0.5), {FieldKind::IsoU, Vec3::UnitZ(), 1.4}, o).points.empty());
}

TEST(SurfaceTracer, WrapsAcrossPeriodicSeams) {
  // A cylinder's circumference (u-line) closes on itself across u = 0 ~ 2pi.
  const Face f = test::makeFace(cylinder(Vec3(0, 0, 0), 1.0, 0.0, 1.0));
  TraceOptions o;
  o.length = 2.0 * M_PI * 0.9;
  o.chordTol = 1e-5;
  const TracedStroke s = traceOnSurface(f, Vec2(0.1, 0.5), {FieldKind::IsoU, Vec3::UnitZ(), 2.0}, o);
  double len = 0.0;
  for (std::size_t i = 1; i < s.points.size(); ++i) len += (s.points[i].p - s.points[i - 1].p).norm();
  EXPECT_NEAR(len, o.length, 1e-3);
  for (const StrokeVertex& v : s.points) EXPECT_NEAR(std::hypot(v.p.x(), v.p.y()), 1.0, 1e-9);
}

TEST(SurfaceTracer, ThresholdStopsStrokes) {
  const Face f = test::makeFace(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)));
  const FaceImportance map = test::handMadeMap(f, 16, 16, [](double u, double) { return 1.0 - u; });
  TraceOptions o;
  o.length = 4.0;
  o.chordTol = 1e-5;
  o.importance = &map;
  o.threshold = 0.5;
  const TracedStroke s = traceOnSurface(f, Vec2(0.2, 0.5), {FieldKind::IsoU, Vec3::UnitZ(), 1.4}, o);
  ASSERT_GE(s.points.size(), 2u);
  for (const StrokeVertex& v : s.points) {
    EXPECT_GE(v.importance, 0.5f);
    EXPECT_LE(v.uv.x(), 0.5 + 1e-9);
  }
}

}  // namespace
}  // namespace silimp
