#include <cmath>

#include "nurbs/construct.hpp"
#include "nurbs/knots.hpp"
#include "scenes.hpp"

namespace silimp::scenegen {
namespace {

double bump(double x, double y, double cx, double cy, double sx, double sy) {
  const double dx = (x - cx) / sx, dy = (y - cy) / sy;
  return std::exp(-(dx * dx + dy * dy));
}

// Relief of a face over (x, y) in [-1, 1]^2 (x across, y up), in units of
// the half width: a dome with brows, eye sockets, nose, cheeks, lips, chin.
double relief(double x, double y) {
  const double r2 = x * x / 0.9 + y * y / 1.3;
  double z = 0.55 * std::sqrt(std::max(0.0, 1.0 - 0.7 * r2)) - 0.25 * r2 * r2;
  const double ax = std::abs(x);
  z += 0.07 * bump(ax, y, 0.33, 0.40, 0.22, 0.06);    // brows
  z -= 0.10 * bump(ax, y, 0.33, 0.22, 0.15, 0.09);    // eye sockets
  z += 0.07 * bump(ax, y, 0.45, -0.12, 0.17, 0.15);   // cheeks
  // Nose: a ridge from the bridge down to the tip, with nostrils.
  const double along = std::clamp((0.32 - y) / 0.50, 0.0, 1.0);
  if (y < 0.40 && y > -0.30) z += (0.05 + 0.17 * along * along) * std::exp(-x * x / (0.004 + 0.012 * along)) *
                                   std::clamp((y + 0.30) / 0.08, 0.0, 1.0);
  z += 0.05 * bump(ax, y, 0.07, -0.20, 0.05, 0.04);    // nostrils
  z += 0.045 * bump(x, y, 0.0, -0.42, 0.16, 0.035);    // upper lip
  z -= 0.03 * bump(x, y, 0.0, -0.47, 0.15, 0.012);     // mouth
  z += 0.05 * bump(x, y, 0.0, -0.53, 0.13, 0.04);      // lower lip
  z += 0.06 * bump(x, y, 0.0, -0.80, 0.16, 0.08);      // chin
  return z;
}

// An ellipse of half axes (a, b) about c in (u, v), counter-clockwise, as
// the affine image of an exact rational circle.
TrimCurve ellipse(const Vec2& c, double a, double b, bool clockwise) {
  const NurbsCurve2 circle = circularArc2(Vec2::Zero(), 1.0, 0.0, 2.0 * M_PI);
  std::vector<NurbsCurve2::HPoint> h;
  for (const auto& q : circle.homogeneousPoles()) {
    NurbsCurve2::HPoint p;
    p << q[2] * c.x() + a * q[0], q[2] * c.y() + b * q[1], q[2];
    h.push_back(p);
  }
  NurbsCurve2 e = NurbsCurve2::fromHomogeneous(circle.degree(), circle.knots(), h);
  return TrimCurve{clockwise ? e.reversed() : e};
}

}  // namespace

SceneBuilder maskScene() {
  // 50 x 50 bicubic poles over a 200 x 260 mm face, heights at Greville points.
  constexpr int n = 50;
  const double W = 100.0, H = 130.0;
  const auto knots = clampedUniformKnots(3, n);
  std::vector<Vec3> poles;
  for (int i = 0; i < n; ++i) {
    const double gu = (knots[i + 1] + knots[i + 2] + knots[i + 3]) / 3.0;
    for (int j = 0; j < n; ++j) {
      const double gv = (knots[j + 1] + knots[j + 2] + knots[j + 3]) / 3.0;
      const double x = 2 * gu - 1, y = 2 * gv - 1;
      poles.emplace_back(W * x, H * y, W * relief(x, y));
    }
  }
  const NurbsSurface s(3, 3, knots, knots, n, n, poles);
  // Outline and eye holes in (u, v) = ((x + 1) / 2, (y + 1) / 2).
  std::vector<TrimLoop> loops(3);
  loops[0].curves.push_back(ellipse(Vec2(0.5, 0.48), 0.44, 0.47, false));
  loops[1].curves.push_back(ellipse(Vec2(0.5 - 0.165, 0.61), 0.075, 0.035, true));
  loops[2].curves.push_back(ellipse(Vec2(0.5 + 0.165, 0.61), 0.075, 0.035, true));
  const double tol = 0.02;
  for (auto& l : loops) l.polyline = loopPolyline(l.curves, s, tol);
  SceneBuilder b;
  b.begin("mask");
  b.addFacing("face mask", s, Vec3::UnitZ(), std::make_shared<Trim>(std::move(loops), tol));
  return b;
}

SceneBuilder wineGlassScene() {
  SceneBuilder b;
  b.begin("wine glass");
  b.addRevolved("wine glass", revolve(wineGlassProfile(), Vec3::Zero(), Vec3::UnitZ()), Vec3::Zero());
  return b;
}

}  // namespace silimp::scenegen
