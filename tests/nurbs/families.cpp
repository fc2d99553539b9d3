#include "families.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/knots.hpp"

namespace silimp::test {

namespace {

Curvatures ordered(double a, double b) { return {std::max(a, b), std::min(a, b)}; }

}  // namespace

std::vector<Family> analyticFamilies() {
  std::vector<Family> f;
  {
    const Vec3 c(0.3, -0.2, 0.1);
    const double r = 1.7;
    Family s;
    s.name = "sphere";
    s.make = [=] { return sphere(c, r); };
    s.position = [=](double u, double v) {
      const double lon = arcAngleAt(0, 2 * M_PI, u), lat = arcAngleAt(-M_PI / 2, M_PI / 2, v);
      return Vec3(c + r * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)));
    };
    // S_uu points to the centre, n outwards: both curvatures -1/r.
    s.curvatures = [=](double, double) { return Curvatures{-1.0 / r, -1.0 / r}; };
    s.poleMargin = 0.05;
    f.push_back(s);
  }
  {
    const Vec3 c(-0.5, 0.25, 1.0);
    const double R = 3.0, r = 1.2;
    Family s;
    s.name = "torus";
    s.make = [=] { return torus(c, R, r); };
    s.position = [=](double u, double v) {
      const double lon = arcAngleAt(0, 2 * M_PI, u), lat = arcAngleAt(0, 2 * M_PI, v);
      const double rho = R + r * std::cos(lat);
      return Vec3(c + Vec3(rho * std::cos(lon), rho * std::sin(lon), r * std::sin(lat)));
    };
    s.curvatures = [=](double, double v) {
      const double lat = arcAngleAt(0, 2 * M_PI, v);
      return ordered(-1.0 / r, -std::cos(lat) / (R + r * std::cos(lat)));
    };
    f.push_back(s);
  }
  {
    const Vec3 b(1.0, 2.0, 3.0);
    const double r = 0.8;
    Family s;
    s.name = "cylinder";
    s.make = [=] { return cylinder(b, r, -1.0, 2.0); };
    s.position = [=](double u, double v) {
      const double lon = arcAngleAt(0, 2 * M_PI, u);
      return Vec3(b + Vec3(r * std::cos(lon), r * std::sin(lon), v));
    };
    s.curvatures = [=](double, double) { return Curvatures{0.0, -1.0 / r}; };
    f.push_back(s);
  }
  {
    const Vec3 b(0.0, 0.0, 0.5);
    const double r0 = 1.5, r1 = 0.5, z0 = 0.0, z1 = 2.0;
    const double k = (r1 - r0) / (z1 - z0);
    Family s;
    s.name = "cone";
    s.make = [=] { return cone(b, r0, r1, z0, z1); };
    s.position = [=](double u, double v) {
      const double lon = arcAngleAt(0, 2 * M_PI, u), rho = r0 + k * (v - z0);
      return Vec3(b + Vec3(rho * std::cos(lon), rho * std::sin(lon), v));
    };
    // The parallel circle's curvature vector -(1/rho) e_r against the unit
    // normal (e_r - k e_z) / sqrt(1 + k^2); the generators are straight.
    s.curvatures = [=](double, double v) {
      const double rho = r0 + k * (v - z0);
      return ordered(0.0, -1.0 / (rho * std::sqrt(1.0 + k * k)));
    };
    f.push_back(s);
  }
  {
    const double a = 0.7;
    Family s;
    s.name = "saddle";
    s.make = [=] { return saddle(a); };
    s.position = [=](double u, double v) { return Vec3(u, v, a * (u * u - v * v)); };
    // Monge patch z = f(x, y): K = (f_xx f_yy - f_xy^2) / W^4,
    // H = ((1 + f_y^2) f_xx - 2 f_x f_y f_xy + (1 + f_x^2) f_yy) / (2 W^3).
    s.curvatures = [=](double u, double v) {
      const double fx = 2 * a * u, fy = -2 * a * v, fxx = 2 * a, fyy = -2 * a;
      const double W2 = 1 + fx * fx + fy * fy, W = std::sqrt(W2);
      const double K = fxx * fyy / (W2 * W2);
      const double H = ((1 + fy * fy) * fxx + (1 + fx * fx) * fyy) / (2 * W2 * W);
      const double d = std::sqrt(std::max(0.0, H * H - K));
      return Curvatures{H + d, H - d};
    };
    f.push_back(s);
  }
  return f;
}

std::vector<double> randomKnots(Rng& rng, int degree, int poles, KnotKind kind, int maxInteriorMult) {
  const double a = rng.uniform(-1.0, 1.0), len = rng.uniform(0.5, 3.0);
  std::vector<double> k;
  if (kind == KnotKind::Clamped) {
    const int interior = poles - degree - 1;
    std::vector<double> in;
    while (static_cast<int>(in.size()) < interior) {
      const double t = a + len * rng.uniform(0.05, 0.95);
      bool close = false;  // keep spans from getting tiny
      for (double x : in) close = close || std::abs(x - t) < 0.04 * len;
      if (close) continue;
      const int room = interior - static_cast<int>(in.size());
      const int mult = std::min(room, 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(maxInteriorMult))));
      in.insert(in.end(), mult, t);
    }
    std::sort(in.begin(), in.end());
    k.assign(degree + 1, a);
    k.insert(k.end(), in.begin(), in.end());
    k.insert(k.end(), degree + 1, a + len);
  } else {
    // Increasing with random gaps and some repeats; drawn again until valid
    // (repeats can empty the domain [t_p, t_n]).
    const int count = poles + degree + 1;
    for (;;) {
      k.clear();
      double t = a;
      while (static_cast<int>(k.size()) < count) {
        const int room = count - static_cast<int>(k.size());
        const bool inside = !k.empty() && room > 1;
        const int mult = inside ? std::min(room - 1, 1 + static_cast<int>(rng.below(maxInteriorMult))) : 1;
        k.insert(k.end(), mult, t);
        t += len * rng.uniform(0.3, 1.0) / double(poles);
      }
      try {
        validateKnots(k, degree, poles, "random knots");
        break;
      } catch (const InputError&) {
      }
    }
  }
  return k;
}

NurbsSurface randomSurface(int degreeU, int degreeV, std::uint64_t seed, bool rational, KnotKind kind) {
  Rng rng(seed, 17);
  const int nU = degreeU + 1 + static_cast<int>(rng.below(4));
  const int nV = degreeV + 1 + static_cast<int>(rng.below(4));
  const std::vector<double> ku = randomKnots(rng, degreeU, nU, kind, std::max(1, degreeU - 1));
  const std::vector<double> kv = randomKnots(rng, degreeV, nV, kind, std::max(1, degreeV - 1));
  std::vector<Vec3> poles;
  std::vector<double> weights;
  for (int i = 0; i < nU; ++i)
    for (int j = 0; j < nV; ++j) {
      const double x = 2.0 * i / (nU - 1) + rng.uniform(-0.15, 0.15);
      const double y = 2.0 * j / (nV - 1) + rng.uniform(-0.15, 0.15);
      poles.emplace_back(x, y, rng.uniform(-0.5, 0.5));
      weights.push_back(rational ? rng.uniform(0.5, 2.0) : 1.0);
    }
  return NurbsSurface(degreeU, degreeV, ku, kv, nU, nV, poles, weights);
}

std::vector<Family> randomFamilies() {
  struct Spec {
    int p, q;
    bool rational;
    KnotKind kind;
  };
  const Spec specs[] = {{1, 1, true, KnotKind::Clamped},   {1, 3, true, KnotKind::Clamped},
                        {2, 2, true, KnotKind::Clamped},   {2, 5, true, KnotKind::Clamped},
                        {3, 3, true, KnotKind::Clamped},   {3, 3, false, KnotKind::Clamped},
                        {4, 2, true, KnotKind::Clamped},   {5, 5, true, KnotKind::Clamped},
                        {5, 1, false, KnotKind::Clamped},  {3, 2, true, KnotKind::Unclamped},
                        {4, 4, false, KnotKind::Unclamped}};
  std::vector<Family> f;
  std::uint64_t seed = 1000;
  for (const Spec& s : specs) {
    Family fam;
    fam.name = std::string(s.rational ? "rational" : "poly") + std::to_string(s.p) + "x" + std::to_string(s.q) +
               (s.kind == KnotKind::Unclamped ? "_unclamped" : "");
    const std::uint64_t sd = seed++;
    fam.make = [s, sd] { return randomSurface(s.p, s.q, sd, s.rational, s.kind); };
    f.push_back(fam);
  }
  return f;
}

std::vector<Family> allFamilies() {
  std::vector<Family> f = analyticFamilies();
  for (Family& r : randomFamilies()) f.push_back(std::move(r));
  return f;
}

std::pair<double, double> insideSpan(Rng& rng, const std::vector<double>& knots, int degree, int poles,
                                     double margin) {
  std::vector<int> spans;
  for (int k = degree; k < poles; ++k)
    if (knots[k] < knots[k + 1]) spans.push_back(k);
  const int k = spans[rng.below(spans.size())];
  const double len = knots[k + 1] - knots[k];
  return {knots[k] + len * rng.uniform(margin, 1.0 - margin), len};
}

std::string familyName(const Family& f) { return f.name; }

}  // namespace silimp::test
