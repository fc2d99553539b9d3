// Our evaluator against OpenCASCADE's on the same surfaces: positions and
// derivatives (Geom_BSplineSurface::D2, D3), normals and principal curvatures
// (GeomLProp_SLProps). OCCT is an independent implementation.
#include <GeomLProp_SLProps.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "families.hpp"
#include "nurbs/differential.hpp"

namespace silimp {
namespace {

using test::Family;

// OCCT wants distinct knots and their multiplicities.
struct OcctKnots {
  TColStd_Array1OfReal knots;
  TColStd_Array1OfInteger mults;
};

OcctKnots splitKnots(const std::vector<double>& flat) {
  std::vector<double> k;
  std::vector<int> m;
  for (double x : flat) {
    if (!k.empty() && k.back() == x) {
      ++m.back();
    } else {
      k.push_back(x);
      m.push_back(1);
    }
  }
  const int n = static_cast<int>(k.size());
  OcctKnots r{TColStd_Array1OfReal(1, n), TColStd_Array1OfInteger(1, n)};
  for (int i = 0; i < n; ++i) {
    r.knots.SetValue(i + 1, k[i]);
    r.mults.SetValue(i + 1, m[i]);
  }
  return r;
}

Handle(Geom_BSplineSurface) toOcct(const NurbsSurface& s) {
  TColgp_Array2OfPnt poles(1, s.nU(), 1, s.nV());
  TColStd_Array2OfReal weights(1, s.nU(), 1, s.nV());
  for (int i = 0; i < s.nU(); ++i)
    for (int j = 0; j < s.nV(); ++j) {
      const Vec3 p = s.pole(i, j);
      poles.SetValue(i + 1, j + 1, gp_Pnt(p.x(), p.y(), p.z()));
      weights.SetValue(i + 1, j + 1, s.weight(i, j));
    }
  const OcctKnots u = splitKnots(s.knotsU()), v = splitKnots(s.knotsV());
  return new Geom_BSplineSurface(poles, weights, u.knots, v.knots, u.mults, v.mults, s.degreeU(), s.degreeV());
}

// The surface in OCCT, or null with a test failure saying why OCCT refused it.
Handle(Geom_BSplineSurface) occtOrFailure(const NurbsSurface& s) {
  try {
    return toOcct(s);
  } catch (const Standard_Failure& e) {
    ADD_FAILURE() << "OCCT rejected the surface: " << e.GetMessageString();
    return {};
  }
}

Vec3 v3(const gp_Vec& v) { return {v.X(), v.Y(), v.Z()}; }
Vec3 v3(const gp_Pnt& v) { return {v.X(), v.Y(), v.Z()}; }
Vec3 v3(const gp_Dir& v) { return {v.X(), v.Y(), v.Z()}; }

class OcctAgreement : public testing::TestWithParam<Family> {};

TEST_P(OcctAgreement, DerivativesNormalsAndCurvatures) {
  const NurbsSurface s = GetParam().make();
  const Handle(Geom_BSplineSurface) g = occtOrFailure(s);
  ASSERT_FALSE(g.IsNull());
  double gu0, gu1, gv0, gv1;
  g->Bounds(gu0, gu1, gv0, gv1);
  const Domain d = s.domain();
  ASSERT_EQ(gu0, d.u0);
  ASSERT_EQ(gu1, d.u1);
  ASSERT_EQ(gv0, d.v0);
  ASSERT_EQ(gv1, d.v1);
  Rng rng(71);
  const double scale = s.bounds().diagonal();
  int compared = 0;
  for (int i = 0; i < 300; ++i) {
    const double u = rng.uniform(d.u0, d.u1), v = rng.uniform(d.v0, d.v1);
    gp_Pnt P;
    gp_Vec Du, Dv, Duu, Dvv, Duv;
    g->D2(u, v, P, Du, Dv, Duu, Dvv, Duv);
    const SurfaceDerivs e = s.derivs(u, v);
    const double s1 = std::max({e.su.norm(), e.sv.norm(), 1e-3 * scale});
    const double s2 = std::max({e.suu.norm(), e.suv.norm(), e.svv.norm(), 1e-3 * scale});
    EXPECT_LE((e.p - v3(P)).norm(), 1e-10 * scale) << u << " " << v;
    EXPECT_LE((e.su - v3(Du)).norm(), 1e-10 * s1);
    EXPECT_LE((e.sv - v3(Dv)).norm(), 1e-10 * s1);
    EXPECT_LE((e.suu - v3(Duu)).norm(), 1e-10 * s2);
    EXPECT_LE((e.suv - v3(Duv)).norm(), 1e-10 * s2);
    EXPECT_LE((e.svv - v3(Dvv)).norm(), 1e-10 * s2);

    GeomLProp_SLProps props(g, u, v, 2, 1e-12);
    const SurfacePoint sp = s.evaluate(u, v);
    if (!props.IsNormalDefined() || sp.f.degenerate) continue;
    EXPECT_LE((sp.f.n - v3(props.Normal())).norm(), 1e-10);
    if (!props.IsCurvatureDefined()) continue;
    const Curvature c = curvature(sp.d, sp.f.n);
    const double kmax = props.MaxCurvature(), kmin = props.MinCurvature();
    const double ks = std::max({std::abs(c.k1), std::abs(c.k2), 1.0 / scale});
    // OCCT signs its curvatures against the same normal D1U x D1V with the
    // same convention (L = D2U . N: a sphere with outward normal has -1/r).
    EXPECT_NEAR(c.k1, kmax, 1e-10 * ks) << u << " " << v;
    EXPECT_NEAR(c.k2, kmin, 1e-10 * ks) << u << " " << v;
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

// True when t is at least `margin` from every knot: third derivatives jump
// at knots, and there the two evaluators may take different sides.
bool awayFromKnots(double t, const std::vector<double>& knots, double margin) {
  for (double k : knots)
    if (std::abs(t - k) < margin) return false;
  return true;
}

// jet3 against Geom_BSplineSurface::D3, and its lower orders against derivs().
TEST_P(OcctAgreement, ThirdDerivativesMatchD3) {
  const NurbsSurface s = GetParam().make();
  const Handle(Geom_BSplineSurface) g = occtOrFailure(s);
  ASSERT_FALSE(g.IsNull());
  Rng rng(73);
  const Domain d = s.domain();
  const double scale = s.bounds().diagonal();
  int compared = 0;
  while (compared < 300) {
    const double u = rng.uniform(d.u0, d.u1), v = rng.uniform(d.v0, d.v1);
    if (!awayFromKnots(u, s.knotsU(), 1e-6 * d.width()) || !awayFromKnots(v, s.knotsV(), 1e-6 * d.height())) continue;
    gp_Pnt P;
    gp_Vec Du, Dv, Duu, Dvv, Duv, Duuu, Dvvv, Duuv, Duvv;
    g->D3(u, v, P, Du, Dv, Duu, Dvv, Duv, Duuu, Dvvv, Duuv, Duvv);
    const SurfaceJet3 j = s.jet3(u, v);
    const SurfaceDerivs e = s.derivs(u, v, 2);
    const double s1 = std::max({e.su.norm(), e.sv.norm(), 1e-3 * scale});
    const double s2 = std::max({e.suu.norm(), e.suv.norm(), e.svv.norm(), 1e-3 * scale});
    const double s3 = std::max({j.suuu.norm(), j.suuv.norm(), j.suvv.norm(), j.svvv.norm(), 1e-3 * scale});
    // The same quantities as derivs(), by another summation: equal to rounding.
    EXPECT_LE((j.d.p - e.p).norm(), 1e-14 * std::max(scale, e.p.norm())) << u << " " << v;
    EXPECT_LE((j.d.su - e.su).norm(), 1e-13 * s1);
    EXPECT_LE((j.d.sv - e.sv).norm(), 1e-13 * s1);
    EXPECT_LE((j.d.suu - e.suu).norm(), 1e-13 * s2);
    EXPECT_LE((j.d.suv - e.suv).norm(), 1e-13 * s2);
    EXPECT_LE((j.d.svv - e.svv).norm(), 1e-13 * s2);
    EXPECT_LE((j.d.p - v3(P)).norm(), 1e-10 * scale) << u << " " << v;
    EXPECT_LE((j.d.su - v3(Du)).norm(), 1e-10 * s1);
    EXPECT_LE((j.d.sv - v3(Dv)).norm(), 1e-10 * s1);
    EXPECT_LE((j.d.suu - v3(Duu)).norm(), 1e-10 * s2);
    EXPECT_LE((j.d.suv - v3(Duv)).norm(), 1e-10 * s2);
    EXPECT_LE((j.d.svv - v3(Dvv)).norm(), 1e-10 * s2);
    EXPECT_LE((j.suuu - v3(Duuu)).norm(), 1e-9 * s3) << "S_uuu at " << u << " " << v;
    EXPECT_LE((j.suuv - v3(Duuv)).norm(), 1e-9 * s3) << "S_uuv at " << u << " " << v;
    EXPECT_LE((j.suvv - v3(Duvv)).norm(), 1e-9 * s3) << "S_uvv at " << u << " " << v;
    EXPECT_LE((j.svvv - v3(Dvvv)).norm(), 1e-9 * s3) << "S_vvv at " << u << " " << v;
    ++compared;
  }
}

INSTANTIATE_TEST_SUITE_P(Families, OcctAgreement, testing::ValuesIn(test::allFamilies()),
                         [](const testing::TestParamInfo<Family>& i) { return i.param.name; });

}  // namespace
}  // namespace silimp
