#include "importance/importance_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/parallel.hpp"
#include "importance/mesh_importance.hpp"
#include "importance/quantile.hpp"
#include "importance/surface_importance.hpp"

namespace silimp {
namespace {

// Texels per task: enough to amortise a derivsGrid call, small enough to
// balance 40 faces over 2 cores.
constexpr int kTexelsPerTask = 8192;

struct Task {
  std::size_t job;
  int r0, r1;
};

// Corner coordinate k of n cells over [a, b], exactly b at the end.
double cornerAt(double a, double b, int k, int n) { return k == n ? b : a + (b - a) * k / n; }

void resizeOutputs(const MapJob& job, unsigned channels, FaceImportance& f) {
  const ParametricSurface& s = *job.face->surface;
  const Domain sd = s.domain();
  f = FaceImportance{};
  f.width = job.width;
  f.height = job.height;
  f.domain = job.domain;
  f.periodicU = s.periodicU() && job.domain.u0 <= sd.u0 && job.domain.u1 >= sd.u1;
  f.periodicV = s.periodicV() && job.domain.v0 <= sd.v0 && job.domain.v1 >= sd.v1;
  const std::size_t n = static_cast<std::size_t>(job.width) * static_cast<std::size_t>(job.height);
  f.value.assign(n, 0.0f);
  f.coverage.assign(n, 0.0f);
  f.area.assign(n, 0.0f);
  if (channels & kMapPaper) f.paper.assign(n, 0.0f);
  if (channels & kMapExact) f.exact.assign(n, 0.0f);
  if (channels & kMapIntrinsic) f.intrinsic.assign(n, 0.0f);
}

// One chunk of rows of one face. Returns the number of wide texels.
int mapRows(const MapJob& job, unsigned channels, SurfaceMethod method, int trimSamples, int r0, int r1,
            FaceImportance& f) {
  const ParametricSurface& s = *job.face->surface;
  const Trim* trim = job.face->trim && !job.face->trim->empty() ? job.face->trim.get() : nullptr;
  const Domain& D = job.domain;
  const int W = job.width, H = job.height;
  const double du = D.width() / W, dv = D.height() / H;
  const bool wantExact = (channels & kMapExact) || method == SurfaceMethod::Exact;

  // Coverage of every row, and the columns that need evaluating.
  std::vector<int> lo(r1 - r0, W), hi(r1 - r0, -1);
  int colLo = W, colHi = -1;
  for (int r = r0; r < r1; ++r) {
    float* cov = f.coverage.data() + static_cast<std::size_t>(r) * W;
    if (trim) {
      rowCoverage(*trim, D, W, cornerAt(D.v0, D.v1, r, H), cornerAt(D.v0, D.v1, r + 1, H), trimSamples, {cov, std::size_t(W)});
    } else {
      std::fill(cov, cov + W, 1.0f);
    }
    int a = 0, b = W - 1;
    while (a < W && cov[a] <= 0.0f) ++a;
    while (b >= a && cov[b] <= 0.0f) --b;
    lo[r - r0] = a;
    hi[r - r0] = b;
    if (a <= b) colLo = std::min(colLo, a), colHi = std::max(colHi, b);
  }
  if (colLo > colHi) return 0;

  // Corner normals of the rows [r0, r1] and columns [colLo, colHi + 1].
  const int cw = colHi - colLo + 2;
  std::vector<Vec3> corner;
  if (wantExact) {
    std::vector<double> cu(cw), cv(r1 - r0 + 1);
    for (int c = 0; c < cw; ++c) cu[c] = cornerAt(D.u0, D.u1, colLo + c, W);
    for (int r = r0; r <= r1; ++r) cv[r - r0] = cornerAt(D.v0, D.v1, r, H);
    std::vector<SurfaceDerivs> d(cu.size() * cv.size());
    s.derivsGrid(cu, cv, d, 1);
    corner.resize(d.size());
    for (std::size_t j = 0; j < cv.size(); ++j)
      for (int c = 0; c < cw; ++c) corner[j * cw + c] = s.frameAt(cu[c], cv[j], d[j * cw + c]).n;
  }

  std::vector<double> us(colHi - colLo + 1);
  std::vector<SurfaceDerivs> d(us.size());
  int wide = 0;
  for (int r = r0; r < r1; ++r) {
    const int a = lo[r - r0], b = hi[r - r0];
    if (a > b) continue;
    const double v = D.v0 + (r + 0.5) * dv;
    const std::size_t n = static_cast<std::size_t>(b - a + 1);
    for (int c = a; c <= b; ++c) us[c - a] = D.u0 + (c + 0.5) * du;
    const double vs[1] = {v};
    s.derivsGrid({us.data(), n}, vs, {d.data(), n}, 2);
    for (int c = a; c <= b; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * W + c;
      if (f.coverage[i] <= 0.0f) continue;
      const double u = us[c - a];
      const SurfaceDerivs& dd = d[c - a];
      const NormalFrame fr = s.frameAt(u, v, dd);
      f.area[i] = static_cast<float>(fr.area * du * dv);
      float paper = 0.0f, exact = 0.0f, sigma = 0.0f;
      if ((channels & kMapPaper) || method == SurfaceMethod::Paper) paper = static_cast<float>(paperCellProbability(fr, du, dv));
      if (wantExact) {
        const std::size_t j = static_cast<std::size_t>(r - r0) * cw + (c - colLo);
        const std::array<Vec3, 4> n4 = {corner[j], corner[j + 1], corner[j + cw + 1], corner[j + cw]};
        bool in = true;
        exact = static_cast<float>(exactCellProbability(n4, &in));
        wide += !in;
      }
      if ((channels & kMapIntrinsic) || method == SurfaceMethod::Intrinsic)
        sigma = static_cast<float>(intrinsicDensity(fr.degenerate ? s.curvatureAt(u, v) : curvature(dd, fr.n)));
      if (!f.paper.empty()) f.paper[i] = paper;
      if (!f.exact.empty()) f.exact[i] = exact;
      if (!f.intrinsic.empty()) f.intrinsic[i] = sigma;
      f.value[i] = method == SurfaceMethod::Paper ? paper : method == SurfaceMethod::Exact ? exact : sigma;
    }
  }
  return wide;
}

}  // namespace

unsigned channelOf(SurfaceMethod m) {
  return m == SurfaceMethod::Paper ? kMapPaper : m == SurfaceMethod::Exact ? kMapExact : kMapIntrinsic;
}

Domain mapDomain(const Face& face) {
  Domain d = face.surface->domain();
  if (face.trim && !face.trim->empty()) {
    const Domain e = face.trim->extent();
    const Domain n{std::max(d.u0, e.u0), std::min(d.u1, e.u1), std::max(d.v0, e.v0), std::min(d.v1, e.v1)};
    if (n.u1 > n.u0 && n.v1 > n.v0) d = n;
  }
  return d;
}

Vec2 domainLengths(const Face& face, const Domain& D) {
  constexpr int kLines = 5, kSegments = 16;
  const ParametricSurface& s = *face.surface;
  double lu = 0.0, lv = 0.0;
  for (int l = 0; l < kLines; ++l) {
    const double t = (l + 0.5) / kLines;
    const double v = D.v0 + t * D.height(), u = D.u0 + t * D.width();
    double su = 0.0, sv = 0.0;
    Vec3 pu = s.point(D.u0, v), pv = s.point(u, D.v0);
    for (int k = 1; k <= kSegments; ++k) {
      const Vec3 qu = s.point(cornerAt(D.u0, D.u1, k, kSegments), v);
      const Vec3 qv = s.point(u, cornerAt(D.v0, D.v1, k, kSegments));
      su += (qu - pu).norm();
      sv += (qv - pv).norm();
      pu = qu;
      pv = qv;
    }
    lu = std::max(lu, su);
    lv = std::max(lv, sv);
  }
  return {lu, lv};
}

std::pair<int, int> automaticSize(const Face& face, const Domain& domain, double texelSize, int minRes, int maxRes) {
  const Vec2 L = domainLengths(face, domain);
  const auto side = [&](double len) {
    const double n = texelSize > 0.0 ? std::ceil(len / texelSize) : double(maxRes);
    return static_cast<int>(std::clamp(std::isfinite(n) ? n : double(maxRes), double(minRes), double(maxRes)));
  };
  return {side(L.x()), side(L.y())};
}

void rowCoverage(const Trim& trim, const Domain& D, int width, double v0, double v1, int samples, std::span<float> out) {
  std::fill(out.begin(), out.begin() + width, 0.0f);
  const double du = D.width() / width;
  std::vector<std::pair<double, double>> spans;
  std::vector<double> acc(width, 0.0);
  for (int k = 0; k < samples; ++k) {
    trim.spans(v0 + (k + 0.5) * (v1 - v0) / samples, spans);
    for (auto [a, b] : spans) {
      a = std::max(a, D.u0);
      b = std::min(b, D.u1);
      if (!(b > a)) continue;
      const int c0 = std::clamp(static_cast<int>(std::floor((a - D.u0) / du)), 0, width - 1);
      const int c1 = std::clamp(static_cast<int>(std::floor((b - D.u0) / du)), 0, width - 1);
      for (int c = c0; c <= c1; ++c) {
        const double x0 = std::max(a, D.u0 + c * du), x1 = std::min(b, D.u0 + (c + 1) * du);
        if (x1 > x0) acc[c] += (x1 - x0) / du;
      }
    }
  }
  // Slivers of rounding size (a span ending a few ulps past a texel edge) are nothing.
  constexpr double kSliver = 1e-9;
  for (int c = 0; c < width; ++c) {
    const double f = acc[c] / samples;
    out[c] = f < kSliver ? 0.0f : f > 1.0 - kSliver ? 1.0f : static_cast<float>(f);
  }
}

void computeFaceMaps(std::span<const MapJob> jobs, unsigned channels, SurfaceMethod method, int trimSamples,
                     std::span<FaceImportance> out) {
  std::vector<Task> tasks;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    resizeOutputs(jobs[k], channels, out[k]);
    if (jobs[k].width <= 0 || jobs[k].height <= 0) continue;
    const int rows = std::max(1, kTexelsPerTask / jobs[k].width);
    for (int r = 0; r < jobs[k].height; r += rows) tasks.push_back({k, r, std::min(jobs[k].height, r + rows)});
  }
  std::vector<int> wide(tasks.size(), 0);
  parallelFor(tasks.size(), 1, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      const Task& T = tasks[t];
      wide[t] = mapRows(jobs[T.job], channels, method, trimSamples, T.r0, T.r1, out[T.job]);
    }
  });
  for (std::size_t t = 0; t < tasks.size(); ++t) out[tasks[t].job].wideTexels += wide[t];
}

namespace {

// Values this far below the largest count as none (planes give rounding noise).
constexpr double kNegligible = 1e-9;

double largest(std::span<const std::span<const float>> values) {
  double m = 0.0;
  for (const auto& v : values)
    for (float x : v)
      if (std::isfinite(x)) m = std::max(m, double(x));
  return m;
}

// Weights of the area quantile: area where the value is not negligible.
void bearingArea(std::span<const float> value, std::span<const float> area, std::span<const float> coverage,
                 double floor, std::vector<float>& out) {
  out.resize(value.size());
  for (std::size_t i = 0; i < value.size(); ++i)
    out[i] = value[i] > floor ? area[i] * (coverage.empty() ? 1.0f : coverage[i]) : 0.0f;
}

}  // namespace

double faceNormalizer(std::span<const FaceImportance* const> faces, double q) {
  std::vector<std::span<const float>> v(faces.size()), w(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k) v[k] = faces[k]->value;
  const double floor = kNegligible * largest(v);
  std::vector<std::vector<float>> weight(faces.size());
  parallelFor(faces.size(), 1, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) bearingArea(faces[k]->value, faces[k]->area, faces[k]->coverage, floor, weight[k]);
  });
  for (std::size_t k = 0; k < faces.size(); ++k) w[k] = weight[k];
  return weightedQuantile(v, w, q);
}

double meshNormalizer(std::span<const MeshImportance* const> meshes, std::span<const TriMesh* const> triMeshes,
                      double q) {
  std::vector<std::span<const float>> v(meshes.size()), w(meshes.size());
  for (std::size_t k = 0; k < meshes.size(); ++k) v[k] = meshes[k]->triangle;
  const double floor = kNegligible * largest(v);
  std::vector<std::vector<float>> area(meshes.size()), weight(meshes.size());
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const TriMesh& M = *triMeshes[k];
    area[k].resize(M.triangles.size());
    parallelFor(M.triangles.size(), std::size_t(1) << 15, [&](std::size_t t0, std::size_t t1) {
      for (std::size_t t = t0; t < t1; ++t) area[k][t] = static_cast<float>(triangleArea(M, t));
    });
    bearingArea(v[k], area[k], {}, floor, weight[k]);
    w[k] = weight[k];
  }
  return weightedQuantile(v, w, q);
}

void normalizeFaces(std::span<FaceImportance* const> faces, double normalizer) {
  const float inv = normalizer > 0.0 ? static_cast<float>(1.0 / normalizer) : 0.0f;
  parallelFor(faces.size(), 1, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
      FaceImportance& f = *faces[k];
      const std::size_t n = f.value.size();
      f.normalized.resize(n);
      f.seedWeight.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        f.normalized[i] = f.coverage[i] > 0.0f ? std::clamp(f.value[i] * inv, 0.0f, 1.0f) : 0.0f;
        f.seedWeight[i] = f.normalized[i] * f.area[i] * f.coverage[i];
      }
    }
  });
}

double expectedSilhouetteLength(const FaceImportance& f) {
  if (f.intrinsic.size() != f.area.size())
    throw std::invalid_argument("expectedSilhouetteLength: the map has no intrinsic channel");
  double sum = 0.0;
  for (std::size_t i = 0; i < f.area.size(); ++i) sum += double(f.intrinsic[i]) * f.area[i] * f.coverage[i];
  return sum;
}

std::vector<std::uint8_t> texelsAtLevel(const FaceImportance& f, float t) {
  std::vector<std::uint8_t> m(f.normalized.size());
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = f.coverage[i] > 0.0f && f.normalized[i] >= t;
  return m;
}

std::vector<int> edgesAtLevel(const MeshImportance& m, float t) {
  std::vector<int> out;
  for (std::size_t e = 0; e < m.edgeNormalized.size(); ++e)
    if (m.informative[e] && m.edgeNormalized[e] >= t) out.push_back(static_cast<int>(e));
  return out;
}

std::vector<int> trianglesAtLevel(const MeshImportance& m, float t) {
  std::vector<int> out;
  for (std::size_t k = 0; k < m.triangleNormalized.size(); ++k)
    if (m.triangleNormalized[k] >= t) out.push_back(static_cast<int>(k));
  return out;
}

double areaFractionAtLevel(const SceneImportance& s, const Scene& scene, float t) {
  double total = 0.0, above = 0.0;
  for (std::size_t o = 0; o < s.objects.size(); ++o) {
    for (const FaceImportance& f : s.objects[o].faces)
      for (std::size_t i = 0; i < f.area.size(); ++i) {
        const double a = double(f.area[i]) * f.coverage[i];
        total += a;
        if (f.coverage[i] > 0.0f && f.normalized[i] >= t) above += a;
      }
    if (const auto& m = s.objects[o].mesh; m && scene.objects[o].mesh) {
      const TriMesh& M = *scene.objects[o].mesh;
      for (std::size_t k = 0; k < m->triangleNormalized.size(); ++k) {
        const double a = triangleArea(M, k);
        total += a;
        if (m->triangleNormalized[k] >= t) above += a;
      }
    }
  }
  return total > 0.0 ? above / total : 0.0;
}

}  // namespace silimp
