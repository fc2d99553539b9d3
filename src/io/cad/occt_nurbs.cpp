#include "io/cad/occt_nurbs.hpp"

#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include <utility>

namespace silimp::occt {
namespace {

std::vector<double> flat(const TColStd_Array1OfReal& seq) {
  std::vector<double> k;
  k.reserve(seq.Length());
  for (int i = seq.Lower(); i <= seq.Upper(); ++i) k.push_back(seq(i));
  return k;
}

// Distinct knots and multiplicities of a flat (clamped or not) knot vector.
std::pair<TColStd_Array1OfReal, TColStd_Array1OfInteger> distinct(const std::vector<double>& knots) {
  std::vector<double> values;
  std::vector<int> mults;
  for (double t : knots) {
    if (!values.empty() && t == values.back()) {
      ++mults.back();
    } else {
      values.push_back(t);
      mults.push_back(1);
    }
  }
  TColStd_Array1OfReal k(1, static_cast<int>(values.size()));
  TColStd_Array1OfInteger m(1, static_cast<int>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    k(static_cast<int>(i) + 1) = values[i];
    m(static_cast<int>(i) + 1) = mults[i];
  }
  return {k, m};
}

}  // namespace

NurbsSurface toNative(const Handle(Geom_BSplineSurface)& in) {
  Handle(Geom_BSplineSurface) s = in;
  const bool pu = s->IsUPeriodic(), pv = s->IsVPeriodic();
  if (pu || pv) {
    s = Handle(Geom_BSplineSurface)::DownCast(in->Copy());
    if (pu) s->SetUNotPeriodic();
    if (pv) s->SetVNotPeriodic();
  }
  const int nu = s->NbUPoles(), nv = s->NbVPoles();
  TColStd_Array1OfReal ku(1, nu + s->UDegree() + 1), kv(1, nv + s->VDegree() + 1);
  s->UKnotSequence(ku);
  s->VKnotSequence(kv);
  const TColgp_Array2OfPnt& poles = s->Poles();
  const TColStd_Array2OfReal* weights = s->Weights();
  std::vector<Vec4> h(static_cast<std::size_t>(nu) * nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const gp_Pnt& p = poles(poles.LowerRow() + i, poles.LowerCol() + j);
      const double w = weights ? (*weights)(weights->LowerRow() + i, weights->LowerCol() + j) : 1.0;
      h[static_cast<std::size_t>(i) * nv + j] = Vec4(w * p.X(), w * p.Y(), w * p.Z(), w);
    }
  NurbsSurface out = NurbsSurface::fromHomogeneous(s->UDegree(), s->VDegree(), flat(ku), flat(kv), nu, nv, std::move(h));
  out.setPeriodic(pu, pv);
  return out;
}

// 2-D and 3-D curves alike (Geom2d_BSplineCurve, Geom_BSplineCurve).
template <int D, typename Curve>
NurbsCurve<D> curveToNative(const Handle(Curve)& in) {
  Handle(Curve) c = in;
  if (c->IsPeriodic()) {
    c = Handle(Curve)::DownCast(in->Copy());
    c->SetNotPeriodic();
  }
  const int n = c->NbPoles();
  TColStd_Array1OfReal k(1, n + c->Degree() + 1);
  c->KnotSequence(k);
  std::vector<typename NurbsCurve<D>::HPoint> h(n);
  const bool rational = c->IsRational();
  for (int i = 1; i <= n; ++i) {
    const auto p = c->Pole(i);
    const double w = rational ? c->Weight(i) : 1.0;
    for (int d = 0; d < D; ++d) h[i - 1][d] = w * p.Coord(d + 1);
    h[i - 1][D] = w;
  }
  return NurbsCurve<D>::fromHomogeneous(c->Degree(), flat(k), std::move(h));
}

NurbsCurve2 toNative(const Handle(Geom2d_BSplineCurve)& c) { return curveToNative<2>(c); }
NurbsCurve3 toNative(const Handle(Geom_BSplineCurve)& c) { return curveToNative<3>(c); }

Handle(Geom_BSplineSurface) toOcct(const NurbsSurface& s) {
  const int nu = s.nU(), nv = s.nV();
  TColgp_Array2OfPnt poles(1, nu, 1, nv);
  TColStd_Array2OfReal weights(1, nu, 1, nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const Vec3 p = s.pole(i, j);
      poles(i + 1, j + 1) = gp_Pnt(p.x(), p.y(), p.z());
      weights(i + 1, j + 1) = s.weight(i, j);
    }
  const auto [ku, mu] = distinct(s.knotsU());
  const auto [kv, mv] = distinct(s.knotsV());
  if (s.rational()) return new Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, s.degreeU(), s.degreeV());
  return new Geom_BSplineSurface(poles, ku, kv, mu, mv, s.degreeU(), s.degreeV());
}

Handle(Geom2d_BSplineCurve) toOcct(const NurbsCurve2& c) {
  const int n = c.poleCount();
  TColgp_Array1OfPnt2d poles(1, n);
  TColStd_Array1OfReal weights(1, n);
  for (int i = 0; i < n; ++i) {
    const Vec2 p = c.pole(i);
    poles(i + 1) = gp_Pnt2d(p.x(), p.y());
    weights(i + 1) = c.weight(i);
  }
  const auto [k, m] = distinct(c.knots());
  if (c.rational()) return new Geom2d_BSplineCurve(poles, weights, k, m, c.degree());
  return new Geom2d_BSplineCurve(poles, k, m, c.degree());
}

}  // namespace silimp::occt
