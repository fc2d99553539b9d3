#include "render/depth_buffer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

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

}  // namespace

DepthBuffer::DepthBuffer(const SceneTessellation& scene, const Camera& camera, int scale)
    : camera_(camera), scale_(scale) {
  if (scale < 1 || scale > 16) throw InputError("depth buffer: scale must be in [1, 16]");
  const long w = static_cast<long>(camera.width()) * scale, h = static_cast<long>(camera.height()) * scale;
  if (w * h > (1L << 28)) throw InputError("depth buffer: picture too large for the depth buffer");
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
  rasterize(scene);
}

void DepthBuffer::rasterize(const SceneTessellation& scene) {
  const auto storage = std::make_shared<BlockArena>();
  const bool persp = camera_.projection() == Projection::Perspective;
  const double nearZ = camera_.nearDepth();
  const double s = scale_;
  auto project = [&](const Vec3& p) {
    const ScreenPoint q = camera_.project(p);
    return Vec3(q.x * s, q.y * s, q.depth);
  };

  // Vertices of every opaque part, projected in parallel.
  std::vector<std::size_t> vertexStart(scene.parts.size() + 1, 0);
  for (std::size_t i = 0; i < scene.parts.size(); ++i)
    vertexStart[i + 1] = vertexStart[i] + (scene.parts[i].transparent ? 0 : scene.parts[i].positions().size());
  verts_.resize(vertexStart.back());
  uv_.resize(vertexStart.back());
  partTrim_.assign(scene.parts.size(), nullptr);
  partObject_.assign(scene.parts.size(), -1);
  partFace_.assign(scene.parts.size(), -1);
  partTol_.assign(scene.parts.size(), 0.0);
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    partTol_[i] = scene.parts[i].tolerance;
    partTrim_[i] = scene.parts[i].trim.get();
    partObject_[i] = scene.parts[i].object;
    partFace_[i] = scene.parts[i].face;
  }
  parallelFor(scene.parts.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const TessellatedPart& part = scene.parts[i];
      if (part.transparent) continue;
      const auto pos = part.positions();
      for (std::size_t k = 0; k < pos.size(); ++k) {
        verts_[vertexStart[i] + k] = project(pos[k]);
        uv_[vertexStart[i] + k] = part.uv(static_cast<int>(k));
      }
    }
  });

  // Triangles, in chunks of the parts' concatenated triangle lists: counted,
  // then filled in parallel at exact offsets (the order is the serial one).
  // Perspective triangles crossing the near depth are clipped there (the
  // pieces get new vertices).
  std::vector<std::size_t> triStart(scene.parts.size() + 1, 0);
  for (std::size_t i = 0; i < scene.parts.size(); ++i)
    triStart[i + 1] = triStart[i] + (scene.parts[i].transparent ? 0 : scene.parts[i].triangles().size());
  const std::size_t total = triStart.back();
  constexpr std::size_t kChunk = 16384;
  const std::size_t chunks = (total + kChunk - 1) / kChunk;
  // For every input triangle of a chunk, in order: its part, its index there.
  auto forChunk = [&](std::size_t c, auto&& visit) {
    const std::size_t g0 = c * kChunk, g1 = std::min(total, g0 + kChunk);
    std::size_t part = std::upper_bound(triStart.begin(), triStart.end(), g0) - triStart.begin() - 1;
    for (std::size_t g = g0; g < g1; ++g) {
      while (g >= triStart[part + 1]) ++part;
      visit(part, g - triStart[part]);
    }
  };
  auto frontMask = [&](std::size_t part, std::size_t t) {
    const auto& T = scene.parts[part].triangles()[t];
    const int o = static_cast<int>(vertexStart[part]);
    int m = 0;
    for (int k = 0; k < 3; ++k) m |= (!persp || verts_[T[k] + o].z() >= nearZ ? 1 : 0) << k;
    return m;
  };
  // Clipping a triangle with 1 (2) corners in front gives 1 (2) triangles
  // and 2 new vertices.
  auto outTris = [](int m) { const int n = std::popcount(static_cast<unsigned>(m)); return n == 3 ? 1 : n; };
  auto outVerts = [](int m) { const int n = std::popcount(static_cast<unsigned>(m)); return n == 1 || n == 2 ? 2 : 0; };
  std::vector<std::size_t> chunkTris(chunks + 1, 0), chunkVerts(chunks + 1, 0);
  parallelFor(chunks, 1, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c)
      forChunk(c, [&](std::size_t part, std::size_t t) {
        const int m = frontMask(part, t);
        chunkTris[c + 1] += outTris(m);
        chunkVerts[c + 1] += outVerts(m);
      });
  });
  for (std::size_t c = 0; c < chunks; ++c) {
    chunkTris[c + 1] += chunkTris[c];
    chunkVerts[c + 1] += chunkVerts[c];
  }
  if (chunkTris[chunks] > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
      verts_.size() + chunkVerts[chunks] > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw InputError("depth buffer: too many triangles");
  const std::size_t baseVerts = verts_.size();
  verts_.resize(baseVerts + chunkVerts[chunks]);
  uv_.resize(baseVerts + chunkVerts[chunks]);
  tris_.resize(chunkTris[chunks]);
  triPart_.resize(chunkTris[chunks]);
  triSource_.resize(chunkTris[chunks]);
  triTrim_.resize(chunkTris[chunks]);
  parallelFor(chunks, 1, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c) {
      std::size_t ot = chunkTris[c], ov = baseVerts + chunkVerts[c];
      forChunk(c, [&](std::size_t i, std::size_t t) {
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
        // Sutherland-Hodgman against depth >= near, in world space.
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
            verts_[ov] = project(pa + u * (pb - pa));
            verts_[ov].z() = nearZ;
            uv_[ov] = part.uv(T[a]) + u * (part.uv(T[b]) - part.uv(T[a]));
            poly[n++] = static_cast<int>(ov++);
          }
        }
        for (int k = 1; k + 1 < n; ++k) add(Eigen::Vector3i(poly[0], poly[k], poly[k + 1]));
      });
    }
  });

  // Per primitive: barycentric and depth planes, depth slope (world depth
  // per buffer pixel, for tolerances) and facing: counter-clockwise seen
  // from outside means clockwise on the y-down screen when the outside
  // faces the viewer.
  perspective_ = persp;
  planes_ = storage->take<PrimPlanes>(tris_.size());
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

  // Bin triangles by bands of rows: counted per chunk and band, then filled
  // in parallel (band-major, chunk order within a band: deterministic).
  const int bands = (height_ + kBandRows - 1) / kBandRows;
  const std::size_t nt = tris_.size(), tchunks = (nt + kChunk - 1) / kChunk;
  std::vector<int> rowLo(nt, -1), rowHi(nt, -1);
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
        rowLo[t] = r0;
        rowHi[t] = r1;
        for (int b = r0 / kBandRows; b <= r1 / kBandRows; ++b) ++cb[c * bands + b];
      }
  });
  std::vector<int> count(bands + 1, 0);
  std::vector<int> start(tchunks * bands, 0);
  {
    int run = 0;
    for (int b = 0; b < bands; ++b) {
      count[b] = run;
      for (std::size_t c = 0; c < tchunks; ++c) {
        start[c * bands + b] = run;
        run += cb[c * bands + b];
      }
    }
    count[bands] = run;
  }
  std::vector<int> binned(count[bands]);
  parallelFor(tchunks, 1, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c) {
      int* fill = &start[c * bands];
      for (std::size_t t = c * kChunk; t < std::min(nt, (c + 1) * kChunk); ++t)
        if (rowLo[t] >= 0)
          for (int b = rowLo[t] / kBandRows; b <= rowHi[t] / kBandRows; ++b) binned[fill[b]++] = static_cast<int>(t);
    }
  });

  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  depth_ = storage->take<float>(pixels);
  prim_ = storage->take<std::int32_t>(pixels);
  parallelFor(bands, 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t band = b0; band < b1; ++band) {
      const int y0 = static_cast<int>(band) * kBandRows, y1 = std::min(height_, y0 + kBandRows) - 1;
      const std::size_t p0 = static_cast<std::size_t>(y0) * width_, p1 = static_cast<std::size_t>(y1 + 1) * width_;
      std::fill(depth_.begin() + p0, depth_.begin() + p1, kEmpty);
      std::fill(prim_.begin() + p0, prim_.begin() + p1, -1);
      for (int it = count[band]; it < count[band + 1]; ++it) {
        const int t = binned[it];
        const Vec3 &p0 = verts_[tris_[t][0]], &p1 = verts_[tris_[t][1]], &p2 = verts_[tris_[t][2]];
        const PrimPlanes& pq = planes_[t];
        if (!(pq.slope < HUGE_VAL)) continue;  // degenerate on screen
        const Plane zp{pq.za, pq.zb, pq.zc};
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
        // Edge functions, oriented so that the inside is >= 0.
        const Vec3* P[3] = {&p0, &p1, &p2};
        double ea[3], eb[3], ec[3];
        const double area = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
        const double sgn = area > 0 ? 1.0 : -1.0;
        for (int k = 0; k < 3; ++k) {
          const Vec3 &a = *P[k], &c = *P[(k + 1) % 3];
          ea[k] = sgn * (a.y() - c.y());
          eb[k] = sgn * (c.x() - a.x());
          ec[k] = sgn * (a.x() * c.y() - a.y() * c.x());
        }
        const int r0 = std::max(y0, rowLo[t]), r1 = std::min(y1, rowHi[t]);
        for (int py = r0; py <= r1; ++py) {
          const double y = py + 0.5;
          double xl = -HUGE_VAL, xr = HUGE_VAL;
          for (int k = 0; k < 3; ++k) {  // ea x + (eb y + ec) >= 0
            const double rest = eb[k] * y + ec[k];
            if (ea[k] > 0.0) xl = std::max(xl, -rest / ea[k]);
            else if (ea[k] < 0.0) xr = std::min(xr, -rest / ea[k]);
            else if (rest < 0.0) xr = -HUGE_VAL;
          }
          if (!(xl <= xr)) continue;
          const int c0 = std::max(0, static_cast<int>(std::ceil(xl - 0.5)));
          const int c1 = std::min(width_ - 1, static_cast<int>(std::floor(xr - 0.5)));
          std::size_t idx = static_cast<std::size_t>(py) * width_ + c0;
          for (int px = c0; px <= c1; ++px, ++idx) {
            const double x = px + 0.5;
            const double q = zp.at(x, y);
            const double z = persp ? 1.0 / q : q;
            const float zf = static_cast<float>(z);
            if (!(zf < depth_[idx] || (zf == depth_[idx] && t < prim_[idx]))) continue;
            if (trim) {
              double u = up.at(x, y), v = vp.at(x, y);
              if (persp) {
                u *= z;
                v *= z;
              }
              if (!trim->inside(u, v)) continue;
            }
            depth_[idx] = zf;
            prim_[idx] = t;
          }
        }
      }
    }
  });
  storage_ = storage;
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
