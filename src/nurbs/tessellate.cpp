#include "nurbs/tessellate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace silimp {
namespace {

// Sampled second derivatives are not a bound; this leaves room for what
// the samples miss between them.
constexpr double kSafety = 1.25;
// At most this many sample intervals per direction for the derivative survey.
constexpr int kMaxSampleIntervals = 256;

// Sample coordinates: each span between breakpoints split evenly; `knot`
// marks the sample intervals after which a breakpoint lies.
std::vector<double> sampleLine(const std::vector<double>& br, std::vector<char>& knot) {
  const int spans = static_cast<int>(br.size()) - 1;
  const int per = std::clamp(kMaxSampleIntervals / std::max(spans, 1), 1, 8);
  std::vector<double> s;
  s.reserve(spans * per + 1);
  knot.clear();
  for (int k = 0; k < spans; ++k)
    for (int q = 0; q < per; ++q) {
      s.push_back(br[k] + (br[k + 1] - br[k]) * q / per);
      knot.push_back(q == per - 1);
    }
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

// Largest cell width with h^2 M / 8 <= share (infinite where M = 0).
double widthFor(double m, double share) { return m > 0.0 ? std::sqrt(8.0 * share / m) : HUGE_VAL; }

// Grid lines over sample intervals [s_i, s_i+1] where cells may be about
// h_i wide: within each knot span (grid lines fall on every knot, where the
// surface may have a crease) the cell density 1/h is integrated and the
// span is cut into ceil(integral) cells of equal integral (<= 1 each).
std::vector<double> gridLines(const std::vector<double>& s, const std::vector<double>& h,
                              const std::vector<char>& knot) {
  std::vector<double> g{s[0]};
  const std::size_t n = h.size();
  std::size_t i = 0;
  while (i < n) {
    std::size_t j = i;
    while (!knot[j] && j + 1 < n) ++j;
    // Span [s_i, s_j+1]: cumulative density at the interval ends.
    double total = 0.0;
    for (std::size_t k = i; k <= j; ++k) total += (s[k + 1] - s[k]) / h[k];
    const double want = std::ceil(total - 1e-9);
    const int cells = want > 1e6 ? 1000000 : std::max(1, static_cast<int>(want));
    const double step = total / cells;
    double acc = 0.0, next = step;
    const double end = total - 0.5 * step;  // the span's last line is s[j + 1] itself
    for (std::size_t k = i; k <= j; ++k) {
      const double w = s[k + 1] - s[k], d = w / h[k];
      for (; next < acc + d && next < end; next += step) g.push_back(s[k] + w * (next - acc) / d);
      acc += d;
    }
    g.push_back(s[j + 1]);
    i = j + 1;
  }
  return g;
}

// Grid lines whose count lies within [lo, hi] (widths scaled and the grid
// rebuilt; the count is monotone in the scale).
std::vector<double> fittedLines(const std::vector<double>& s, std::vector<double> h, const std::vector<char>& knot,
                                int lo, int hi, bool& capped) {
  std::vector<double> g = gridLines(s, h, knot);
  capped = static_cast<int>(g.size()) - 1 > hi;
  for (int it = 0; it < 40; ++it) {
    const int cells = static_cast<int>(g.size()) - 1;
    double f;
    if (cells > hi) f = 1.25 * double(cells) / hi;
    else if (cells < lo) f = 0.8 * double(cells) / lo;
    else break;
    const double span = s.back() - s.front();
    for (double& w : h) w = std::isfinite(w) ? w * f : (f < 1.0 ? span * f : w);
    g = gridLines(s, h, knot);
  }
  return g;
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
  std::vector<char> knotU, knotV;
  const std::vector<double> su = sampleLine(spanEnds(S.breaksU(), dom.u0, dom.u1), knotU);
  const std::vector<double> sv = sampleLine(spanEnds(S.breaksV(), dom.v0, dom.v1), knotV);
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
  // The budget: a third each for h^2 |S_uu|, k^2 |S_vv| and 2 h k |S_uv| (over 8).
  const double share = options.tolerance / kSafety / 3.0;
  std::vector<double> hu(au), hv(av);
  for (int i = 0; i < au; ++i) hu[i] = std::min(widthFor(muu[i], share), su[i + 1] - su[i] + (su.back() - su[0]));
  for (int j = 0; j < av; ++j) hv[j] = std::min(widthFor(mvv[j], share), sv[j + 1] - sv[j] + (sv.back() - sv[0]));
  // Mixed term h k |S_uv| / 4 <= share: where the excess r > 1, shrink h by
  // r^a and k by r^(1-a); of a = 1/2, 1, 0 the one giving the fewest cells
  // (one that would exceed maxCellsPerSide only if all do).
  const int maxSide = std::max(1, options.maxCellsPerSide);
  const int minSide = face.trim ? std::min(options.minTrimCells, maxSide) : 1;
  std::vector<double> us, vs;
  bool bestCapped = true;
  for (double a : {0.5, 1.0, 0.0}) {
    std::vector<double> gu(au, 1.0), gv(av, 1.0);
    for (int j = 0; j < av; ++j)
      for (int i = 0; i < au; ++i) {
        const double h = std::min(hu[i], su.back() - su[0]), k = std::min(hv[j], sv.back() - sv[0]);
        const double r = h * k * muv[j * au + i] / 4.0 / share;
        if (r > 1.0) {
          gu[i] = std::max(gu[i], std::pow(r, a));
          gv[j] = std::max(gv[j], std::pow(r, 1.0 - a));
        }
      }
    std::vector<double> hu2(hu), hv2(hv);
    for (int i = 0; i < au; ++i) hu2[i] /= gu[i];
    for (int j = 0; j < av; ++j) hv2[j] /= gv[j];
    bool cu2, cv2;
    std::vector<double> u2 = fittedLines(su, hu2, knotU, minSide, maxSide, cu2);
    std::vector<double> v2 = fittedLines(sv, hv2, knotV, minSide, maxSide, cv2);
    const bool capped = cu2 || cv2;
    const double cells = double(u2.size() - 1) * double(v2.size() - 1);
    if (us.empty() || (bestCapped && !capped) ||
        (capped == bestCapped && cells < double(us.size() - 1) * double(vs.size() - 1))) {
      us = std::move(u2);
      vs = std::move(v2);
      bestCapped = capped;
    }
  }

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
  // Room for the untrimmed grid up front: growing by doubling touched about
  // twice the final memory (fresh pages) and copied it.
  out.positions.reserve(d1.size());
  out.normals.reserve(d1.size());
  out.uv.reserve(d1.size());
  out.triangles.reserve(2 * static_cast<std::size_t>(cu) * cv);
  out.crossesTrim.reserve(2 * static_cast<std::size_t>(cu) * cv);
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

std::optional<Vec3> flatNormal(const FaceTessellation& tess, double degrees) {
  if (tess.normals.empty()) return std::nullopt;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& n : tess.normals) mean += n;
  if (!(mean.norm() > 0.0)) return std::nullopt;
  mean.normalize();
  const double c = std::cos(degrees * std::numbers::pi / 180.0);
  for (const Vec3& n : tess.normals)
    if (!(n.dot(mean) >= c)) return std::nullopt;
  return mean;
}

}  // namespace silimp
