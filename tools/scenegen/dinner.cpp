#include <cmath>
#include <functional>

#include "nurbs/construct.hpp"
#include "nurbs/knots.hpp"
#include "profile.hpp"
#include "scenes.hpp"

namespace silimp::scenegen {
namespace {

constexpr double kTop = 750.0;  // table top height

// A bicubic patch over a rectangle with heights from f(x, y) at the
// Greville points of uniform clamped knots (n x n poles).
NurbsSurface heightPatch(double x0, double x1, double y0, double y1, int n, const std::function<double(double, double)>& f) {
  std::vector<Vec3> poles;
  const auto knots = clampedUniformKnots(3, n);
  for (int i = 0; i < n; ++i) {
    const double gu = (knots[i + 1] + knots[i + 2] + knots[i + 3]) / 3.0;
    for (int j = 0; j < n; ++j) {
      const double gv = (knots[j + 1] + knots[j + 2] + knots[j + 3]) / 3.0;
      const double x = x0 + (x1 - x0) * gu, y = y0 + (y1 - y0) * gv;
      poles.emplace_back(x, y, f(x, y));
    }
  }
  return NurbsSurface(3, 3, knots, knots, n, n, poles);
}

// A bicubic patch from an explicit point function of (s, t) in [0,1]^2
// sampled at Greville points (nu x nv poles).
NurbsSurface mappedPatch(int nu, int nv, const std::function<Vec3(double, double)>& f) {
  std::vector<Vec3> poles;
  const auto ku = clampedUniformKnots(3, nu), kv = clampedUniformKnots(3, nv);
  for (int i = 0; i < nu; ++i) {
    const double gu = (ku[i + 1] + ku[i + 2] + ku[i + 3]) / 3.0;
    for (int j = 0; j < nv; ++j) poles.push_back(f(gu, (kv[j + 1] + kv[j + 2] + kv[j + 3]) / 3.0));
  }
  return NurbsSurface(3, 3, ku, kv, nu, nv, poles);
}

NurbsSurface revolveAt(const NurbsCurve3& profile, const Vec3& base) {
  return revolve(profile, Vec3::Zero(), Vec3::UnitZ()).transformed(Eigen::Affine3d(Eigen::Translation3d(base)));
}

// Rounded rectangle of half sizes (a, b) and corner radius r, counter-clockwise.
Profile2 roundedRect(double a, double b, double r) {
  Profile2 p(Vec2(a - r, -b));
  p.arcTo(Vec2(a, -b + r), 90).lineTo(Vec2(a, b - r)).arcTo(Vec2(a - r, b), 90).lineTo(Vec2(-a + r, b));
  p.arcTo(Vec2(-a, b - r), 90).lineTo(Vec2(-a, -b + r)).arcTo(Vec2(-a + r, -b), 90).lineTo(Vec2(a - r, -b));
  return p;
}

// The same rounded rectangle in the table top's (u, v) = ((x + A)/2A, (y + B)/2B).
std::shared_ptr<const Trim> roundedRectTrim(const NurbsSurface& top, double A, double B, double a, double b, double r) {
  const NurbsCurve3 c = roundedRect(a, b, r).curveXY(0.0);
  std::vector<NurbsCurve2::HPoint> h;
  for (const auto& q : c.homogeneousPoles()) {
    const double w = q[3];
    NurbsCurve2::HPoint p;
    p << w * ((q[0] / w + A) / (2 * A)), w * ((q[1] / w + B) / (2 * B)), w;
    h.push_back(p);
  }
  TrimLoop loop;
  loop.curves.push_back(TrimCurve{NurbsCurve2::fromHomogeneous(c.degree(), c.knots(), h)});
  loop.polyline = loopPolyline(loop.curves, top, 0.05);
  return std::make_shared<Trim>(std::vector<TrimLoop>{std::move(loop)}, 0.05);
}

void table(SceneBuilder& b) {
  b.begin("table");
  const double A = 700, B = 450, R = 80;
  NurbsSurface top = heightPatch(-A, A, -B, B, 4, [](double, double) { return kTop; });
  auto trim = roundedRectTrim(top, A, B, A, B, R);
  b.addFacing("table top", top, Vec3::UnitZ(), trim);
  b.addAwayFrom("table edge", extrude(roundedRect(A, B, R).curveXY(kTop), Vec3(0, 0, -40)), Vec3(0, 0, kTop - 20));
  // Turned legs: a cubic profile with a bead and a taper.
  const NurbsCurve3 leg = cubicProfile({{22, 0}, {24, 40}, {34, 90}, {20, 160}, {30, 420}, {38, 560}, {30, 620},
                                        {44, 660}, {44, 710}, {40, 710}});
  int k = 0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const Vec3 at(sx * (A - 110), sy * (B - 100), 0.0);
      b.addRevolved("table leg " + std::to_string(++k), revolveAt(leg, at), at);
    }
}

void chair(SceneBuilder& b, double side, int number) {
  const std::string name = "chair " + std::to_string(number);
  b.begin(name);
  const double yc = side * 700, seat = 460;
  // Seat: a slightly dished cushion.
  b.addFacing(name + " seat",
              heightPatch(-220, 220, yc - 210, yc + 210, 6,
                          [&](double x, double y) {
                            const double rx = x / 220, ry = (y - yc) / 210;
                            return seat + 18.0 * (rx * rx + ry * ry) - 10.0 + 6.0 * (1 - rx * rx) * (1 - ry * ry);
                          }),
              Vec3::UnitZ());
  // Back: bent plywood, reclined, curved about a vertical axis.
  const double yb = yc + side * 215;
  b.addFacing(name + " back",
              mappedPatch(6, 6,
                          [&](double s, double t) {
                            const double x = -210 + 420 * s, z = seat + 20 + 480 * t;
                            const double bend = 40.0 * (x / 210) * (x / 210);
                            return Vec3(x, yb + side * (bend + 60.0 * t * t), z + 25.0 * std::sin(M_PI * s));
                          }),
              Vec3(0, -side, 0));
  const NurbsCurve3 leg = cubicProfile({{16, 0}, {16, 10}, {14, 120}, {20, 300}, {22, 420}, {22, 445}, {18, 450}});
  int k = 0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const Vec3 at(sx * 190, yc + sy * 185, 0.0);
      b.addRevolved(name + " leg " + std::to_string(++k), revolveAt(leg, at), at);
    }
}

void tableware(SceneBuilder& b) {
  b.begin("plates");
  for (int i = 0; i < 2; ++i) {
    const double sy = i == 0 ? -1 : 1;
    Profile2 p(Vec2(0, 2));
    p.lineTo(Vec2(70, 2)).arcTo(Vec2(88, 10), 60).lineTo(Vec2(118, 20)).arcTo(Vec2(128, 22), 50).arcTo(Vec2(126, 17), 150);
    b.addFacing("plate " + std::to_string(i + 1), revolveAt(p.curve(), Vec3(0, sy * 260, kTop)), Vec3::UnitZ());
  }
  b.begin("wine glasses");
  const NurbsCurve3 glass = wineGlassProfile();
  for (int i = 0; i < 2; ++i) {
    const Vec3 at(190, (i == 0 ? -1 : 1) * 330, kTop);
    b.addRevolved("wine glass " + std::to_string(i + 1), revolveAt(glass, at), at);
  }
  b.begin("tumblers");
  for (int i = 0; i < 2; ++i) {
    const Vec3 at(-200, (i == 0 ? -1 : 1) * 320, kTop);
    Profile2 p(Vec2(0, 0));
    p.lineTo(Vec2(26, 0)).arcTo(Vec2(33, 7), 90).lineTo(Vec2(38, 115)).arcTo(Vec2(35, 116), 180);
    b.addRevolved("tumbler " + std::to_string(i + 1), revolveAt(p.curve(), at), at);
  }
  b.begin("bottle");
  const Vec3 bottleAt(-420, 40, kTop);
  b.addRevolved("bottle body",
                revolveAt(cubicProfile({{0, 0}, {36, 0}, {40, 4}, {40, 120}, {41, 200}, {36, 240}, {15, 270},
                                        {12, 300}, {12, 312}, {14, 318}}),
                          bottleAt),
                bottleAt);
  {
    Profile2 cap(Vec2(15, 305));
    cap.lineTo(Vec2(15, 326)).arcTo(Vec2(0, 334), 80);
    b.addRevolved("bottle cap", revolveAt(cap.curve(), bottleAt), bottleAt);
  }
  b.begin("fruit bowl");
  const Vec3 bowlAt(380, -20, kTop);
  {
    Profile2 p(Vec2(0, 2));
    p.lineTo(Vec2(45, 2)).lineTo(Vec2(50, 0)).arcTo(Vec2(62, 12), -40).arcTo(Vec2(125, 85), 50).arcTo(Vec2(121, 86), 160);
    b.addFacing("fruit bowl", revolveAt(p.curve(), bowlAt), Vec3::UnitZ());
  }
  const Vec3 fruits[3] = {{350, -50, kTop + 48}, {420, 10, kTop + 52}, {365, 25, kTop + 95}};
  const double radius[3] = {40, 38, 36};
  for (int i = 0; i < 3; ++i) b.addAwayFrom("fruit " + std::to_string(i + 1), sphere(fruits[i], radius[i]), fruits[i]);
  b.begin("cutlery");
  for (int i = 0; i < 2; ++i) {
    const double sy = i == 0 ? -1 : 1, yc = sy * 260;
    // Knife: a long blade, slightly domed, right of the plate (seen from the chair).
    b.addFacing("knife " + std::to_string(i + 1),
                mappedPatch(7, 4,
                            [&](double s, double t) {
                              const double half = 9.0 + 5.0 * std::sin(M_PI * std::min(1.0, s * 1.4)) - 7.0 * s * s * s;
                              const double y = yc + sy * (-95 + 200 * s);
                              return Vec3(-sy * 150 + (2 * t - 1) * half, y, kTop + 1.5 + 2.0 * std::sin(M_PI * t));
                            }),
                Vec3::UnitZ());
    b.addFacing("fork " + std::to_string(i + 1),
                mappedPatch(7, 5,
                            [&](double s, double t) {
                              const double half = 7.0 + 12.0 * s * s * s;
                              const double y = yc + sy * (-90 + 190 * s);
                              const double lift = 4.0 * s * s;
                              return Vec3(sy * 150 + (2 * t - 1) * half, y, kTop + 1.5 + lift + 1.5 * std::sin(M_PI * t));
                            }),
                Vec3::UnitZ());
  }
  b.begin("napkins");
  for (int i = 0; i < 2; ++i) {
    const double sy = i == 0 ? -1 : 1;
    const double x0 = sy * 185 - 70, y0 = sy * 260 - 80;
    b.addFacing("napkin " + std::to_string(i + 1),
                heightPatch(x0, x0 + 140, y0, y0 + 160, 7,
                            [&](double x, double y) {
                              return kTop + 1.0 + 6.0 * std::pow(std::sin((x - x0) / 140 * 3 * M_PI), 2) *
                                                      (0.6 + 0.4 * std::cos((y - y0) / 160 * M_PI));
                            }),
                Vec3::UnitZ());
  }
  b.begin("candle");
  const Vec3 candleAt(0, 0, kTop);
  {
    Profile2 holder(Vec2(0, 0));
    holder.lineTo(Vec2(45, 0)).arcTo(Vec2(48, 6), 90).arcTo(Vec2(14, 24), -60).lineTo(Vec2(14, 40)).lineTo(Vec2(26, 44)).arcTo(Vec2(24, 48), 120);
    b.addRevolved("candle holder", revolveAt(holder.curve(), candleAt), candleAt);
    Profile2 candle(Vec2(11, 42));
    candle.lineTo(Vec2(11, 200)).arcTo(Vec2(0, 210), 70);
    b.addRevolved("candle", revolveAt(candle.curve(), candleAt), candleAt);
  }
  b.begin("shakers");
  for (int i = 0; i < 2; ++i) {
    const Vec3 at(-90, (i == 0 ? -1 : 1) * 60, kTop);
    Profile2 p(Vec2(0, 0));
    p.lineTo(Vec2(18, 0)).arcTo(Vec2(20, 3), 90).lineTo(Vec2(17, 55)).arcTo(Vec2(0, 72), 85);
    b.addRevolved(i == 0 ? "salt shaker" : "pepper shaker", revolveAt(p.curve(), at), at);
  }
}

}  // namespace

NurbsCurve3 wineGlassProfile() {
  return cubicProfile({{0, 0}, {34, 0}, {36, 2}, {10, 6}, {4, 14}, {4, 70}, {6, 84}, {30, 100}, {42, 150}, {36, 196},
                       {34, 200}});
}

SceneBuilder dinnerScene() {
  SceneBuilder b;
  table(b);
  chair(b, -1.0, 1);
  chair(b, 1.0, 2);
  tableware(b);
  return b;
}

}  // namespace silimp::scenegen
