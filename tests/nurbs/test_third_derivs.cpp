// Third derivatives (jet3) against closed forms on the exact constructions:
// S(u, v) = F(lon(u), lat(v)) with the rational arcs' angle parameters, whose
// derivatives come from the closed form of arcAngleAt within a segment; and
// the default finite-difference jet3 against the exact one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/parametric.hpp"
#include "nurbs/transformed_surface.hpp"

namespace silimp {
namespace {

// An angle and its first three derivatives along the parameter t.
struct AngleJet {
  double a = 0, d1 = 0, d2 = 0, d3 = 0;
};

// The arc parameter of arcAngleAt(a0, a1, t), differentiated in closed form.
// Within the segment of angle D starting at b, with s = (t - b) / D,
//   angle = b + D/2 + 2 atan(x),  x = tan(D/4) (2s - 1),  x' = m = 2 tan(D/4) / D,
//   angle' = 2m / (1 + x^2),  angle'' = -4 m^2 x / (1 + x^2)^2,
//   angle''' = -4 m^3 (1 - 3x^2) / (1 + x^2)^3.
// Segments of at most 90 degrees, as construct.cpp lays them out.
AngleJet arcAngleJet(double a0, double a1, double t) {
  const int segs = std::max(1, static_cast<int>(std::ceil((a1 - a0) / (0.5 * M_PI) - 1e-9)));
  const double D = (a1 - a0) / segs;
  const int k = std::clamp(static_cast<int>(std::floor((t - a0) / D)), 0, segs - 1);
  const double b = a0 + k * D, c = std::tan(0.25 * D);
  const double x = c * (2.0 * (t - b) / D - 1.0), m = 2.0 * c / D, q = 1.0 + x * x;
  return {b + 0.5 * D + 2.0 * std::atan(x), 2.0 * m / q, -4.0 * m * m * x / (q * q),
          -4.0 * m * m * m * (1.0 - 3.0 * x * x) / (q * q * q)};
}

// d^k/dx^k cos x and sin x.
double dcos(double x, int k) { return std::cos(x + 0.5 * M_PI * k); }
double dsin(double x, int k) { return std::sin(x + 0.5 * M_PI * k); }

struct ClosedForm {
  std::string name;
  std::function<std::shared_ptr<const ParametricSurface>()> make;
  // d^(i+j) F / dlon^i dlat^j at (lon, lat), i + j <= 3.
  std::function<Vec3(double lon, double lat, int i, int j)> partial;
  // lat = arcAngleAt(lat0, lat1, v) when latIsArc, else lat = v.
  bool latIsArc = true;
  double lat0 = 0, lat1 = 0;
  double poleMargin = 0;  // v kept this far from the domain's v ends (poles)
};
void PrintTo(const ClosedForm& f, std::ostream* os) { *os << f.name; }

Vec3 spherePartial(const Vec3& c, double r, double lon, double lat, int i, int j) {
  const Vec3 d = r * Vec3(dcos(lat, j) * dcos(lon, i), dcos(lat, j) * dsin(lon, i), i == 0 ? dsin(lat, j) : 0.0);
  return i + j == 0 ? Vec3(c + d) : d;
}

std::vector<ClosedForm> closedForms() {
  std::vector<ClosedForm> out;
  const Vec3 sc(0.3, -0.2, 0.1);
  const double sr = 1.7;
  {
    ClosedForm f;
    f.name = "sphere";
    f.make = [=] { return std::make_shared<const NurbsSurface>(sphere(sc, sr)); };
    f.partial = [=](double lon, double lat, int i, int j) { return spherePartial(sc, sr, lon, lat, i, j); };
    f.lat0 = -0.5 * M_PI;
    f.lat1 = 0.5 * M_PI;
    f.poleMargin = 0.05;
    out.push_back(f);
  }
  {
    const Vec3 c(-0.5, 0.25, 1.0);
    const double R = 3.0, r = 1.2;
    ClosedForm f;
    f.name = "torus";
    f.make = [=] { return std::make_shared<const NurbsSurface>(torus(c, R, r)); };
    f.partial = [=](double lon, double lat, int i, int j) {
      const double rho = j == 0 ? R + r * std::cos(lat) : r * dcos(lat, j);
      const Vec3 d(rho * dcos(lon, i), rho * dsin(lon, i), i == 0 ? r * dsin(lat, j) : 0.0);
      return i + j == 0 ? Vec3(c + d) : d;
    };
    f.lat0 = 0.0;
    f.lat1 = 2.0 * M_PI;
    out.push_back(f);
  }
  {
    const Vec3 b(1.0, 2.0, 3.0);
    const double r = 0.8;
    ClosedForm f;
    f.name = "cylinder";
    f.make = [=] { return std::make_shared<const NurbsSurface>(cylinder(b, r, -1.0, 2.0)); };
    f.partial = [=](double lon, double z, int i, int j) {
      Vec3 d = Vec3::Zero();
      if (j == 0) d = Vec3(r * dcos(lon, i), r * dsin(lon, i), i == 0 ? z : 0.0);
      if (j == 1 && i == 0) d = Vec3::UnitZ();
      return i + j == 0 ? Vec3(b + d) : d;
    };
    f.latIsArc = false;
    out.push_back(f);
  }
  // Triaxial ellipsoid: the sphere under a scaling, as transformed control
  // points (NURBS) and as a TransformedSurface over the sphere.
  const Eigen::Affine3d scale(Eigen::Scaling(1.3, 0.7, 2.1));
  for (const bool wrapped : {false, true}) {
    ClosedForm f;
    f.name = wrapped ? "ellipsoid_wrapped" : "ellipsoid";
    f.make = [=]() -> std::shared_ptr<const ParametricSurface> {
      if (wrapped)
        return std::make_shared<const TransformedSurface>(std::make_shared<const NurbsSurface>(sphere(sc, sr)), scale);
      return std::make_shared<const NurbsSurface>(sphere(sc, sr).transformed(scale));
    };
    f.partial = [=](double lon, double lat, int i, int j) {
      const Vec3 d = spherePartial(sc, sr, lon, lat, i, j);
      return Vec3(i + j == 0 ? Vec3(scale * d) : Vec3(scale.linear() * d));
    };
    f.lat0 = -0.5 * M_PI;
    f.lat1 = 0.5 * M_PI;
    f.poleMargin = 0.05;
    out.push_back(f);
  }
  return out;
}

// S(u, v) and its partials to third order by the chain rule (Faa di Bruno)
// from F's partials and the angle jets: with F_ij = d^(i+j) F / dlon^i dlat^j,
//   S_u = F_10 a', S_uu = F_20 a'^2 + F_10 a'', S_uuu = F_30 a'^3 + 3 F_20 a' a'' + F_10 a''',
//   S_uv = F_11 a' b', S_uuv = (F_21 a'^2 + F_11 a'') b', ... (a = lon(u), b = lat(v)).
SurfaceJet3 closedFormJet(const ClosedForm& f, double u, double v) {
  const AngleJet a = arcAngleJet(0.0, 2.0 * M_PI, u);
  const AngleJet b = f.latIsArc ? arcAngleJet(f.lat0, f.lat1, v) : AngleJet{v, 1.0, 0.0, 0.0};
  const auto F = [&](int i, int j) { return f.partial(a.a, b.a, i, j); };
  SurfaceJet3 r;
  r.d.p = F(0, 0);
  r.d.su = F(1, 0) * a.d1;
  r.d.sv = F(0, 1) * b.d1;
  r.d.suu = F(2, 0) * a.d1 * a.d1 + F(1, 0) * a.d2;
  r.d.suv = F(1, 1) * a.d1 * b.d1;
  r.d.svv = F(0, 2) * b.d1 * b.d1 + F(0, 1) * b.d2;
  r.suuu = F(3, 0) * a.d1 * a.d1 * a.d1 + 3.0 * F(2, 0) * a.d1 * a.d2 + F(1, 0) * a.d3;
  r.suuv = (F(2, 1) * a.d1 * a.d1 + F(1, 1) * a.d2) * b.d1;
  r.suvv = a.d1 * (F(1, 2) * b.d1 * b.d1 + F(1, 1) * b.d2);
  r.svvv = F(0, 3) * b.d1 * b.d1 * b.d1 + 3.0 * F(0, 2) * b.d1 * b.d2 + F(0, 1) * b.d3;
  return r;
}

// Random (u, v) at least `margin` (a fraction of the domain's width or
// height) from knots and domain ends, and poleMargin from the v ends: the
// angle parameter is smooth only inside a segment.
std::vector<Vec2> samples(const ParametricSurface& s, const ClosedForm& f, double margin, int count, Rng& rng) {
  const Domain d = s.domain();
  const auto clear = [](double t, double lo, double hi, std::vector<double> breaks, double m) {
    breaks.push_back(lo);
    breaks.push_back(hi);
    for (double k : breaks)
      if (std::abs(t - k) < m) return false;
    return true;
  };
  const std::vector<double> bu = s.breaksU(), bv = s.breaksV();
  std::vector<Vec2> out;
  while (static_cast<int>(out.size()) < count) {
    const double u = rng.uniform(d.u0, d.u1), v = rng.uniform(d.v0 + f.poleMargin, d.v1 - f.poleMargin);
    if (clear(u, d.u0, d.u1, bu, margin * d.width()) && clear(v, d.v0, d.v1, bv, margin * d.height()))
      out.emplace_back(u, v);
  }
  return out;
}

double maxThird(const SurfaceJet3& j) { return std::max({j.suuu.norm(), j.suuv.norm(), j.suvv.norm(), j.svvv.norm()}); }

class ThirdDerivatives : public testing::TestWithParam<ClosedForm> {};

TEST_P(ThirdDerivatives, MatchClosedForms) {
  const ClosedForm& f = GetParam();
  const std::shared_ptr<const ParametricSurface> s = f.make();
  Rng rng(97);
  const double scale = s->bounds().diagonal();
  for (const Vec2& q : samples(*s, f, 1e-6, 400, rng)) {
    const double u = q.x(), v = q.y();
    const SurfaceJet3 want = closedFormJet(f, u, v), got = s->jet3(u, v);
    const double s1 = std::max(want.d.su.norm(), want.d.sv.norm());
    const double s2 = std::max({want.d.suu.norm(), want.d.suv.norm(), want.d.svv.norm()});
    const double s3 = maxThird(want);
    EXPECT_LE((got.d.p - want.d.p).norm(), 1e-12 * scale) << u << " " << v;
    EXPECT_LE((got.d.su - want.d.su).norm(), 1e-10 * s1) << "S_u at " << u << " " << v;
    EXPECT_LE((got.d.sv - want.d.sv).norm(), 1e-10 * s1) << "S_v at " << u << " " << v;
    EXPECT_LE((got.d.suu - want.d.suu).norm(), 1e-10 * s2) << "S_uu at " << u << " " << v;
    EXPECT_LE((got.d.suv - want.d.suv).norm(), 1e-10 * s2) << "S_uv at " << u << " " << v;
    EXPECT_LE((got.d.svv - want.d.svv).norm(), 1e-10 * s2) << "S_vv at " << u << " " << v;
    EXPECT_LE((got.suuu - want.suuu).norm(), 1e-9 * s3) << "S_uuu at " << u << " " << v;
    EXPECT_LE((got.suuv - want.suuv).norm(), 1e-9 * s3) << "S_uuv at " << u << " " << v;
    EXPECT_LE((got.suvv - want.suvv).norm(), 1e-9 * s3) << "S_uvv at " << u << " " << v;
    EXPECT_LE((got.svvv - want.svvv).norm(), 1e-9 * s3) << "S_vvv at " << u << " " << v;
  }
}

// A surface that answers derivs() through another but keeps the default
// (finite-difference) jet3.
class DefaultJet3 : public ParametricSurface {
 public:
  explicit DefaultJet3(std::shared_ptr<const ParametricSurface> s) : s_(std::move(s)) {}
  Domain domain() const override { return s_->domain(); }
  bool periodicU() const override { return s_->periodicU(); }
  bool periodicV() const override { return s_->periodicV(); }
  SurfaceDerivs derivs(double u, double v, int order = 2) const override { return s_->derivs(u, v, order); }
  Box3 bounds() const override { return s_->bounds(); }
  std::vector<double> breaksU() const override { return s_->breaksU(); }
  std::vector<double> breaksV() const override { return s_->breaksV(); }

 private:
  std::shared_ptr<const ParametricSurface> s_;
};

TEST_P(ThirdDerivatives, DefaultFiniteDifferencesMatchExact) {
  const std::shared_ptr<const ParametricSurface> s = GetParam().make();
  const DefaultJet3 fd(s);
  Rng rng(98);
  // Far enough from knots that the difference steps (1e-5 of the domain)
  // stay within one segment.
  for (const Vec2& q : samples(*s, GetParam(), 1e-3, 200, rng)) {
    const double u = q.x(), v = q.y();
    const SurfaceJet3 exact = s->jet3(u, v), approx = fd.jet3(u, v);
    const SurfaceDerivs d = s->derivs(u, v, 2);
    EXPECT_EQ(approx.d.p, d.p);
    EXPECT_EQ(approx.d.suu, d.suu);
    const double s3 = maxThird(exact);
    EXPECT_LE((approx.suuu - exact.suuu).norm(), 1e-5 * s3) << "S_uuu at " << u << " " << v;
    EXPECT_LE((approx.suuv - exact.suuv).norm(), 1e-5 * s3) << "S_uuv at " << u << " " << v;
    EXPECT_LE((approx.suvv - exact.suvv).norm(), 1e-5 * s3) << "S_uvv at " << u << " " << v;
    EXPECT_LE((approx.svvv - exact.svvv).norm(), 1e-5 * s3) << "S_vvv at " << u << " " << v;
  }
}

INSTANTIATE_TEST_SUITE_P(ClosedForms, ThirdDerivatives, testing::ValuesIn(closedForms()),
                         [](const testing::TestParamInfo<ClosedForm>& i) { return i.param.name; });

}  // namespace
}  // namespace silimp
