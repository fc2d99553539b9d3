// Knot vectors of B-splines: validation, spans, clamped/unclamped/periodic forms.
// Background for the rational surfaces of paper §2.2 (Piegl & Tiller ch. 2).
#pragma once

#include <string>
#include <vector>

namespace silimp {

constexpr int kMaxDegree = 15;

// Checks a flat knot vector for `poles` control points of `degree`:
// 1 <= degree <= 15, finite, non-decreasing, count = poles + degree + 1,
// interior multiplicities <= degree, end multiplicities <= degree + 1, and a
// non-empty domain [t_p, t_n]. Throws InputError naming `what` and the problem.
void validateKnots(const std::vector<double>& knots, int degree, int poles, const std::string& what);

// Span index s with t_s <= t < t_{s+1} inside the domain [t_p, t_n]
// (t clamped to it; the last span for t = t_n). Binary search.
int findSpan(const std::vector<double>& knots, int degree, int poles, double t);

// Multiplicity of the value t among the knots (exact comparison).
int knotMultiplicity(const std::vector<double>& knots, double t);

// Uniform clamped knots on [a, b] for `poles` control points.
std::vector<double> clampedUniformKnots(int degree, int poles, double a = 0.0, double b = 1.0);

// Clamped knots from distinct breakpoints (a Bézier-compatible piecewise form):
// ends with multiplicity degree+1, interior breakpoints with `interiorMult`.
std::vector<double> clampedKnotsFromBreaks(int degree, const std::vector<double>& breaks, int interiorMult);

// Uniform unclamped knots t_i = i (shifted so that the domain starts at 0).
std::vector<double> unclampedUniformKnots(int degree, int poles);

// True when the first and last degree+1 knots are all equal.
bool isClamped(const std::vector<double>& knots, int degree);

// A periodic (closed) B-spline given by `n` distinct poles P_0..P_{n-1} and
// n+1 periodic knots k_0 < ... < k_n (one period; the pattern repeats with
// period k_n - k_0) becomes an ordinary unclamped B-spline with n+degree
// poles (the first `degree` poles appended again) whose domain is [k_0, k_n].
// Returns the flat knot vector of length n + 2*degree + 1.
std::vector<double> periodicToFlatKnots(const std::vector<double>& periodKnots, int degree);

}  // namespace silimp
