#include "nurbs/knots.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace silimp {

void validateKnots(const std::vector<double>& knots, int degree, int poles, const std::string& what) {
  auto fail = [&](const std::string& why) { throw InputError(what + ": " + why); };
  if (degree < 1 || degree > kMaxDegree)
    fail("degree " + std::to_string(degree) + " outside 1.." + std::to_string(kMaxDegree));
  if (poles < degree + 1)
    fail(std::to_string(poles) + " poles is too few for degree " + std::to_string(degree));
  const std::size_t want = static_cast<std::size_t>(poles + degree + 1);
  if (knots.size() != want)
    fail("knot count " + std::to_string(knots.size()) + " != poles + degree + 1 = " + std::to_string(want));
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) fail("knot " + std::to_string(i) + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1]) fail("knots decrease at index " + std::to_string(i));
  }
  for (std::size_t i = 0; i < knots.size();) {
    std::size_t j = i;
    while (j < knots.size() && knots[j] == knots[i]) ++j;
    const int mult = static_cast<int>(j - i);
    if (mult > degree + 1)
      fail("knot " + std::to_string(knots[i]) + " has multiplicity " + std::to_string(mult) + " > degree + 1");
    // Inside the domain a knot of multiplicity degree + 1 would break the
    // curve apart (the basis is not even continuous there).
    if (mult > degree && knots[i] > knots[degree] && knots[i] < knots[poles])
      fail("interior knot " + std::to_string(knots[i]) + " has multiplicity " + std::to_string(mult) +
           " > degree " + std::to_string(degree));
    i = j;
  }
  if (!(knots[poles] > knots[degree])) fail("empty parameter domain");
}

int findSpan(const std::vector<double>& knots, int degree, int poles, double t) {
  const double lo = knots[degree], hi = knots[poles];
  if (!(t > lo)) {
    // First non-empty span at the start.
    int s = degree;
    while (s < poles - 1 && knots[s + 1] <= lo) ++s;
    return s;
  }
  if (t >= hi) {
    // Last non-empty span.
    int s = poles - 1;
    while (s > degree && knots[s] >= hi) --s;
    return s;
  }
  // The last s in [p, n) with t_s <= t (so t < t_{s+1}). Random queries
  // make a branching search mispredict at every step (~40 ns on 50 spans),
  // so: a guess from the parameter's position in the domain, exact for
  // uniform knots and usually one step off otherwise, then a branch-free
  // bisection when the guess misses. The guess is checked with branches on
  // purpose: predicted, they let the evaluation run on with the span before
  // the knots are loaded (a branch-free check would make it wait).
  const double* U = knots.data();
  const int spans = poles - degree;
  // (The scale does not depend on t: its division is off the critical path.)
  int s = degree + static_cast<int>((t - lo) * (spans / (hi - lo)));
  s = std::min(std::max(s, degree), poles - 1);
  if (U[s] <= t) {
    if (t < U[s + 1]) return s;
    if (s + 2 <= poles && t < U[s + 2]) return s + 1;
  } else if (U[s - 1] <= t) {
    return s - 1;
  }
  const double* base = U + degree;  // base[0] <= t < U[poles]
  int len = spans + 1;
  while (len > 1) {
    const int half = len / 2;
    base = base[half] <= t ? base + half : base;
    len -= half;
  }
  return static_cast<int>(base - U);
}

int knotMultiplicity(const std::vector<double>& knots, double t) {
  return static_cast<int>(std::count(knots.begin(), knots.end(), t));
}

std::vector<double> clampedUniformKnots(int degree, int poles, double a, double b) {
  std::vector<double> k;
  k.reserve(static_cast<std::size_t>(poles + degree + 1));
  const int spans = poles - degree;
  for (int i = 0; i <= degree; ++i) k.push_back(a);
  for (int i = 1; i < spans; ++i) k.push_back(a + (b - a) * double(i) / double(spans));
  for (int i = 0; i <= degree; ++i) k.push_back(b);
  return k;
}

std::vector<double> clampedKnotsFromBreaks(int degree, const std::vector<double>& breaks, int interiorMult) {
  std::vector<double> k;
  for (int i = 0; i <= degree; ++i) k.push_back(breaks.front());
  for (std::size_t b = 1; b + 1 < breaks.size(); ++b)
    for (int i = 0; i < interiorMult; ++i) k.push_back(breaks[b]);
  for (int i = 0; i <= degree; ++i) k.push_back(breaks.back());
  return k;
}

std::vector<double> unclampedUniformKnots(int degree, int poles) {
  std::vector<double> k;
  for (int i = 0; i < poles + degree + 1; ++i) k.push_back(double(i - degree));
  return k;
}

bool isClamped(const std::vector<double>& knots, int degree) {
  const std::size_t n = knots.size();
  if (n < 2 * static_cast<std::size_t>(degree + 1)) return false;
  for (int i = 1; i <= degree; ++i)
    if (knots[i] != knots[0] || knots[n - 1 - i] != knots[n - 1]) return false;
  return true;
}

std::vector<double> periodicToFlatKnots(const std::vector<double>& periodKnots, int degree) {
  if (periodKnots.size() < 2) throw InputError("periodic knots: need at least two");
  const std::size_t n = periodKnots.size() - 1;  // distinct poles
  const double period = periodKnots.back() - periodKnots.front();
  // Knot differences repeat with period n; extend degree knots on each side.
  auto knotAt = [&](long i) {
    long q = i / static_cast<long>(n), r = i % static_cast<long>(n);
    if (r < 0) { r += static_cast<long>(n); --q; }
    return periodKnots[static_cast<std::size_t>(r)] + double(q) * period;
  };
  std::vector<double> flat;
  for (long i = -degree; i <= static_cast<long>(n) + degree; ++i) flat.push_back(knotAt(i));
  return flat;
}

}  // namespace silimp
