#include "nurbs/tessellate.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace silimp {
namespace {

// Sampled second derivatives are not a bound; this leaves room for what
// the samples miss between them.
constexpr double kSafety = 1.5;
// At most this many sample intervals per direction for the derivative survey.
constexpr int kMaxSampleIntervals = 256;

// Breakpoints of one direction inside [lo, hi]: the ends and the distinct
// knots between them (derivatives jump there, so bands must not straddle them).
std::vector<double> breakpoints(const std::vector<double>* knots, double lo, double hi) {
  std::vector<double> b{lo};
  if (knots)
    for (double k : *knots)
      if (k > b.back() && k < hi) b.push_back(k);
  b.push_back(hi);
  return b;
}

// Sample coordinates: each span between breakpoints split evenly.
std::vector<double> sampleLine(const std::vector<double>& br) {
  const int spans = static_cast<int>(br.size()) - 1;
  const int per = std::clamp(kMaxSampleIntervals / std::max(spans, 1), 1, 8);
  std::vector<double> s;
  s.reserve(spans * per + 1);
  for (int k = 0; k < spans; ++k)
    for (int q = 0; q < per; ++q) s.push_back(br[k] + (br[k + 1] - br[k]) * q / per);
  s.push_back(br.back());
  return s;
}

// Cell index of x in grid lines g (size n + 1), clamped to [0, n - 1].
int locate(const std::vector<double>& g, double x) {
  const int n = static_cast<int>(g.size()) - 1;
  const int i = static_cast<int>(std::upper_bound(g.begin(), g.end(), x) - g.begin()) - 1;
  return std::clamp(i, 0, n - 1);
}

// Marks every cell of the grid (us x vs) that segment a-b passes through
// (a grid walk that steps to the next crossed grid line each time).
void markSegment(const std::vector<double>& us, const std::vector<double>& vs, const Vec2& a, const Vec2& b,
                 std::vector<std::uint8_t>& crossed) {
  const int nu = static_cast<int>(us.size()) - 1, nv = static_cast<int>(vs.size()) - 1;
  int i = locate(us, a.x()), j = locate(vs, a.y());
  const int ie = locate(us, b.x()), je = locate(vs, b.y());
  const Vec2 d = b - a;
  const int si = d.x() > 0 ? 1 : -1, sj = d.y() > 0 ? 1 : -1;
  auto mark = [&](int ci, int cj) {
    if (ci >= 0 && ci < nu && cj >= 0 && cj < nv) crossed[cj * nu + ci] = 1;
  };
  mark(i, j);
  for (int steps = 0; (i != ie || j != je) && steps < nu + nv + 4; ++steps) {
    double tu = HUGE_VAL, tv = HUGE_VAL;
    if (i != ie && d.x() != 0.0) tu = ((si > 0 ? us[i + 1] : us[i]) - a.x()) / d.x();
    if (j != je && d.y() != 0.0) tv = ((sj > 0 ? vs[j + 1] : vs[j]) - a.y()) / d.y();
    if (tu == HUGE_VAL && tv == HUGE_VAL) break;
    if (tu < tv) {
      i += si;
    } else if (tv < tu) {
      j += sj;
    } else {  // through a grid corner: the side cells may be touched too
      mark(i + si, j);
      mark(i, j + sj);
      i += si;
      j += sj;
    }
    mark(i, j);
  }
}

// Cells per sample interval so that h^2 M / 8 <= share.
int cellsFor(double width, double m, double share) {
  if (!(m > 0.0) || !(width > 0.0)) return 1;
  const double h = std::sqrt(8.0 * share / m);
  const double n = std::ceil(width / h);
  return n > 1e6 ? 1000000 : std::max(1, static_cast<int>(n));
}

// Grid lines from the sample lines and cells per sample interval.
std::vector<double> gridLines(const std::vector<double>& s, const std::vector<int>& n) {
  std::vector<double> g{s[0]};
  for (std::size_t i = 0; i < n.size(); ++i)
    for (int q = 1; q <= n[i]; ++q) g.push_back(q == n[i] ? s[i + 1] : s[i] + (s[i + 1] - s[i]) * q / n[i]);
  return g;
}

// Keeps the total number of cells within [lo, hi], proportionally.
void fitTotal(std::vector<int>& n, int lo, int hi) {
  long total = 0;
  for (int c : n) total += c;
  if (total > hi) {
    const double f = double(hi) / double(total);
    for (int& c : n) c = std::max(1, static_cast<int>(std::floor(c * f)));
  } else if (total < lo) {
    const int f = static_cast<int>((lo + total - 1) / std::max(total, 1L));
    for (int& c : n) c *= f;
  }
}

}  // namespace

FaceTessellation tessellateFace(const Face& face, const TessellationOptions& options) {
  if (!face.surface) throw InputError("tessellation: face '" + face.name + "' has no surface");
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    throw InputError("tessellation: tolerance must be a positive number");
  const ParametricSurface& S = *face.surface;
  FaceTessellation out;
  if (face.trim && face.trim->empty()) return out;

  Domain dom = S.domain();
  if (face.trim) {  // only the trimmed part needs triangles
    const Domain e = face.trim->extent();
    const double pu = 1e-9 * dom.width(), pv = 1e-9 * dom.height();
    dom = {std::max(dom.u0, e.u0 - pu), std::min(dom.u1, e.u1 + pu), std::max(dom.v0, e.v0 - pv),
           std::min(dom.v1, e.v1 + pv)};
    if (!(dom.u1 > dom.u0) || !(dom.v1 > dom.v0)) return out;
  }
  const NurbsSurface* nurbs = face.nurbs();
  const std::vector<double> su = sampleLine(breakpoints(nurbs ? &nurbs->knotsU() : nullptr, dom.u0, dom.u1));
  const std::vector<double> sv = sampleLine(breakpoints(nurbs ? &nurbs->knotsV() : nullptr, dom.v0, dom.v1));
  const int au = static_cast<int>(su.size()) - 1, av = static_cast<int>(sv.size()) - 1;

  // Survey of the second derivatives on the sample grid.
  std::vector<SurfaceDerivs> d2(su.size() * sv.size());
  S.derivsGrid(su, sv, d2, 2);
  auto at = [&](int a, int b) -> const SurfaceDerivs& { return d2[b * (au + 1) + a]; };
  std::vector<double> muu(au, 0.0), mvv(av, 0.0);
  std::vector<double> muv(static_cast<std::size_t>(au) * av, 0.0);
  for (int b = 0; b <= av; ++b)
    for (int a = 0; a <= au; ++a) {
      const SurfaceDerivs& d = at(a, b);
      const double uu = d.suu.norm(), vv = d.svv.norm(), uv = d.suv.norm();
      for (int i : {a - 1, a})
        if (i >= 0 && i < au) muu[i] = std::max(muu[i], uu);
      for (int j : {b - 1, b})
        if (j >= 0 && j < av) mvv[j] = std::max(mvv[j], vv);
      for (int j : {b - 1, b})
        for (int i : {a - 1, a})
          if (i >= 0 && i < au && j >= 0 && j < av) muv[j * au + i] = std::max(muv[j * au + i], uv);
    }
  const double share = options.tolerance / kSafety / 3.0;
  std::vector<int> nu(au), nv(av);
  for (int i = 0; i < au; ++i) nu[i] = cellsFor(su[i + 1] - su[i], muu[i], share);
  for (int j = 0; j < av; ++j) nv[j] = cellsFor(sv[j + 1] - sv[j], mvv[j], share);
  // Mixed term 2 h k |S_uv| / 8 <= share: shrink h and k by sqrt of the excess.
  std::vector<double> gu(au, 1.0), gv(av, 1.0);
  for (int j = 0; j < av; ++j)
    for (int i = 0; i < au; ++i) {
      const double h = (su[i + 1] - su[i]) / nu[i], k = (sv[j + 1] - sv[j]) / nv[j];
      const double r = h * k * muv[j * au + i] / 4.0 / share;
      if (r > 1.0) {
        gu[i] = std::max(gu[i], std::sqrt(r));
        gv[j] = std::max(gv[j], std::sqrt(r));
      }
    }
  for (int i = 0; i < au; ++i) nu[i] = static_cast<int>(std::min(1e6, std::ceil(nu[i] * gu[i])));
  for (int j = 0; j < av; ++j) nv[j] = static_cast<int>(std::min(1e6, std::ceil(nv[j] * gv[j])));
  const int maxSide = std::max(1, options.maxCellsPerSide);
  const int minSide = face.trim ? std::min(options.minTrimCells, maxSide) : 1;
  fitTotal(nu, minSide, maxSide);
  fitTotal(nv, minSide, maxSide);

  const std::vector<double> us = gridLines(su, nu), vs = gridLines(sv, nv);
  const int cu = static_cast<int>(us.size()) - 1, cv = static_cast<int>(vs.size()) - 1;
  out.cellsU = cu;
  out.cellsV = cv;
  const int rowLen = cu + 1;
  std::vector<SurfaceDerivs> d1(us.size() * vs.size());
  S.derivsGrid(us, vs, d1, 1);

  // Trim classification: grid points, and the cells the loops pass through.
  std::vector<std::uint8_t> in(d1.size(), 1), crossed(static_cast<std::size_t>(cu) * cv, 0);
  if (face.trim) {
    for (int b = 0; b <= cv; ++b)
      for (int a = 0; a <= cu; ++a) in[b * rowLen + a] = face.trim->inside(us[a], vs[b]) ? 1 : 0;
    for (const TrimLoop& loop : face.trim->loops()) {
      const auto& P = loop.polyline;
      for (std::size_t k = 0, n = P.size(); k < n; ++k) markSegment(us, vs, P[k], P[(k + 1) % n], crossed);
    }
  }

  std::vector<int> remap(d1.size(), -1);
  auto vertex = [&](int a, int b) {
    const int g = b * rowLen + a;
    if (remap[g] < 0) {
      remap[g] = static_cast<int>(out.positions.size());
      const SurfaceDerivs& d = d1[g];
      NormalFrame f = normalFrame(d);
      if (f.degenerate) f = S.frameAt(us[a], vs[b], S.derivs(us[a], vs[b], 2));
      out.positions.push_back(d.p);
      out.normals.push_back(face.outward(f.n));
      out.uv.emplace_back(us[a], vs[b]);
    }
    return remap[g];
  };
  for (int j = 0; j < cv; ++j)
    for (int i = 0; i < cu; ++i) {
      const int g00 = j * rowLen + i, g10 = g00 + 1, g01 = g00 + rowLen, g11 = g01 + 1;
      const int inside = in[g00] + in[g10] + in[g01] + in[g11];
      const bool cross = crossed[j * cu + i] || (inside > 0 && inside < 4);
      if (!cross && inside == 0) continue;
      const int v00 = vertex(i, j), v10 = vertex(i + 1, j), v01 = vertex(i, j + 1), v11 = vertex(i + 1, j + 1);
      const double diag0 = (d1[g00].p - d1[g11].p).squaredNorm(), diag1 = (d1[g10].p - d1[g01].p).squaredNorm();
      if (diag0 <= diag1) {
        out.triangles.emplace_back(v00, v10, v11);
        out.triangles.emplace_back(v00, v11, v01);
      } else {
        out.triangles.emplace_back(v00, v10, v01);
        out.triangles.emplace_back(v10, v11, v01);
      }
      out.crossesTrim.push_back(cross ? 1 : 0);
      out.crossesTrim.push_back(cross ? 1 : 0);
    }
  return out;
}

}  // namespace silimp
