// Surface families shared by the nurbs tests: the analytic ones with their
// closed forms, and seeded random rational surfaces of degrees 1-5.
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "nurbs/surface.hpp"

namespace silimp::test {

// Principal curvatures k1 >= k2 with respect to n = S_u x S_v / |S_u x S_v|.
using Curvatures = std::pair<double, double>;

struct Family {
  std::string name;
  std::function<NurbsSurface()> make;
  // Closed forms at (u, v); empty for random surfaces.
  std::function<Vec3(double, double)> position;
  std::function<Curvatures(double, double)> curvatures;
  // Sample only v in [v0 + margin, v1 - margin] for curvatures (the sphere's
  // poles make curvature ill-conditioned right next to them).
  double poleMargin = 0.0;
};

// sphere, torus, cylinder, cone, saddle (with their closed forms).
std::vector<Family> analyticFamilies();

enum class KnotKind { Clamped, Unclamped };

// A random rational (or polynomial) surface: random knots (some interior
// knots repeated up to degree - 1), poles a jittered grid, weights in
// [0.5, 2]. Deterministic in `seed`.
NurbsSurface randomSurface(int degreeU, int degreeV, std::uint64_t seed, bool rational = true,
                           KnotKind kind = KnotKind::Clamped);
// Random knot vector for `poles` poles (clamped ends or unclamped).
std::vector<double> randomKnots(Rng& rng, int degree, int poles, KnotKind kind, int maxInteriorMult);

// Random families (degree pairs 1..5) as Family records without closed forms.
std::vector<Family> randomFamilies();
// Both lists.
std::vector<Family> allFamilies();

// A parameter value strictly inside a random non-empty span, at least
// `margin` (fraction of the span) from its ends; also returns the span length.
std::pair<double, double> insideSpan(Rng& rng, const std::vector<double>& knots, int degree, int poles,
                                     double margin);

// gtest name of a family, and how gtest prints one.
std::string familyName(const Family& f);
inline void PrintTo(const Family& f, std::ostream* os) { *os << f.name; }

}  // namespace silimp::test
