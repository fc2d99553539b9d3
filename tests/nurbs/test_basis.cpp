// B-spline basis: partition of unity, derivative sums, agreement with an
// independent Cox-de Boor recursion, spans, and knot validation messages.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "families.hpp"
#include "nurbs/basis.hpp"
#include "nurbs/curve.hpp"
#include "nurbs/knots.hpp"
#include "nurbs/surface.hpp"

namespace silimp {
namespace {

enum class Kind { Clamped, Unclamped, PeriodicFlat };

struct BasisCase {
  Kind kind;
  int degree;
};

std::string caseName(const testing::TestParamInfo<BasisCase>& info) {
  const char* k[] = {"clamped", "unclamped", "periodic"};
  return std::string(k[static_cast<int>(info.param.kind)]) + "_p" + std::to_string(info.param.degree);
}

// Knots and pole count for a case.
std::pair<std::vector<double>, int> makeKnots(const BasisCase& c, Rng& rng) {
  const int p = c.degree;
  if (c.kind == Kind::PeriodicFlat) {
    const int n = p + 2 + static_cast<int>(rng.below(4));  // distinct poles
    std::vector<double> period{rng.uniform(-1, 1)};
    for (int i = 0; i < n; ++i) period.push_back(period.back() + rng.uniform(0.2, 1.0));
    return {periodicToFlatKnots(period, p), n + p};
  }
  const int poles = p + 1 + static_cast<int>(rng.below(6));
  const test::KnotKind kind = c.kind == Kind::Clamped ? test::KnotKind::Clamped : test::KnotKind::Unclamped;
  return {test::randomKnots(rng, p, poles, kind, std::max(1, p)), poles};
}

// Textbook recursion N_{i,p}(t) on [t_i, t_{i+p+1}) (independent of
// basis.cpp's triangular scheme); the last domain point belongs to the last
// non-empty span, as in findSpan.
double coxDeBoor(const std::vector<double>& U, int i, int p, double t, int span) {
  if (p == 0) return i == span ? 1.0 : 0.0;
  double v = 0.0;
  if (U[i + p] > U[i]) v += (t - U[i]) / (U[i + p] - U[i]) * coxDeBoor(U, i, p - 1, t, span);
  if (U[i + p + 1] > U[i + 1]) v += (U[i + p + 1] - t) / (U[i + p + 1] - U[i + 1]) * coxDeBoor(U, i + 1, p - 1, t, span);
  return v;
}

// d^k/dt^k N_{i,p} by the derivative recursion (P&T eq. 2.9).
double coxDeBoorDeriv(const std::vector<double>& U, int i, int p, int k, double t, int span) {
  if (k == 0) return coxDeBoor(U, i, p, t, span);
  if (p == 0) return 0.0;
  double v = 0.0;
  if (U[i + p] > U[i]) v += p / (U[i + p] - U[i]) * coxDeBoorDeriv(U, i, p - 1, k - 1, t, span);
  if (U[i + p + 1] > U[i + 1]) v -= p / (U[i + p + 1] - U[i + 1]) * coxDeBoorDeriv(U, i + 1, p - 1, k - 1, t, span);
  return v;
}

class BasisTest : public testing::TestWithParam<BasisCase> {};

TEST_P(BasisTest, PartitionOfUnityAndDerivativeSums) {
  Rng rng(42, static_cast<std::uint64_t>(GetParam().degree * 10 + static_cast<int>(GetParam().kind)));
  const int p = GetParam().degree;
  for (int trial = 0; trial < 5; ++trial) {
    const auto [U, n] = makeKnots(GetParam(), rng);
    validateKnots(U, p, n, "test");
    const double lo = U[p], hi = U[n];
    std::vector<double> ts = {lo, hi};
    for (int k = 0; k < 40; ++k) ts.push_back(rng.uniform(lo, hi));
    for (int k = p; k <= n; ++k) ts.push_back(U[k]);  // every knot in the domain
    for (double t : ts) {
      const int span = findSpan(U, p, n, t);
      ASSERT_GE(span, p);
      ASSERT_LT(span, n);
      ASSERT_TRUE(U[span] <= t && (t < U[span + 1] || (t == hi && U[span + 1] == hi))) << "t=" << t;
      std::vector<double> d((p + 1) * (p + 1));
      basisDerivsAny(U, p, span, t, p, d.data());
      double sum = 0.0;
      for (int j = 0; j <= p; ++j) {
        EXPECT_GE(d[j], -1e-15);
        sum += d[j];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "t=" << t;
      for (int k = 1; k <= p; ++k) {
        double s = 0.0, mag = 0.0;
        for (int j = 0; j <= p; ++j) {
          s += d[k * (p + 1) + j];
          mag += std::abs(d[k * (p + 1) + j]);
        }
        EXPECT_LE(std::abs(s), 1e-12 * std::max(mag, 1.0)) << "order " << k << " t=" << t;
      }
    }
  }
}

TEST_P(BasisTest, MatchesCoxDeBoorRecursion) {
  Rng rng(7, static_cast<std::uint64_t>(GetParam().degree * 10 + static_cast<int>(GetParam().kind)));
  const int p = GetParam().degree;
  for (int trial = 0; trial < 3; ++trial) {
    const auto [U, n] = makeKnots(GetParam(), rng);
    for (int s = 0; s < 30; ++s) {
      const double t = rng.uniform(U[p], U[n]);
      const int span = findSpan(U, p, n, t);
      std::vector<double> d((p + 1) * (p + 1));
      const int order = std::min(p, 3);
      basisDerivsAny(U, p, span, t, order, d.data());
      for (int k = 0; k <= order; ++k) {
        double scale = 0.0;
        for (int j = 0; j <= p; ++j) scale = std::max(scale, std::abs(coxDeBoorDeriv(U, span - p + j, p, k, t, span)));
        for (int j = 0; j <= p; ++j)
          EXPECT_NEAR(d[k * (p + 1) + j], coxDeBoorDeriv(U, span - p + j, p, k, t, span), 1e-12 * std::max(scale, 1.0))
              << "k=" << k << " j=" << j << " t=" << t;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Knots, BasisTest,
                         testing::ValuesIn([] {
                           std::vector<BasisCase> v;
                           for (Kind k : {Kind::Clamped, Kind::Unclamped, Kind::PeriodicFlat})
                             for (int p : {1, 2, 3, 4, 5, 7}) v.push_back({k, p});
                           return v;
                         }()),
                         caseName);

// ---- the fast forms against Piegl & Tiller A2.3 (basisDerivsAny) ----

// Largest |entry| of row k of a (p+1)-wide table: the scale of that order.
double rowScale(const double* row, int p) {
  double m = 0.0;
  for (int j = 0; j <= p; ++j) m = std::max(m, std::abs(row[j]));
  return m;
}

struct FastCase {
  int degree;
  test::KnotKind kind;
};

class FastBasisTest : public testing::TestWithParam<FastCase> {};

// basisDerivs (degree-specialised up to kFixedDegreeMax, run-time degree
// above) and the run-time-degree basisFast<0, ORDER> for every degree, on
// random knots with interior multiplicities up to the degree, at random
// points, at every knot of the domain and at its ends.
TEST_P(FastBasisTest, EqualsTheGenericKernel) {
  const int p = GetParam().degree;
  Rng rng(31, static_cast<std::uint64_t>(p * 10 + static_cast<int>(GetParam().kind)));
  for (int trial = 0; trial < 8; ++trial) {
    const int n = p + 1 + static_cast<int>(rng.below(3 * p + 4));
    const std::vector<double> U = test::randomKnots(rng, p, n, GetParam().kind, p);
    validateKnots(U, p, n, "test");
    std::vector<double> ts = {U[p], U[n]};
    for (int k = p; k <= n; ++k) ts.push_back(U[k]);
    for (int k = 0; k < 30; ++k) ts.push_back(rng.uniform(U[p], U[n]));
    for (double t : ts) {
      const int span = findSpan(U, p, n, t);
      std::vector<double> ref((p + 1) * (p + 1));
      basisDerivsAny(U, p, span, t, std::min(p, 2), ref.data());
      for (int order = 0; order <= 2; ++order) {
        BasisDerivs b;
        basisDerivs(U, p, span, t, order, b);
        double dyn[3 * BasisDerivs::kStride];
        if (order == 0) basisFast<0, 0>(U.data(), p, span, t, dyn, BasisDerivs::kStride);
        if (order == 1) basisFast<0, 1>(U.data(), p, span, t, dyn, BasisDerivs::kStride);
        if (order == 2) basisFast<0, 2>(U.data(), p, span, t, dyn, BasisDerivs::kStride);
        for (int k = 0; k <= order; ++k) {
          const double scale = k <= p ? rowScale(&ref[k * (p + 1)], p) : 0.0;
          for (int j = 0; j <= p; ++j) {
            const double want = k <= p ? ref[k * (p + 1) + j] : 0.0;
            EXPECT_LE(std::abs(b(k, j) - want), 1e-14 * scale) << "k=" << k << " j=" << j << " t=" << t;
            EXPECT_LE(std::abs(dyn[k * BasisDerivs::kStride + j] - want), 1e-14 * scale)
                << "run-time degree, k=" << k << " j=" << j << " t=" << t;
          }
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Degrees, FastBasisTest,
                         testing::ValuesIn([] {
                           std::vector<FastCase> v;
                           for (int p = 1; p <= kMaxDegree; ++p)
                             for (test::KnotKind k : {test::KnotKind::Clamped, test::KnotKind::Unclamped})
                               v.push_back({p, k});
                           return v;
                         }()),
                         [](const testing::TestParamInfo<FastCase>& i) {
                           return std::string(i.param.kind == test::KnotKind::Clamped ? "clamped" : "unclamped") +
                                  "_p" + std::to_string(i.param.degree);
                         });

// findSpan's guess-and-bisect against the definition (the last s in
// [p, n) with t_s <= t), on uniform knots (the guess is exact), clustered
// knots (the guess misses by many spans) and repeated ones, at and between
// knots, at the ends, outside the domain and at NaN.
TEST(FindSpan, EqualsTheDefinition) {
  Rng rng(32);
  // Linear scans; at (or beyond) the ends, the first or last non-empty span.
  auto reference = [](const std::vector<double>& U, int p, int n, double t) {
    int s = p;
    if (!(t > U[p])) {
      while (U[s + 1] == U[s]) ++s;
    } else if (t >= U[n]) {
      s = n - 1;
      while (U[s + 1] == U[s]) --s;
    } else {
      while (U[s + 1] <= t) ++s;
    }
    return s;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const int p = 1 + static_cast<int>(rng.below(5));
    const int n = p + 1 + static_cast<int>(rng.below(60));
    std::vector<double> U;
    switch (trial % 3) {
      case 0: U = clampedUniformKnots(p, n, -1.0, 2.0); break;
      case 1: U = test::randomKnots(rng, p, n, test::KnotKind::Unclamped, p); break;
      default: {  // most knots crowded near the start
        std::vector<double> breaks = {0.0};
        for (int i = 1; i < n - p; ++i) breaks.push_back(std::pow(double(i) / (n - p), 4.0));
        breaks.push_back(1.0);
        U = clampedKnotsFromBreaks(p, breaks, 1);
        break;
      }
    }
    ASSERT_NO_THROW(validateKnots(U, p, n, "test")) << trial;
    std::vector<double> ts = {U[p], U[n], U[p] - 1.0, U[n] + 1.0, std::nan("")};
    for (double k : U) ts.insert(ts.end(), {k, std::nextafter(k, -1e300), std::nextafter(k, 1e300)});
    for (int k = 0; k < 40; ++k) ts.push_back(rng.uniform(U[p], U[n]));
    for (double t : ts) ASSERT_EQ(findSpan(U, p, n, t), reference(U, p, n, t)) << "trial " << trial << " t=" << t;
  }
}

TEST(PeriodicKnots, FlatVectorRepeatsThePeriod) {
  const std::vector<double> period = {0.0, 0.5, 1.25, 2.0, 3.0};
  const int p = 3;
  const std::vector<double> flat = periodicToFlatKnots(period, p);
  ASSERT_EQ(flat.size(), period.size() - 1 + 2 * p + 1);
  const double T = 3.0;
  for (std::size_t i = 0; i + 4 < flat.size(); ++i) EXPECT_NEAR(flat[i + 4] - flat[i], T, 1e-15);
  EXPECT_EQ(flat[p], 0.0);
  EXPECT_EQ(flat[flat.size() - 1 - p], 3.0);
}

// ---- validation messages ----

struct BadKnots {
  std::string name;
  std::vector<double> knots;
  int degree, poles;
  std::string expect;  // a phrase the message must contain
};

class KnotValidation : public testing::TestWithParam<BadKnots> {};

TEST_P(KnotValidation, NamesTheProblem) {
  const BadKnots& c = GetParam();
  try {
    validateKnots(c.knots, c.degree, c.poles, "u knots");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
    EXPECT_NE(msg.find("u knots"), std::string::npos) << msg;
  }
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(
    Errors, KnotValidation,
    testing::Values(BadKnots{"decreasing", {0, 0, 0, 0.6, 0.4, 1, 1, 1}, 2, 5, "decrease"},
                    BadKnots{"count", {0, 0, 0, 0.5, 1, 1, 1}, 2, 5, "knot count"},
                    BadKnots{"nan", {0, 0, 0, kNaN, 1, 1, 1}, 2, 4, "not finite"},
                    BadKnots{"inf", {0, 0, 0, 0.5, 1, 1, std::numeric_limits<double>::infinity()}, 2, 4, "not finite"},
                    BadKnots{"end_multiplicity", {0, 0, 0, 0, 1, 1, 1}, 2, 4, "multiplicity"},
                    BadKnots{"interior_multiplicity", {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}, 2, 6, "interior knot"},
                    BadKnots{"degree", {0, 0, 1, 1}, 0, 3, "degree"},
                    BadKnots{"too_few_poles", {0, 0, 0, 1, 1, 1}, 3, 2, "too few"},
                    BadKnots{"empty_domain", {0, 1, 1, 2}, 1, 2, "empty"}),
    [](const testing::TestParamInfo<BadKnots>& i) { return i.param.name; });

TEST(KnotValidationOk, EndsMayHaveDegreePlusOne) {
  EXPECT_NO_THROW(validateKnots({0, 0, 0, 0.5, 0.5, 1, 1, 1}, 2, 5, "ok"));
  EXPECT_NO_THROW(validateKnots({-1, 0, 0, 0, 0.5, 1, 1, 1}, 2, 5, "ok"));  // p + 1 at the domain start
}

TEST(WeightValidation, NonPositiveAndNonFiniteAreNamed) {
  const std::vector<double> k = {0, 0, 1, 1};
  const std::vector<Vec3> poles(4, Vec3(1, 2, 3));
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([&] { NurbsSurface(1, 1, k, k, 2, 2, poles, {1, 1, 0, 1}); }).find("weight"), std::string::npos);
  EXPECT_NE(message([&] { NurbsSurface(1, 1, k, k, 2, 2, poles, {1, -2, 1, 1}); }).find("weight"), std::string::npos);
  EXPECT_NE(message([&] { NurbsSurface(1, 1, k, k, 2, 2, poles, {1, kNaN, 1, 1}); }).find("weight"),
            std::string::npos);
  EXPECT_NE(message([&] { NurbsCurve3(1, k, {Vec3(0, 0, 0), Vec3(1, 0, 0)}, {1.0, 0.0}); }).find("weight"),
            std::string::npos);
  std::vector<Vec3> bad = poles;
  bad[2].y() = kNaN;
  EXPECT_NE(message([&] { NurbsSurface(1, 1, k, k, 2, 2, bad); }).find("finite"), std::string::npos);
  EXPECT_NE(message([&] { NurbsSurface(1, 1, k, k, 2, 3, poles); }).find("poles"), std::string::npos);
  EXPECT_NE(message([&] { NurbsSurface(1, 1, {0, 0.5, 0.2, 1}, k, 2, 2, poles); }).find("surface u knots"),
            std::string::npos);
}

}  // namespace
}  // namespace silimp
