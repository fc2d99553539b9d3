#include "profile.hpp"

#include <cmath>

#include "nurbs/knots.hpp"

namespace silimp::scenegen {

Profile2& Profile2::lineTo(Vec2 p) {
  pieces_.push_back({last_, 0.5 * (last_ + p), p, 1.0});
  last_ = p;
  return *this;
}

Profile2& Profile2::arcTo(Vec2 p, double degrees) {
  // A rational quadratic arc of sweep t: middle pole where the end tangents
  // meet, (c/2) tan(t/2) off the chord's midpoint, weight cos(t/2). Sweeps
  // over 90 degrees are halved through the arc's midpoint, whose sagitta
  // is (c/2) tan(t/4).
  const Vec2 a = last_, chord = p - a;
  const double c = chord.norm();
  const Vec2 right(chord.y() / c, -chord.x() / c);
  const double t = degrees * M_PI / 180.0;
  if (std::abs(degrees) > 90.0) {
    const Vec2 mid = 0.5 * (a + p) + (0.5 * c * std::tan(t / 4.0)) * right;
    arcTo(mid, degrees / 2.0);
    return arcTo(p, degrees / 2.0);
  }
  const Vec2 m = 0.5 * (a + p) + (0.5 * c * std::tan(t / 2.0)) * right;
  pieces_.push_back({a, m, p, std::cos(t / 2.0)});
  last_ = p;
  return *this;
}

NurbsCurve3 Profile2::curve() const { return build(false, 0.0); }
NurbsCurve3 Profile2::curveXY(double height) const { return build(true, height); }

NurbsCurve3 Profile2::build(bool xy, double height) const {
  std::vector<NurbsCurve3::HPoint> h;
  std::vector<double> knots{0.0, 0.0, 0.0};
  double t = 0.0;
  auto hp = [&](Vec2 p, double w) {
    NurbsCurve3::HPoint q;
    if (xy)
      q << w * p.x(), w * p.y(), w * height, w;
    else
      q << w * p.x(), 0.0, w * p.y(), w;
    return q;
  };
  for (std::size_t k = 0; k < pieces_.size(); ++k) {
    const Piece& pc = pieces_[k];
    if (k == 0) h.push_back(hp(pc.a, 1.0));
    h.push_back(hp(pc.m, pc.wm));
    h.push_back(hp(pc.b, 1.0));
    t += (pc.b - pc.a).norm() + 1e-9;
    knots.push_back(t);
    knots.push_back(t);
  }
  knots.push_back(t);  // end multiplicity 3
  return NurbsCurve3::fromHomogeneous(2, knots, h);
}

NurbsCurve3 cubicProfile(const std::vector<Vec2>& polygon) {
  std::vector<Vec3> poles;
  for (const Vec2& p : polygon) poles.emplace_back(p.x(), 0.0, p.y());
  const int n = static_cast<int>(poles.size());
  return NurbsCurve3(3, clampedUniformKnots(3, n, 0.0, double(n - 3)), poles);
}

}  // namespace silimp::scenegen
