#include "render/depth_buffer.hpp"

#include <algorithm>
#include <string>
#include <bit>
#include <cmath>
#include <type_traits>

#include "core/error.hpp"
#include "core/memory.hpp"
#include "core/parallel.hpp"

namespace silimp {
namespace {

constexpr int kBandRows = 16;

// Coefficients (a, b, c) of the plane q(x, y) = a x + b y + c through three
// screen points carrying values q0, q1, q2; false for a degenerate triangle.
struct Plane {
  double a = 0, b = 0, c = 0;
  double at(double x, double y) const { return a * x + b * y + c; }
};

bool planeThrough(const Vec3& p0, const Vec3& p1, const Vec3& p2, double q0, double q1, double q2, Plane& out) {
  const double x1 = p1.x() - p0.x(), y1 = p1.y() - p0.y(), x2 = p2.x() - p0.x(), y2 = p2.y() - p0.y();
  const double det = x1 * y2 - x2 * y1;
  if (!(std::abs(det) > 1e-12)) return false;
  const double d1 = q1 - q0, d2 = q2 - q0;
  out.a = (d1 * y2 - d2 * y1) / det;
  out.b = (x1 * d2 - x2 * d1) / det;
  out.c = q0 - out.a * p0.x() - out.b * p0.y();
  return true;
}

// Triangles per chunk of the parts' concatenated triangle lists (clipping
// and binning work chunk by chunk, so the order is the serial one).
constexpr std::size_t kChunk = 16384;

// A world point in buffer coordinates: x, y in buffer pixels, and depth.
Vec3 toBuffer(const Camera& camera, double scale, const Vec3& p) {
  const ScreenPoint q = camera.project(p);
  return Vec3(q.x * scale, q.y * scale, q.depth);
}

// The opaque parts' triangles as one list, walked in chunks of kChunk.
struct TriangleList {
  std::vector<std::size_t> start;  // part i's first triangle in the list (transparent parts: none)
  std::size_t total = 0, chunks = 0;

  explicit TriangleList(const SceneTessellation& scene) : start(scene.parts.size() + 1, 0) {
    for (std::size_t i = 0; i < scene.parts.size(); ++i)
      start[i + 1] = start[i] + (scene.parts[i].transparent ? 0 : scene.parts[i].triangles().size());
    total = start.back();
    chunks = (total + kChunk - 1) / kChunk;
  }
  // visit(part, triangle of that part) for every triangle of chunk c, in order.
  template <class Visit>
  void forChunk(std::size_t c, Visit&& visit) const {
    const std::size_t g0 = c * kChunk, g1 = std::min(total, g0 + kChunk);
    std::size_t part = std::upper_bound(start.begin(), start.end(), g0) - start.begin() - 1;
    for (std::size_t g = g0; g < g1; ++g) {
      while (g >= start[part + 1]) ++part;
      visit(part, g - start[part]);
    }
  }
};

// Clipping a triangle with 1 (2) corners in front of the near depth gives 1
// (2) triangles and 2 new vertices; m has bit k set for corner k in front.
int clippedTriangles(int m) {
  const int n = std::popcount(static_cast<unsigned>(m));
  return n == 3 ? 1 : n;
}
int clippedVertices(int m) {
  const int n = std::popcount(static_cast<unsigned>(m));
  return n == 1 || n == 2 ? 2 : 0;
}

// The edge functions a x + b y + c of a screen triangle, oriented so that
// the inside is >= 0.
struct EdgeFunctions {
  double a[3], b[3], c[3];
};

EdgeFunctions edgeFunctions(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3* P[3] = {&p0, &p1, &p2};
  EdgeFunctions e;
  const double area = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
  const double sgn = area > 0 ? 1.0 : -1.0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 &a = *P[k], &c = *P[(k + 1) % 3];
    e.a[k] = sgn * (a.y() - c.y());
    e.b[k] = sgn * (c.x() - a.x());
    e.c[k] = sgn * (a.x() * c.y() - a.y() * c.x());
  }
  return e;
}

// The pixel columns [first, last] of row y (a pixel centre) whose centres
// are inside the triangle, clamped to [0, width); empty (last < first) when
// the row misses it.
struct Columns {
  int first, last;
};

Columns rowSpan(const EdgeFunctions& e, double y, int width) {
  double xl = -HUGE_VAL, xr = HUGE_VAL;
  for (int k = 0; k < 3; ++k) {  // a x + (b y + c) >= 0
    const double rest = e.b[k] * y + e.c[k];
    if (e.a[k] > 0.0) xl = std::max(xl, -rest / e.a[k]);
    else if (e.a[k] < 0.0) xr = std::min(xr, -rest / e.a[k]);
    else if (rest < 0.0) xr = -HUGE_VAL;
  }
  if (!(xl <= xr)) return {0, -1};
  return {std::max(0, static_cast<int>(std::ceil(xl - 0.5))),
          std::min(width - 1, static_cast<int>(std::floor(xr - 0.5)))};
}

}  // namespace

DepthBuffer::DepthBuffer(const SceneTessellation& scene, const Camera& camera, int scale)
    : camera_(camera), scale_(scale) {
  if (scale < 1 || scale > 16) throw InputError("depth buffer: scale must be in [1, 16]");
  const long w = static_cast<long>(camera.width()) * scale, h = static_cast<long>(camera.height()) * scale;
  if (w * h > (1L << 28))  // 1 GiB of depths
    throw InputError("depth buffer: " + std::to_string(w) + "x" + std::to_string(h) +
                     " samples is over 2^28; ask for a smaller picture or a lower --buffer-scale (now " +
                     std::to_string(scale) + ")");
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
  rasterize(scene);
}

// Triangles binned by bands of kBandRows rows.
struct DepthBuffer::Bins {
  std::vector<int> rowLo, rowHi;  // per primitive: the rows it covers (-1: none, off screen)
  std::vector<int> start;         // band b holds binned[start[b] .. start[b + 1])
  std::vector<int> binned;        // primitives, band-major, in primitive order within a band
};

void DepthBuffer::rasterize(const SceneTessellation& scene) {
  perspective_ = camera_.projection() == Projection::Perspective;
  const auto storage = std::make_shared<BlockArena>();
  clipTriangles(scene, projectVertices(scene));
  planes_ = storage->take<PrimPlanes>(tris_.size());
  setUpPlanes(scene);
  const Bins bins = binByBands();
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  depth_ = storage->take<float>(pixels);
  prim_ = storage->take<std::int32_t>(pixels);
  drawBands(bins);
  storage_ = storage;
}

// Vertices of every opaque part, projected in parallel, with their (u,v),
// and what each part is. Returns each part's first vertex.
std::vector<std::size_t> DepthBuffer::projectVertices(const SceneTessellation& scene) {
  std::vector<std::size_t> vertexStart(scene.parts.size() + 1, 0);
  for (std::size_t i = 0; i < scene.parts.size(); ++i)
    vertexStart[i + 1] = vertexStart[i] + (scene.parts[i].transparent ? 0 : scene.parts[i].positions().size());
  verts_.resize(vertexStart.back());
  uv_.resize(vertexStart.back());
  partTrim_.assign(scene.parts.size(), nullptr);
  partTol_.assign(scene.parts.size(), 0.0);
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    partTol_[i] = scene.parts[i].tolerance;
    partTrim_[i] = scene.parts[i].trim.get();
  }
  parallelFor(scene.parts.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const TessellatedPart& part = scene.parts[i];
      if (part.transparent) continue;
      const auto pos = part.positions();
      for (std::size_t k = 0; k < pos.size(); ++k) {
        verts_[vertexStart[i] + k] = toBuffer(camera_, scale_, pos[k]);
        uv_[vertexStart[i] + k] = part.uv(static_cast<int>(k));
      }
    }
  });
  return vertexStart;
}

// The primitives: every opaque triangle, perspective ones crossing the near
// depth clipped there (Sutherland-Hodgman in world space; the pieces get new
// vertices). Counted per chunk, then filled in parallel at exact offsets.
void DepthBuffer::clipTriangles(const SceneTessellation& scene, const std::vector<std::size_t>& vertexStart) {
  const double nearZ = camera_.nearDepth();
  const TriangleList list(scene);
  // Bit k set: corner k is in front of the near depth.
  auto frontMask = [&](std::size_t part, std::size_t t) {
    const auto& T = scene.parts[part].triangles()[t];
    const int o = static_cast<int>(vertexStart[part]);
    int m = 0;
    for (int k = 0; k < 3; ++k) m |= (!perspective_ || verts_[T[k] + o].z() >= nearZ ? 1 : 0) << k;
    return m;
  };
  std::vector<std::size_t> chunkTris(list.chunks + 1, 0), chunkVerts(list.chunks + 1, 0);
  parallelFor(list.chunks, 1, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c)
      list.forChunk(c, [&](std::size_t part, std::size_t t) {
        const int m = frontMask(part, t);
        chunkTris[c + 1] += clippedTriangles(m);
        chunkVerts[c + 1] += clippedVertices(m);
      });
  });
  for (std::size_t c = 0; c < list.chunks; ++c) {
    chunkTris[c + 1] += chunkTris[c];
    chunkVerts[c + 1] += chunkVerts[c];
  }
  const std::size_t nt = chunkTris[list.chunks], baseVerts = verts_.size();
  if (nt > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
      baseVerts + chunkVerts[list.chunks] > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw InputError("depth buffer: too many triangles");
  verts_.resize(baseVerts + chunkVerts[list.chunks]);
  uv_.resize(baseVerts + chunkVerts[list.chunks]);
  tris_.resize(nt);
  triPart_.resize(nt);
  triSource_.resize(nt);
  triTrim_.resize(nt);
  parallelFor(list.chunks, 1, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c) {
      std::size_t ot = chunkTris[c], ov = baseVerts + chunkVerts[c];
      list.forChunk(c, [&](std::size_t i, std::size_t t) {
        const TessellatedPart& part = scene.parts[i];
        const auto& T = part.triangles()[t];
        const int o = static_cast<int>(vertexStart[i]);
        const Eigen::Vector3i g(T[0] + o, T[1] + o, T[2] + o);
        const int m = frontMask(i, t);
        auto add = [&](const Eigen::Vector3i& v) {
          tris_[ot] = v;
          triPart_[ot] = static_cast<int>(i);
          triSource_[ot] = static_cast<int>(t);
          triTrim_[ot] = part.crossesTrim(static_cast<int>(t)) ? 1 : 0;
          ++ot;
        };
        if (m == 7) {
          add(g);
          return;
        }
        if (m == 0) return;
        const auto pos = part.positions();
        int poly[4], n = 0;
        for (int k = 0; k < 3; ++k) {
          const int a = k, b = (k + 1) % 3;
          const bool fa = (m >> a) & 1, fb = (m >> b) & 1;
          if (fa) poly[n++] = g[a];
          if (fa != fb) {
            const Vec3 &pa = pos[T[a]], &pb = pos[T[b]];
            const double za = camera_.depthOf(pa), zb = camera_.depthOf(pb);
            const double u = (nearZ - za) / (zb - za);
            verts_[ov] = toBuffer(camera_, scale_, pa + u * (pb - pa));
            verts_[ov].z() = nearZ;
            uv_[ov] = part.uv(T[a]) + u * (part.uv(T[b]) - part.uv(T[a]));
            poly[n++] = static_cast<int>(ov++);
          }
        }
        for (int k = 1; k + 1 < n; ++k) add(Eigen::Vector3i(poly[0], poly[k], poly[k + 1]));
      });
    }
  });
}

// Per primitive: barycentric and depth planes, depth slope (world depth per
// buffer pixel, for tolerances) and facing: counter-clockwise seen from
// outside means clockwise on the y-down screen when the outside faces the
// viewer.
void DepthBuffer::setUpPlanes(const SceneTessellation& scene) {
  const bool persp = perspective_;
  parallelFor(tris_.size(), 4096, [&](std::size_t b, std::size_t e) {
    for (std::size_t t = b; t < e; ++t) {
      const Vec3 &p0 = verts_[tris_[t][0]], &p1 = verts_[tris_[t][1]], &p2 = verts_[tris_[t][2]];
      PrimPlanes& q = planes_[t];
      q = PrimPlanes{0, 0, 0, 0, 0, 0, 0, 0, HUGE_VAL, HUGE_VAL, 0};
      const double area = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
      q.front = (area < 0.0) != scene.parts[triPart_[t]].reversed ? 1 : 0;
      Plane b1, b2, z;
      const bool ok = planeThrough(p0, p1, p2, 0.0, 1.0, 0.0, b1) && planeThrough(p0, p1, p2, 0.0, 0.0, 1.0, b2) &&
                      (persp ? planeThrough(p0, p1, p2, 1.0 / p0.z(), 1.0 / p1.z(), 1.0 / p2.z(), z)
                             : planeThrough(p0, p1, p2, p0.z(), p1.z(), p2.z(), z));
      if (!ok) continue;  // degenerate on screen: never drawn
      q.ua = b1.a, q.ub = b1.b, q.uc = b1.c;
      q.va = b2.a, q.vb = b2.b, q.vc = b2.c;
      q.za = z.a, q.zb = z.b, q.zc = z.c;
      if (!persp) {
        q.slope = std::hypot(z.a, z.b);
      } else {
        const double zm = 3.0 / (1.0 / p0.z() + 1.0 / p1.z() + 1.0 / p2.z());
        q.slope = zm * zm * std::hypot(z.a, z.b);  // |grad z| = z^2 |grad 1/z|
      }
    }
  });
}

// Primitives by bands of rows: counted per chunk and band, then filled in
// parallel (band-major, chunk order within a band: deterministic).
DepthBuffer::Bins DepthBuffer::binByBands() const {
  const int bands = (height_ + kBandRows - 1) / kBandRows;
  const std::size_t nt = tris_.size(), tchunks = (nt + kChunk - 1) / kChunk;
  Bins bins;
  bins.rowLo.assign(nt, -1);
  bins.rowHi.assign(nt, -1);
  std::vector<int> cb(tchunks * bands, 0);  // count of chunk c in band b at [c * bands + b]
  parallelFor(tchunks, 1, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c)
      for (std::size_t t = c * kChunk; t < std::min(nt, (c + 1) * kChunk); ++t) {
        const Vec3 &p0 = verts_[tris_[t][0]], &p1 = verts_[tris_[t][1]], &p2 = verts_[tris_[t][2]];
        const double ylo = std::min({p0.y(), p1.y(), p2.y()}), yhi = std::max({p0.y(), p1.y(), p2.y()});
        const double xlo = std::min({p0.x(), p1.x(), p2.x()}), xhi = std::max({p0.x(), p1.x(), p2.x()});
        if (!(yhi >= 0.0 && ylo < height_ && xhi >= 0.0 && xlo < width_)) continue;  // off screen (or NaN)
        const int r0 = std::max(0, static_cast<int>(std::ceil(ylo - 0.5)));
        const int r1 = std::min(height_ - 1, static_cast<int>(std::floor(yhi - 0.5)));
        if (r0 > r1) continue;
        bins.rowLo[t] = r0;
        bins.rowHi[t] = r1;
        for (int b = r0 / kBandRows; b <= r1 / kBandRows; ++b) ++cb[c * bands + b];
      }
  });
  bins.start.assign(bands + 1, 0);
  std::vector<int> fillStart(tchunks * bands, 0);  // where chunk c's primitives of band b go
  int run = 0;
  for (int b = 0; b < bands; ++b) {
    bins.start[b] = run;
    for (std::size_t c = 0; c < tchunks; ++c) {
      fillStart[c * bands + b] = run;
      run += cb[c * bands + b];
    }
  }
  bins.start[bands] = run;
  bins.binned.resize(run);
  parallelFor(tchunks, 1, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c) {
      int* fill = &fillStart[c * bands];
      for (std::size_t t = c * kChunk; t < std::min(nt, (c + 1) * kChunk); ++t)
        if (bins.rowLo[t] >= 0)
          for (int b = bins.rowLo[t] / kBandRows; b <= bins.rowHi[t] / kBandRows; ++b)
            bins.binned[fill[b]++] = static_cast<int>(t);
    }
  });
  return bins;
}

// Band by band in parallel: cleared, then its primitives drawn in order.
void DepthBuffer::drawBands(const Bins& bins) {
  const int bands = static_cast<int>(bins.start.size()) - 1;
  parallelFor(bands, 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t band = b0; band < b1; ++band) {
      const int y0 = static_cast<int>(band) * kBandRows, y1 = std::min(height_, y0 + kBandRows) - 1;
      const std::size_t p0 = static_cast<std::size_t>(y0) * width_, p1 = static_cast<std::size_t>(y1 + 1) * width_;
      std::fill(depth_.begin() + p0, depth_.begin() + p1, kEmpty);
      std::fill(prim_.begin() + p0, prim_.begin() + p1, -1);
      for (int it = bins.start[band]; it < bins.start[band + 1]; ++it) drawTriangle(bins.binned[it], y0, y1, bins);
    }
  });
}

// Primitive t's pixels in rows [y0, y1]: each keeps the nearest fragment
// (ties: the lower primitive), inside the trim where a trim crosses t.
void DepthBuffer::drawTriangle(int t, int y0, int y1, const Bins& bins) {
  // Locals, not members, in the pixel loop: the trim test's call would
  // otherwise make the compiler reload them for every pixel.
  const bool persp = perspective_;
  const int width = width_;
  float* const depth = depth_.data();
  std::int32_t* const prim = prim_.data();
  const Vec3 &p0 = verts_[tris_[t][0]], &p1 = verts_[tris_[t][1]], &p2 = verts_[tris_[t][2]];
  const PrimPlanes& pq = planes_[t];
  if (!(pq.slope < HUGE_VAL)) return;  // degenerate on screen
  const Plane zp{pq.za, pq.zb, pq.zc};
  // (u,v) (over depth, in perspective) as planes, for the trim test.
  Plane up, vp;
  const Trim* trim = triTrim_[t] ? partTrim_[triPart_[t]] : nullptr;
  if (trim) {
    const Vec2 &t0 = uv_[tris_[t][0]], &t1 = uv_[tris_[t][1]], &t2 = uv_[tris_[t][2]];
    if (persp) {
      planeThrough(p0, p1, p2, t0.x() / p0.z(), t1.x() / p1.z(), t2.x() / p2.z(), up);
      planeThrough(p0, p1, p2, t0.y() / p0.z(), t1.y() / p1.z(), t2.y() / p2.z(), vp);
    } else {
      planeThrough(p0, p1, p2, t0.x(), t1.x(), t2.x(), up);
      planeThrough(p0, p1, p2, t0.y(), t1.y(), t2.y(), vp);
    }
  }
  const EdgeFunctions edges = edgeFunctions(p0, p1, p2);
  const int r0 = std::max(y0, bins.rowLo[t]), r1 = std::min(y1, bins.rowHi[t]);
  // The pixel loop twice: with the trim test, and without it where no trim
  // crosses t (the test's call would keep the loop's values out of registers).
  const auto scan = [&](auto trimmed) {
    for (int py = r0; py <= r1; ++py) {
      const double y = py + 0.5;
      const Columns cols = rowSpan(edges, y, width);
      std::size_t idx = static_cast<std::size_t>(py) * width + cols.first;
      for (int px = cols.first; px <= cols.last; ++px, ++idx) {
        const double x = px + 0.5;
        const double q = zp.at(x, y);
        const double z = persp ? 1.0 / q : q;
        const float zf = static_cast<float>(z);
        if (!(zf < depth[idx] || (zf == depth[idx] && t < prim[idx]))) continue;
        if constexpr (decltype(trimmed)::value) {
          double u = up.at(x, y), v = vp.at(x, y);
          if (persp) {
            u *= z;
            v *= z;
          }
          if (!trim->inside(u, v)) continue;
        }
        depth[idx] = zf;
        prim[idx] = t;
      }
    }
  };
  if (trim) {
    scan(std::true_type{});
  } else {
    scan(std::false_type{});
  }
}

Vec3 DepthBuffer::barycentric(int prim, double bx, double by) const {
  const PrimPlanes& q = planes_[prim];
  const double b1 = q.ua * bx + q.ub * by + q.uc, b2 = q.va * bx + q.vb * by + q.vc;
  return {1.0 - b1 - b2, b1, b2};
}

Vec2 DepthBuffer::planeUV(int prim, double bx, double by) const {
  const Vec3 b = barycentric(prim, bx, by);
  const Eigen::Vector3i& t = tris_[prim];
  if (camera_.projection() == Projection::Orthographic) return b[0] * uv_[t[0]] + b[1] * uv_[t[1]] + b[2] * uv_[t[2]];
  const double w0 = b[0] / verts_[t[0]].z(), w1 = b[1] / verts_[t[1]].z(), w2 = b[2] / verts_[t[2]].z();
  const double sum = w0 + w1 + w2;
  return (w0 * uv_[t[0]] + w1 * uv_[t[1]] + w2 * uv_[t[2]]) / sum;
}

}  // namespace silimp
