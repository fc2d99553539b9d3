#include "importance/importance_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "core/memory.hpp"
#include "core/parallel.hpp"
#include "importance/mesh_importance.hpp"
#include "importance/quantile.hpp"
#include "importance/surface_importance.hpp"

namespace silimp {

// The blocks of a set of maps, handed out as float channels.
struct TexelStorage {
  BlockArena blocks;
  std::span<float> texels(std::size_t n) { return blocks.take<float>(n); }
};

namespace {

// Texels per task: enough to amortise a derivsGrid call, small enough that
// scenes of few faces still spread over the threads.
constexpr int kTexelsPerTask = 8192;

// Corner coordinate k of n cells over [a, b], exactly b at the end.
double cornerAt(double a, double b, int k, int n) { return k == n ? b : a + (b - a) * k / n; }

// Sets f's size, domain and seams and takes its channels from `storage`,
// unset: the map code writes every texel, zeros included.
void allocateMap(const MapJob& job, unsigned channels, const std::shared_ptr<TexelStorage>& storage,
                 FaceImportance& f) {
  const ParametricSurface& s = *job.face->surface;
  const Domain sd = s.domain();
  f = FaceImportance{};
  f.width = job.width;
  f.height = job.height;
  f.domain = job.domain;
  f.periodicU = s.periodicU() && job.domain.u0 <= sd.u0 && job.domain.u1 >= sd.u1;
  f.periodicV = s.periodicV() && job.domain.v0 <= sd.v0 && job.domain.v1 >= sd.v1;
  f.storage = storage;
  const std::size_t n =
      static_cast<std::size_t>(std::max(job.width, 0)) * static_cast<std::size_t>(std::max(job.height, 0));
  f.value = storage->texels(n);
  f.coverage = storage->texels(n);
  f.area = storage->texels(n);
  if (channels & kMapPaper) f.paper = storage->texels(n);
  if (channels & kMapExact) f.exact = storage->texels(n);
  if (channels & kMapIntrinsic) f.intrinsic = storage->texels(n);
}

// One chunk of rows [r0, r1) of one map, and what it needs.
struct Chunk {
  const ParametricSurface& s;
  const MapJob& job;
  int r0, r1;
  double du, dv;
  SurfaceMethod method;
  bool paper;       // Eq. 3: a channel, or the method
  unsigned which;   // what cellImportance computes per texel (kMapExact, kMapIntrinsic)
  int colLo = 0, colHi = -1;  // the columns any row of the chunk needs evaluated
  int rows() const { return r1 - r0; }
  int cols() const { return colHi - colLo + 1; }
};

// One row's raw values, per column of the map (0 outside the covered
// texels), before they go to the channels: |N_u|^2 and |N_v|^2 per
// evaluated column (then, in place, their square roots).
struct RowValues {
  std::vector<double> nu, nv;
  std::vector<float> area, paper, exact, intrinsic;  // empty when not wanted
};

// Per-thread scratch, kept between tasks (fresh memory costs page faults).
struct Scratch {
  std::vector<int> lo, hi;  // the covered columns of each row of the chunk
  std::vector<double> cu, cv, us, vs;
  std::vector<SurfaceDerivs> cd, d;  // at the corners and at the centres
  std::vector<Vec3> corner;          // unit normals at the corners
  RowValues row;
};

// The coverage of the chunk's rows (into the map's channel), each row's
// covered columns [lo, hi] (lo > hi: none), and the chunk's columns.
void coverRows(const Trim* trim, int trimSamples, Chunk& k, std::span<float> coverage, Scratch& S) {
  const Domain& D = k.job.domain;
  const int W = k.job.width, H = k.job.height;
  S.lo.assign(k.rows(), W);
  S.hi.assign(k.rows(), -1);
  k.colLo = W;
  k.colHi = -1;
  for (int r = k.r0; r < k.r1; ++r) {
    const std::span<float> cov = coverage.subspan(static_cast<std::size_t>(r) * W, W);
    if (trim) {
      rowCoverage(*trim, D, W, cornerAt(D.v0, D.v1, r, H), cornerAt(D.v0, D.v1, r + 1, H), trimSamples, cov);
    } else {
      std::fill(cov.begin(), cov.end(), 1.0f);
    }
    int a = 0, b = W - 1;
    while (a < W && cov[a] <= 0.0f) ++a;
    while (b >= a && cov[b] <= 0.0f) --b;
    S.lo[r - k.r0] = a;
    S.hi[r - k.r0] = b;
    if (a <= b) k.colLo = std::min(k.colLo, a), k.colHi = std::max(k.colHi, b);
  }
}

// Unit normals at the texel corners of rows [r0, r1] and columns
// [colLo, colHi + 1], (cols + 1) to a row.
void cornerNormals(const Chunk& k, Scratch& S) {
  const Domain& D = k.job.domain;
  const int cw = k.cols() + 1;
  S.cu.resize(cw);
  S.cv.resize(k.rows() + 1);
  for (int c = 0; c < cw; ++c) S.cu[c] = cornerAt(D.u0, D.u1, k.colLo + c, k.job.width);
  for (int r = k.r0; r <= k.r1; ++r) S.cv[r - k.r0] = cornerAt(D.v0, D.v1, r, k.job.height);
  S.cd.resize(S.cu.size() * S.cv.size());
  k.s.derivsGrid(S.cu, S.cv, S.cd, 1);
  S.corner.resize(S.cd.size());
  for (std::size_t j = 0; j < S.cv.size(); ++j)
    for (int c = 0; c < cw; ++c) S.corner[j * cw + c] = k.s.frameAt(S.cu[c], S.cv[j], S.cd[j * cw + c]).n;
}

// Second-order derivatives at the texel centres of the chunk's rows and
// columns, in one call (the u basis is computed once).
void centreDerivatives(const Chunk& k, Scratch& S) {
  const Domain& D = k.job.domain;
  S.us.resize(k.cols());
  S.vs.resize(k.rows());
  for (int c = 0; c < k.cols(); ++c) S.us[c] = D.u0 + (k.colLo + c + 0.5) * k.du;
  for (int r = 0; r < k.rows(); ++r) S.vs[r] = D.v0 + (k.r0 + r + 0.5) * k.dv;
  S.d.resize(static_cast<std::size_t>(k.cols()) * k.rows());
  k.s.derivsGrid(S.us, S.vs, S.d, 2);
}

// The normal frame of a texel centre: normalFrame, frameAt's own first
// step, inlined; frameAt only where that fails.
NormalFrame texelFrame(const ParametricSurface& s, double u, double v, const SurfaceDerivs& d) {
  NormalFrame f = normalFrame(d);
  if (f.degenerate) f = s.frameAt(u, v, d);
  return f;
}

// Room for one row's values, all 0.
void clearRow(const Chunk& k, RowValues& row) {
  const std::size_t W = static_cast<std::size_t>(k.job.width);
  const auto clear = [](std::vector<float>& v, std::size_t n) { v.assign(n, 0.0f); };
  clear(row.area, W);
  clear(row.paper, k.paper ? W : 0);
  clear(row.exact, k.which & kMapExact ? W : 0);
  clear(row.intrinsic, k.which & kMapIntrinsic ? W : 0);
  row.nu.resize(std::max(k.cols(), 0));
  row.nv.resize(std::max(k.cols(), 0));
}

// Row r's texels in [lo, hi]: frame, area, |N_u|^2, |N_v|^2 and
// cellImportance's exact and intrinsic values, where the coverage is not
// 0. Returns the number of wide texels.
int texelRow(const Chunk& k, int r, int lo, int hi, std::span<const float> coverage, Scratch& S) {
  RowValues& row = S.row;
  const int cw = k.cols() + 1;
  const double v = S.vs[r - k.r0];
  int wide = 0;
  for (int c = lo; c <= hi; ++c) {
    const int e = c - k.colLo;  // the evaluated column
    row.nu[e] = row.nv[e] = 0.0;
    if (coverage[c] <= 0.0f) continue;  // every value stays 0
    const double u = S.us[e];
    const SurfaceDerivs& d = S.d[static_cast<std::size_t>(r - k.r0) * k.cols() + e];
    const NormalFrame f = texelFrame(k.s, u, v, d);
    row.area[c] = static_cast<float>(f.area * k.du * k.dv);
    row.nu[e] = f.nu.squaredNorm();
    row.nv[e] = f.nv.squaredNorm();
    if (!k.which) continue;
    std::array<Vec3, 4> corners;
    if (k.which & kMapExact) {
      const std::size_t j = static_cast<std::size_t>(r - k.r0) * cw + e;
      corners = {S.corner[j], S.corner[j + 1], S.corner[j + cw + 1], S.corner[j + cw]};
    }
    const CellImportance ci = cellImportance(k.s, u, v, d, f, k.du, k.dv, corners, k.which);
    if (k.which & kMapExact) row.exact[c] = static_cast<float>(ci.exact);
    if (k.which & kMapIntrinsic) row.intrinsic[c] = static_cast<float>(ci.intrinsic);
    wide += !ci.inHemisphere;
  }
  return wide;
}

// Square roots in place: std::sqrt's errno keeps GCC from vectorising them,
// so AVX does four at a time (IEEE square roots: the same values).
void sqrtInPlace(std::span<double> x) {
  std::size_t c = 0;
#if defined(__AVX__)
  for (; c + 4 <= x.size(); c += 4) _mm256_storeu_pd(x.data() + c, _mm256_sqrt_pd(_mm256_loadu_pd(x.data() + c)));
#endif
  for (; c < x.size(); ++c) x[c] = std::sqrt(x[c]);
}

// Eq. 3 over a row's covered texels, from their |N_u|^2 and |N_v|^2 (left
// as |N_u|, |N_v|); 0 where the coverage is 0. paperProbability without
// branches, so the compiler vectorises it (the texel loop would make the
// square roots and the division one latency chain per texel).
void paperRow(std::span<double> nu2, std::span<double> nv2, std::span<const float> coverage, double du, double dv,
              std::span<float> out) {
  sqrtInPlace(nu2);
  sqrtInPlace(nv2);
  const double au = std::abs(du), av = std::abs(dv);
  for (std::size_t c = 0; c < out.size(); ++c) {
    const double p = paperProbability(nu2[c], nv2[c], au, av);
    out[c] = coverage[c] > 0.0f ? static_cast<float>(p) : 0.0f;
  }
}

// Row r's values into the map's channels (those it has), `value` from the
// method's.
void storeRow(const Chunk& k, int r, const RowValues& row, FaceImportance& f) {
  const std::size_t W = static_cast<std::size_t>(k.job.width), at = static_cast<std::size_t>(r) * W;
  const auto put = [&](std::span<float> channel, const std::vector<float>& from) {
    if (!channel.empty()) std::copy(from.begin(), from.begin() + W, channel.begin() + at);
  };
  put(f.area, row.area);
  put(f.paper, row.paper);
  put(f.exact, row.exact);
  put(f.intrinsic, row.intrinsic);
  put(f.value, k.method == SurfaceMethod::Paper   ? row.paper
               : k.method == SurfaceMethod::Exact ? row.exact
                                                  : row.intrinsic);
}

// One chunk of rows of one map: coverage, then (where any texel is
// covered) corner normals and centre derivatives, then row by row the
// texels, Eq. 3 and the channels. Returns the number of wide texels.
int mapRows(const MapJob& job, unsigned channels, SurfaceMethod method, int trimSamples, int r0, int r1,
            FaceImportance& f) {
  thread_local Scratch S;
  const unsigned wanted = channels | channelOf(method);
  Chunk k{*job.face->surface, job, r0, r1, job.domain.width() / job.width, job.domain.height() / job.height,
          method, (wanted & kMapPaper) != 0, wanted & (kMapExact | kMapIntrinsic)};
  const Trim* trim = job.face->trim && !job.face->trim->empty() ? job.face->trim.get() : nullptr;
  coverRows(trim, trimSamples, k, f.coverage, S);
  if (k.colLo > k.colHi) {  // nothing covered: every channel 0
    clearRow(k, S.row);
    for (int r = r0; r < r1; ++r) storeRow(k, r, S.row, f);
    return 0;
  }
  if (k.which & kMapExact) cornerNormals(k, S);
  centreDerivatives(k, S);
  const std::size_t W = static_cast<std::size_t>(job.width);
  int wide = 0;
  for (int r = r0; r < r1; ++r) {
    const int lo = S.lo[r - r0], hi = S.hi[r - r0];
    const std::span<const float> coverage = std::span<const float>(f.coverage).subspan(r * W, W);
    clearRow(k, S.row);
    wide += texelRow(k, r, lo, hi, coverage, S);
    if (k.paper && lo <= hi) {
      const std::size_t n = static_cast<std::size_t>(hi - lo + 1), e = static_cast<std::size_t>(lo - k.colLo);
      paperRow(std::span<double>(S.row.nu).subspan(e, n), std::span<double>(S.row.nv).subspan(e, n),
               coverage.subspan(lo, n), k.du, k.dv, std::span<float>(S.row.paper).subspan(lo, n));
    }
    storeRow(k, r, S.row, f);
  }
  return wide;
}

// Values this far below the largest count as none (planes give rounding noise).
constexpr double kNegligible = 1e-9;

// `channel` when it has a texel per value, else a new one from f's storage.
std::span<float> channelOfSize(FaceImportance& f, std::span<float> channel) {
  if (channel.size() == f.value.size()) return channel;
  if (!f.storage) throw std::invalid_argument("normalizeFaces: a map without storage");
  return f.storage->texels(f.value.size());
}

double largest(std::span<const std::span<const float>> values) {
  double m = 0.0;
  for (const auto& v : values)
    for (float x : v)
      if (std::isfinite(x)) m = std::max(m, double(x));
  return m;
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

void rowCoverage(const Trim& trim, const Domain& D, int width, double v0, double v1, int samples,
                 std::span<float> out) {
  const double du = D.width() / width;
  thread_local std::vector<std::pair<double, double>> spans;
  thread_local std::vector<double> acc;
  acc.assign(width, 0.0);
  for (int k = 0; k < samples; ++k) {
    trim.spans(v0 + (k + 0.5) * (v1 - v0) / samples, spans);
    for (auto [a, b] : spans) {
      a = std::max(a, D.u0);
      b = std::min(b, D.u1);
      if (!(b > a)) continue;
      const int c0 = std::clamp(static_cast<int>(std::floor((a - D.u0) / du)), 0, width - 1);
      const int c1 = std::clamp(static_cast<int>(std::floor((b - D.u0) / du)), 0, width - 1);
      // Branch-free so that it vectorises (adding +0 changes nothing).
      double* const row = acc.data();
      const double u0 = D.u0;
      for (int c = c0; c <= c1; ++c) {
        const double x0 = std::max(a, u0 + c * du), x1 = std::min(b, u0 + (c + 1) * du);
        row[c] += x1 > x0 ? (x1 - x0) / du : 0.0;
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
  // Face by face: a face's channels are taken just before its rows fill
  // them (the first touches of fresh pages, then in cache); its row chunks
  // run in parallel (nested) for scenes of few faces.
  const auto storage = std::make_shared<TexelStorage>();
  parallelFor(jobs.size(), 1, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
      const MapJob& job = jobs[k];
      allocateMap(job, channels, storage, out[k]);
      if (job.width <= 0 || job.height <= 0) continue;
      const int rows = std::max(1, kTexelsPerTask / job.width);
      const std::size_t tasks = static_cast<std::size_t>((job.height + rows - 1) / rows);
      std::vector<int> wide(tasks, 0);
      parallelFor(tasks, 1, [&](std::size_t t0, std::size_t t1) {
        for (std::size_t t = t0; t < t1; ++t) {
          const int r0 = static_cast<int>(t) * rows;
          wide[t] = mapRows(job, channels, method, trimSamples, r0, std::min(job.height, r0 + rows), out[k]);
        }
      });
      for (int w : wide) out[k].wideTexels += w;
    }
  });
}

FaceImportance standaloneFaceMap(int width, int height, const Domain& domain, unsigned channels) {
  FaceImportance f;
  f.width = width;
  f.height = height;
  f.domain = domain;
  f.storage = std::make_shared<TexelStorage>();
  const std::size_t n = static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(height, 0));
  const auto zeros = [&] {
    const std::span<float> t = f.storage->texels(n);
    std::fill(t.begin(), t.end(), 0.0f);
    return t;
  };
  f.value = zeros();
  f.normalized = zeros();
  f.seedWeight = zeros();
  f.coverage = zeros();
  f.area = zeros();
  if (channels & kMapPaper) f.paper = zeros();
  if (channels & kMapExact) f.exact = zeros();
  if (channels & kMapIntrinsic) f.intrinsic = zeros();
  return f;
}

double normalizeFaces(std::span<FaceImportance* const> faces, double q) {
  std::vector<std::span<const float>> v(faces.size()), w(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k) v[k] = faces[k]->value;
  // The largest value, face by face in parallel (a maximum does not depend on the order).
  std::vector<double> top(faces.size(), 0.0);
  parallelFor(faces.size(), 1, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) top[k] = largest({&v[k], 1});
  });
  const double floor = kNegligible * (top.empty() ? 0.0 : *std::max_element(top.begin(), top.end()));
  // The quantile's weights go where the seed weights will: the importance-
  // bearing area of each texel.
  parallelFor(faces.size(), 1, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
      FaceImportance& f = *faces[k];
      f.seedWeight = channelOfSize(f, f.seedWeight);
      for (std::size_t i = 0; i < f.value.size(); ++i)
        f.seedWeight[i] = f.value[i] > floor ? f.area[i] * f.coverage[i] : 0.0f;
    }
  });
  for (std::size_t k = 0; k < faces.size(); ++k) w[k] = faces[k]->seedWeight;
  const double normalizer = weightedQuantile(v, w, q);
  const float inv = normalizer > 0.0 ? static_cast<float>(1.0 / normalizer) : 0.0f;
  parallelFor(faces.size(), 1, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
      FaceImportance& f = *faces[k];
      const std::size_t n = f.value.size();
      f.normalized = channelOfSize(f, f.normalized);
      for (std::size_t i = 0; i < n; ++i) {
        f.normalized[i] = f.coverage[i] > 0.0f ? std::clamp(f.value[i] * inv, 0.0f, 1.0f) : 0.0f;
        f.seedWeight[i] = f.normalized[i] * f.area[i] * f.coverage[i];
      }
    }
  });
  return normalizer;
}

double normalizeMeshes(std::span<MeshImportance* const> meshes, std::span<const TriMesh* const> triMeshes, double q) {
  std::vector<std::span<const float>> v(meshes.size()), w(meshes.size());
  for (std::size_t k = 0; k < meshes.size(); ++k) v[k] = meshes[k]->triangle;
  const double floor = kNegligible * largest(v);
  // Weights: triangle areas where the value is not negligible (held in
  // triangleNormalized until normalizeMesh overwrites it).
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const TriMesh& M = *triMeshes[k];
    MeshImportance& m = *meshes[k];
    m.triangleNormalized.resize(m.triangle.size());
    parallelFor(M.triangles.size(), std::size_t(1) << 15, [&](std::size_t t0, std::size_t t1) {
      for (std::size_t t = t0; t < t1; ++t)
        m.triangleNormalized[t] = m.triangle[t] > floor ? static_cast<float>(m.faces->areas[t]) : 0.0f;
    });
    w[k] = m.triangleNormalized;
  }
  const double normalizer = weightedQuantile(v, w, q);
  for (std::size_t k = 0; k < meshes.size(); ++k) normalizeMesh(*meshes[k], normalizer);
  return normalizer;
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
