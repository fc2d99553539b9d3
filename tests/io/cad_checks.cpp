#include "cad_checks.hpp"

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_Surface.hxx>
#include <Precision.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/rng.hpp"

namespace silimp::test {
namespace {

Domain sampleBox(const Face& f) {
  const Domain d = f.surface->domain();
  if (!f.trim || f.trim->empty()) return d;
  const Domain e = f.trim->extent();
  return {std::max(d.u0, e.u0), std::min(d.u1, e.u1), std::max(d.v0, e.v0), std::min(d.v1, e.v1)};
}

Vec3 vec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

// Smallest singular value of [S_u S_v]: 3-D length per unit (u, v) length,
// at worst.
double sigmaMin(const SurfaceDerivs& d) {
  const double E = d.su.dot(d.su), F = d.su.dot(d.sv), G = d.sv.dot(d.sv);
  const double tr = 0.5 * (E + G), det = E * G - F * F;
  return std::sqrt(std::max(0.0, tr - std::sqrt(std::max(0.0, tr * tr - det))));
}

// Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
constexpr double kGw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                           0.2369268850561891};

}  // namespace

TopoDS_Face occtConverted(const TopoDS_Face& face) {
  BRepBuilderAPI_NurbsConvert conv(face.Oriented(TopAbs_FORWARD), Standard_True);
  return TopoDS::Face(conv.Shape().Oriented(TopAbs_FORWARD));
}

EvalError compareEvaluation(const TopoDS_Face& converted, const Face& native, double scale, int n) {
  EvalError err;
  const Handle(Geom_Surface) s = BRep_Tool::Surface(converted);  // world coordinates
  const Domain box = sampleBox(native);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = box.u0 + box.width() * (i + 0.5) / n, v = box.v0 + box.height() * (j + 0.5) / n;
      gp_Pnt p;
      gp_Vec du, dv;
      s->D1(u, v, p, du, dv);
      const SurfaceDerivs d = native.surface->derivs(u, v, 1);
      const Vec3 su = vec(du.XYZ()), sv = vec(dv.XYZ());
      const double dscale = std::max(su.norm(), sv.norm());
      err.point = std::max(err.point, (d.p - vec(p.XYZ())).norm() / scale);
      if (dscale > 0.0)
        err.derivative = std::max(err.derivative, std::max((d.su - su).norm(), (d.sv - sv).norm()) / dscale);
      const Vec3 cr = su.cross(sv);
      if (cr.norm() > 1e-6 * su.norm() * sv.norm()) {
        const SurfacePoint sp = native.surface->evaluate(u, v);
        const double c = std::clamp(sp.f.n.dot(cr.normalized()), -1.0, 1.0);
        err.normal = std::max(err.normal, std::acos(c));
      }
      ++err.samples;
    }
  return err;
}

namespace {

// t moved to `margin` past each knot it comes within `margin` of (knots
// ascending: a cluster pushes it past the cluster), then kept in [lo, hi].
double offKnots(double t, const std::vector<double>& knots, double margin, double lo, double hi) {
  for (double k : knots) {
    if (std::abs(t - k) >= margin) continue;
    t = k + margin <= hi ? k + margin : k - margin;
  }
  return std::clamp(t, lo, hi);
}

std::vector<double> occtKnots(const Handle(Geom_Surface) & s, bool inU) {
  std::vector<double> out;
  const Handle(Geom_BSplineSurface) b = Handle(Geom_BSplineSurface)::DownCast(s);
  if (b.IsNull()) return out;
  const int n = inU ? b->NbUKnots() : b->NbVKnots();
  for (int i = 1; i <= n; ++i) out.push_back(inU ? b->UKnot(i) : b->VKnot(i));
  return out;
}

}  // namespace

ThirdDerivError compareThirdDerivatives(const TopoDS_Face& converted, const Face& native, double scale, int n) {
  ThirdDerivError err;
  const Handle(Geom_Surface) s = BRep_Tool::Surface(converted);
  const Domain box = sampleBox(native);
  std::vector<double> ku = native.surface->breaksU(), kv = native.surface->breaksV();
  for (double k : occtKnots(s, true)) ku.push_back(k);
  for (double k : occtKnots(s, false)) kv.push_back(k);
  std::sort(ku.begin(), ku.end());
  std::sort(kv.begin(), kv.end());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = offKnots(box.u0 + box.width() * (i + 0.5) / n, ku, 1e-6 * box.width(), box.u0, box.u1);
      const double v = offKnots(box.v0 + box.height() * (j + 0.5) / n, kv, 1e-6 * box.height(), box.v0, box.v1);
      gp_Pnt p;
      gp_Vec du, dv, duu, dvv, duv, duuu, dvvv, duuv, duvv;
      s->D3(u, v, p, du, dv, duu, dvv, duv, duuu, dvvv, duuv, duvv);
      const SurfaceJet3 jet = native.surface->jet3(u, v);
      const Vec3 ref[4] = {vec(duuu.XYZ()), vec(duuv.XYZ()), vec(duvv.XYZ()), vec(dvvv.XYZ())};
      const Vec3 got[4] = {jet.suuu, jet.suuv, jet.suvv, jet.svvv};
      double s3 = std::max({vec(duu.XYZ()).norm(), vec(duv.XYZ()).norm(), vec(dvv.XYZ()).norm(), 1e-3 * scale});
      for (int k = 0; k < 4; ++k) s3 = std::max(s3, ref[k].norm());
      double worst = 0.0;
      for (int k = 0; k < 4; ++k) worst = std::max(worst, (got[k] - ref[k]).norm() / s3);
      if (!(worst <= err.worst) && !std::isnan(err.worst)) {  // a NaN stays
        err.worst = worst;
        err.u = u;
        err.v = v;
      }
      ++err.samples;
    }
  return err;
}

ClassifyResult compareClassification(const TopoDS_Face& converted, const Face& native, double band3d, int n,
                                     std::uint64_t seed) {
  ClassifyResult r;
  BRepTopAdaptor_FClass2d occt(converted, Precision::PConfusion());
  // Within the surface's domain (the native trim does not wrap around a
  // periodic surface's seam; OCCT's classifier does).
  const Domain d = native.surface->domain();
  const Domain e = sampleBox(native);
  const double mu = 0.05 * e.width(), mv = 0.05 * e.height();
  const Domain b{std::max(d.u0, e.u0 - mu), std::min(d.u1, e.u1 + mu), std::max(d.v0, e.v0 - mv),
                 std::min(d.v1, e.v1 + mv)};
  Rng rng(seed);
  for (int k = 0; k < n; ++k) {
    const double u = rng.uniform(b.u0, b.u1), v = rng.uniform(b.v0, b.v1);
    const Vec2 q(u, v);
    const double s = sigmaMin(native.surface->derivs(q.x(), q.y(), 1));
    const double dist = native.trim ? native.trim->distanceToBoundary(Vec2(u, v)) : 0.0;
    if (!native.trim || !(s * dist > band3d)) {
      ++r.skipped;
      continue;
    }
    const TopAbs_State st = occt.Perform(gp_Pnt2d(u, v));
    if (st == TopAbs_ON) {
      ++r.skipped;
      continue;
    }
    ++r.checked;
    const bool theirs = st == TopAbs_IN, ours = native.inside(u, v);
    if (ours != theirs) {
      if (r.disagree++ == 0) {
        std::ostringstream m;
        m.precision(17);
        m << "(" << u << ", " << v << "): native " << ours << ", OCCT " << theirs << ", boundary "
          << s * dist << " away in 3-D (band " << band3d << ")";
        r.first = m.str();
      }
    }
  }
  return r;
}

namespace {

// [lo, hi] cut at the breaks inside it and each part into equal pieces of
// at most `step`: Gauss is exact to high order only where the integrand
// is smooth, so no piece straddles a knot.
std::vector<double> cuts(double lo, double hi, const std::vector<double>& breaks, double step) {
  std::vector<double> ends{lo};
  for (double t : breaks)
    if (t > lo && t < hi) ends.push_back(t);
  ends.push_back(hi);
  std::vector<double> out{lo};
  for (std::size_t k = 1; k < ends.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::ceil((ends[k] - ends[k - 1]) / step)));
    for (int i = 1; i <= n; ++i) out.push_back(ends[k - 1] + (ends[k] - ends[k - 1]) * i / n);
  }
  return out;
}

}  // namespace

Integrals integrate(const std::vector<Face>& faces, int rows) {
  Integrals out;
  std::vector<std::pair<double, double>> spans;
  for (const Face& f : faces) {
    const Domain b = sampleBox(f);
    // Rows also cut where a loop turns in v (the spans' length has a
    // square-root end there).
    std::vector<double> bv = f.surface->breaksV();
    if (f.trim)
      for (const TrimLoop& l : f.trim->loops()) {
        const auto [lo, hi] = std::minmax_element(l.polyline.begin(), l.polyline.end(),
                                                  [](const Vec2& a, const Vec2& c) { return a.y() < c.y(); });
        if (lo != l.polyline.end()) {
          bv.push_back(lo->y());
          bv.push_back(hi->y());
        }
      }
    std::sort(bv.begin(), bv.end());
    const std::vector<double> vs = cuts(b.v0, b.v1, bv, b.height() / rows);
    const std::vector<double> bu = f.surface->breaksU();
    for (std::size_t r = 1; r < vs.size(); ++r)
      for (int g = 0; g < 5; ++g) {
        const double h = vs[r] - vs[r - 1];
        const double v = 0.5 * (vs[r - 1] + vs[r]) + 0.5 * h * kGx[g];
        if (f.trim)
          f.trim->spans(v, spans);
        else
          spans.assign(1, {b.u0, b.u1});
        for (const auto& [a, c] : spans) {
          const std::vector<double> us = cuts(a, c, bu, b.width() / 8.0);
          for (std::size_t p = 1; p < us.size(); ++p) {
            const double a0 = us[p - 1], a1 = us[p];
            for (int q = 0; q < 5; ++q) {
              const double u = 0.5 * (a0 + a1) + 0.5 * (a1 - a0) * kGx[q];
              const SurfaceDerivs d = f.surface->derivs(u, v, 1);
              const Vec3 cr = d.su.cross(d.sv);
              const double w = 0.25 * kGw[g] * kGw[q] * h * (a1 - a0);
              out.area += w * cr.norm();
              out.volume += w * d.p.dot(f.outward(cr)) / 3.0;
            }
          }
        }
      }
  }
  return out;
}

double faceDiagonal(const Face& f) {
  const Domain b = sampleBox(f);
  Box3 box;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) box.add(f.surface->point(b.u0 + b.width() * i / 8, b.v0 + b.height() * j / 8));
  return box.diagonal();
}

std::vector<std::vector<double>> stepFileColours(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::vector<std::vector<double>> out;
  static const std::regex re(R"(COLOUR_RGB\s*\(\s*'[^']*'\s*,\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+))");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])});
  return out;
}

}  // namespace silimp::test
