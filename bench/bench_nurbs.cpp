// Full NURBS evaluation (P, S_u, S_v, S_uu, S_uv, S_vv, N, N_u, N_v) at
// single points and on 256 x 256 grids, beside OpenCASCADE's
// Geom_BSplineSurface::D2 (and its cached GeomAdaptor_Surface::D2) on the
// same surfaces and points. The counter per_point is the CPU time per point.
#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "nurbs/differential.hpp"
#include "nurbs/knots.hpp"
#include "nurbs/surface.hpp"

namespace silimp {
namespace {

// A smooth bumpy net of n x n poles, clamped uniform knots.
NurbsSurface makeSurface(int degree, int n, bool rational) {
  Rng rng(2024, static_cast<std::uint64_t>(degree * 1000 + n));
  std::vector<Vec3> poles;
  std::vector<double> weights;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = double(i) / (n - 1), y = double(j) / (n - 1);
      poles.emplace_back(x, y, 0.2 * std::sin(6.0 * x) * std::cos(5.0 * y) + 0.01 * rng.uniform(-1, 1));
      weights.push_back(rational ? rng.uniform(0.5, 2.0) : 1.0);
    }
  const std::vector<double> k = clampedUniformKnots(degree, n);
  return NurbsSurface(degree, degree, k, k, n, n, poles, rational ? weights : std::vector<double>{});
}

// OCCT's form: distinct knots with multiplicities; polynomial surfaces
// without weights so that OCCT takes its non-rational path too.
Handle(Geom_BSplineSurface) toOcct(const NurbsSurface& s) {
  auto split = [](const std::vector<double>& flat, TColStd_Array1OfReal& k, TColStd_Array1OfInteger& m) {
    std::vector<double> ks;
    std::vector<int> ms;
    for (double x : flat) {
      if (!ks.empty() && ks.back() == x) {
        ++ms.back();
      } else {
        ks.push_back(x);
        ms.push_back(1);
      }
    }
    k.Resize(1, static_cast<int>(ks.size()), false);
    m.Resize(1, static_cast<int>(ks.size()), false);
    for (std::size_t i = 0; i < ks.size(); ++i) {
      k(static_cast<int>(i) + 1) = ks[i];
      m(static_cast<int>(i) + 1) = ms[i];
    }
  };
  TColgp_Array2OfPnt poles(1, s.nU(), 1, s.nV());
  TColStd_Array2OfReal weights(1, s.nU(), 1, s.nV());
  for (int i = 0; i < s.nU(); ++i)
    for (int j = 0; j < s.nV(); ++j) {
      const Vec3 p = s.pole(i, j);
      poles(i + 1, j + 1) = gp_Pnt(p.x(), p.y(), p.z());
      weights(i + 1, j + 1) = s.weight(i, j);
    }
  TColStd_Array1OfReal ku(1, 1), kv(1, 1);
  TColStd_Array1OfInteger mu(1, 1), mv(1, 1);
  split(s.knotsU(), ku, mu);
  split(s.knotsV(), kv, mv);
  if (s.rational()) return new Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, s.degreeU(), s.degreeV());
  return new Geom_BSplineSurface(poles, ku, kv, mu, mv, s.degreeU(), s.degreeV());
}

enum Case { kBicubic8 = 0, kRationalBiquadratic8 = 1, kBicubic50 = 2 };

const NurbsSurface& surface(int c) {
  static const NurbsSurface s[3] = {makeSurface(3, 8, false), makeSurface(2, 8, true), makeSurface(3, 50, false)};
  return s[c];
}

const char* caseName(int c) {
  static const char* n[3] = {"bicubic_8x8", "rational_biquadratic_8x8", "bicubic_50x50"};
  return n[c];
}

constexpr int kGrid = 256;
constexpr int kPoints = 4096;

std::vector<Vec2> randomPoints(const NurbsSurface& s) {
  Rng rng(7);
  const Domain d = s.domain();
  std::vector<Vec2> p(kPoints);
  for (Vec2& x : p) x = {rng.uniform(d.u0, d.u1), rng.uniform(d.v0, d.v1)};
  return p;
}

std::vector<double> gridValues(double a, double b) {
  std::vector<double> t(kGrid);
  for (int i = 0; i < kGrid; ++i) t[i] = a + (b - a) * i / (kGrid - 1);
  return t;
}

void perPoint(benchmark::State& state, std::size_t points) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
  // Seconds per point (printed with an SI prefix: "25n" is 25 ns).
  state.counters["per_point"] = benchmark::Counter(
      double(points), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(caseName(static_cast<int>(state.range(0))));
}

// ---- single points ----

// eval(s, u, v) at each of the random points, its result kept.
template <class Eval>
void overPoints(benchmark::State& state, Eval&& eval) {
  const NurbsSurface& s = surface(static_cast<int>(state.range(0)));
  const std::vector<Vec2> pts = randomPoints(s);
  for (auto _ : state)
    for (const Vec2& p : pts) {
      const auto r = eval(s, p.x(), p.y());
      benchmark::DoNotOptimize(r);
    }
  perPoint(state, pts.size());
}

void BM_PointFull_Silimp(benchmark::State& state) {
  overPoints(state, [](const NurbsSurface& s, double u, double v) { return s.evaluate(u, v); });
}

// The parts of a full evaluation: derivatives to second and first order
// (no normal frame), and the position alone.
template <int ORDER>
void BM_PointDerivs_Silimp(benchmark::State& state) {
  overPoints(state, [](const NurbsSurface& s, double u, double v) { return s.derivs(u, v, ORDER); });
}

void BM_PointPosition_Silimp(benchmark::State& state) {
  overPoints(state, [](const NurbsSurface& s, double u, double v) { return s.point(u, v); });
}

// Full evaluations in a chain, each point a small step from the last one in
// a direction taken from its normal, as a stroke tracer walks: the latency
// of one evaluation rather than the throughput of independent ones.
void BM_PointChain_Silimp(benchmark::State& state) {
  const NurbsSurface& s = surface(static_cast<int>(state.range(0)));
  const Domain d = s.domain();
  const double h = 0.002 * std::max(d.width(), d.height());
  Vec2 p = d.center();
  for (auto _ : state)
    for (int k = 0; k < kPoints; ++k) {
      const SurfacePoint sp = s.evaluate(p.x(), p.y());
      p += h * Vec2(0.8 + sp.f.n.x(), 0.6 + sp.f.n.y());
      if (p.x() > d.u1) p.x() -= d.width();
      if (p.y() > d.v1) p.y() -= d.height();
    }
  benchmark::DoNotOptimize(p);
  perPoint(state, kPoints);
}

void BM_PointD2_OcctBSpline(benchmark::State& state) {
  const NurbsSurface& s = surface(static_cast<int>(state.range(0)));
  const Handle(Geom_BSplineSurface) g = toOcct(s);
  const std::vector<Vec2> pts = randomPoints(s);
  gp_Pnt P;
  gp_Vec du, dv, duu, dvv, duv;
  for (auto _ : state)
    for (const Vec2& p : pts) {
      g->D2(p.x(), p.y(), P, du, dv, duu, dvv, duv);
      benchmark::DoNotOptimize(P);
      benchmark::DoNotOptimize(duv);
    }
  perPoint(state, pts.size());
}

// ---- 256 x 256 grids ----

void BM_GridFull_Silimp(benchmark::State& state) {
  const NurbsSurface& s = surface(static_cast<int>(state.range(0)));
  const Domain d = s.domain();
  const std::vector<double> us = gridValues(d.u0, d.u1), vs = gridValues(d.v0, d.v1);
  std::vector<SurfaceDerivs> out(us.size() * vs.size());
  std::vector<NormalFrame> frames(out.size());
  for (auto _ : state) {
    s.derivsGrid(us, vs, out, 2);
    for (std::size_t i = 0; i < out.size(); ++i) frames[i] = normalFrame(out[i]);
    benchmark::DoNotOptimize(frames.data());
    benchmark::ClobberMemory();
  }
  perPoint(state, out.size());
}

// The same grid evaluated in strips of kStrip rows, each strip's
// derivatives and frames staying in cache, as a consumer that uses the
// results right away (importance maps, seeding) would run it. Each call
// recomputes the u basis (about 1/kStrip of a point evaluation per point).
constexpr int kStrip = 16;

void BM_GridFullStrips_Silimp(benchmark::State& state) {
  const NurbsSurface& s = surface(static_cast<int>(state.range(0)));
  const Domain d = s.domain();
  const std::vector<double> us = gridValues(d.u0, d.u1), vs = gridValues(d.v0, d.v1);
  std::vector<SurfaceDerivs> out(us.size() * kStrip);
  std::vector<NormalFrame> frames(out.size());
  for (auto _ : state)
    for (std::size_t b = 0; b < vs.size(); b += kStrip) {
      const std::size_t rows = std::min<std::size_t>(kStrip, vs.size() - b);
      s.derivsGrid(us, std::span<const double>(vs).subspan(b, rows), out, 2);
      for (std::size_t i = 0; i < rows * us.size(); ++i) frames[i] = normalFrame(out[i]);
      benchmark::DoNotOptimize(frames.data());
      benchmark::ClobberMemory();
    }
  perPoint(state, us.size() * vs.size());
}

void BM_GridDerivs_Silimp(benchmark::State& state) {
  const NurbsSurface& s = surface(static_cast<int>(state.range(0)));
  const Domain d = s.domain();
  const std::vector<double> us = gridValues(d.u0, d.u1), vs = gridValues(d.v0, d.v1);
  std::vector<SurfaceDerivs> out(us.size() * vs.size());
  for (auto _ : state) {
    s.derivsGrid(us, vs, out, 2);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  perPoint(state, out.size());
}

// OCCT's D2 over the grid, through `d2(u, v, P, Du, Dv, Duu, Dvv, Duv)`.
template <class D2>
void occtGrid(benchmark::State& state, const NurbsSurface& s, D2&& d2) {
  const Domain d = s.domain();
  const std::vector<double> us = gridValues(d.u0, d.u1), vs = gridValues(d.v0, d.v1);
  gp_Pnt P;
  gp_Vec du, dv, duu, dvv, duv;
  for (auto _ : state)
    for (double v : vs)
      for (double u : us) {
        d2(u, v, P, du, dv, duu, dvv, duv);
        benchmark::DoNotOptimize(P);
        benchmark::DoNotOptimize(duv);
      }
  perPoint(state, us.size() * vs.size());
}

void BM_GridD2_OcctBSpline(benchmark::State& state) {
  const NurbsSurface& s = surface(static_cast<int>(state.range(0)));
  const Handle(Geom_BSplineSurface) g = toOcct(s);
  occtGrid(state, s, [&](double u, double v, auto&... out) { g->D2(u, v, out...); });
}

// OCCT's fastest route: the adaptor caches the current span's polynomial.
void BM_GridD2_OcctAdaptorCached(benchmark::State& state) {
  const NurbsSurface& s = surface(static_cast<int>(state.range(0)));
  GeomAdaptor_Surface g(toOcct(s));
  occtGrid(state, s, [&](double u, double v, auto&... out) { g.D2(u, v, out...); });
}

void cases(benchmark::internal::Benchmark* b) {
  b->Arg(kBicubic8)->Arg(kRationalBiquadratic8)->Arg(kBicubic50)->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_PointFull_Silimp)->Apply(cases);
BENCHMARK(BM_PointDerivs_Silimp<2>)->Apply(cases);
BENCHMARK(BM_PointDerivs_Silimp<1>)->Apply(cases);
BENCHMARK(BM_PointPosition_Silimp)->Apply(cases);
BENCHMARK(BM_PointChain_Silimp)->Apply(cases);
BENCHMARK(BM_PointD2_OcctBSpline)->Apply(cases);
BENCHMARK(BM_GridFull_Silimp)->Apply(cases);
BENCHMARK(BM_GridFullStrips_Silimp)->Apply(cases);
BENCHMARK(BM_GridDerivs_Silimp)->Apply(cases);
BENCHMARK(BM_GridD2_OcctBSpline)->Apply(cases);
BENCHMARK(BM_GridD2_OcctAdaptorCached)->Apply(cases);

}  // namespace
}  // namespace silimp

BENCHMARK_MAIN();
