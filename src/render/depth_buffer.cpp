#include "render/depth_buffer.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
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
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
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

  // Triangles; perspective ones crossing the near depth are clipped there
  // (the pieces get new vertices).
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const TessellatedPart& part = scene.parts[i];
    if (part.transparent) continue;
    const auto tri = part.triangles();
    const auto pos = part.positions();
    const int o = static_cast<int>(vertexStart[i]);
    for (std::size_t t = 0; t < tri.size(); ++t) {
      const Eigen::Vector3i g(tri[t][0] + o, tri[t][1] + o, tri[t][2] + o);
      const bool front[3] = {verts_[g[0]].z() >= nearZ, verts_[g[1]].z() >= nearZ, verts_[g[2]].z() >= nearZ};
      auto add = [&](const Eigen::Vector3i& v) {
        tris_.push_back(v);
        triPart_.push_back(static_cast<int>(i));
        triSource_.push_back(static_cast<int>(t));
        triTrim_.push_back(part.crossesTrim(static_cast<int>(t)) ? 1 : 0);
      };
      if (!persp || (front[0] && front[1] && front[2])) {
        add(g);
        continue;
      }
      if (!front[0] && !front[1] && !front[2]) continue;
      // Sutherland-Hodgman against depth >= near, in world space.
      std::vector<int> poly;
      for (int k = 0; k < 3; ++k) {
        const int a = k, b = (k + 1) % 3;
        const int la = tri[t][a], lb = tri[t][b];
        if (front[a]) poly.push_back(g[a]);
        if (front[a] != front[b]) {
          const double za = camera_.depthOf(pos[la]), zb = camera_.depthOf(pos[lb]);
          const double u = (nearZ - za) / (zb - za);
          verts_.push_back(project(pos[la] + u * (pos[lb] - pos[la])));
          verts_.back().z() = nearZ;
          uv_.push_back(part.uv(la) + u * (part.uv(lb) - part.uv(la)));
          poly.push_back(static_cast<int>(verts_.size()) - 1);
        }
      }
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) add(Eigen::Vector3i(poly[0], poly[k], poly[k + 1]));
    }
  }
  if (tris_.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw InputError("depth buffer: too many triangles");

  // Depth slope per primitive (world depth per buffer pixel), for
  // tolerances, and its facing: counter-clockwise seen from outside means
  // clockwise on the y-down screen when the outside faces the viewer.
  slope_.assign(tris_.size(), 0.0);
  front_.assign(tris_.size(), 0);
  parallelFor(tris_.size(), 4096, [&](std::size_t b, std::size_t e) {
    for (std::size_t t = b; t < e; ++t) {
      const Vec3 &p0 = verts_[tris_[t][0]], &p1 = verts_[tris_[t][1]], &p2 = verts_[tris_[t][2]];
      const double area = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
      front_[t] = (area < 0.0) != scene.parts[triPart_[t]].reversed ? 1 : 0;
      Plane pl;
      if (!persp) {
        slope_[t] = planeThrough(p0, p1, p2, p0.z(), p1.z(), p2.z(), pl) ? std::hypot(pl.a, pl.b) : HUGE_VAL;
      } else if (planeThrough(p0, p1, p2, 1.0 / p0.z(), 1.0 / p1.z(), 1.0 / p2.z(), pl)) {
        const double z = 3.0 / (1.0 / p0.z() + 1.0 / p1.z() + 1.0 / p2.z());
        slope_[t] = z * z * std::hypot(pl.a, pl.b);  // |grad z| = z^2 |grad 1/z|
      } else {
        slope_[t] = HUGE_VAL;
      }
    }
  });

  // Bin triangles by bands of rows (counting sort, deterministic).
  const int bands = (height_ + kBandRows - 1) / kBandRows;
  std::vector<int> rowLo(tris_.size()), rowHi(tris_.size());
  std::vector<int> count(bands + 1, 0);
  for (std::size_t t = 0; t < tris_.size(); ++t) {
    const Vec3 &p0 = verts_[tris_[t][0]], &p1 = verts_[tris_[t][1]], &p2 = verts_[tris_[t][2]];
    const double ylo = std::min({p0.y(), p1.y(), p2.y()}), yhi = std::max({p0.y(), p1.y(), p2.y()});
    const double xlo = std::min({p0.x(), p1.x(), p2.x()}), xhi = std::max({p0.x(), p1.x(), p2.x()});
    rowLo[t] = rowHi[t] = -1;
    if (!(yhi >= 0.0 && ylo < height_ && xhi >= 0.0 && xlo < width_)) continue;  // off screen (or NaN)
    const int r0 = std::max(0, static_cast<int>(std::ceil(ylo - 0.5)));
    const int r1 = std::min(height_ - 1, static_cast<int>(std::floor(yhi - 0.5)));
    if (r0 > r1) continue;
    rowLo[t] = r0;
    rowHi[t] = r1;
    for (int b = r0 / kBandRows; b <= r1 / kBandRows; ++b) ++count[b + 1];
  }
  for (int b = 0; b < bands; ++b) count[b + 1] += count[b];
  std::vector<int> binned(count[bands]);
  {
    std::vector<int> fill(count.begin(), count.end() - 1);
    for (std::size_t t = 0; t < tris_.size(); ++t)
      if (rowLo[t] >= 0)
        for (int b = rowLo[t] / kBandRows; b <= rowHi[t] / kBandRows; ++b) binned[fill[b]++] = static_cast<int>(t);
  }

  depth_.assign(static_cast<std::size_t>(width_) * height_, kEmpty);
  prim_.assign(static_cast<std::size_t>(width_) * height_, -1);
  parallelFor(bands, 1, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t band = b0; band < b1; ++band) {
      const int y0 = static_cast<int>(band) * kBandRows, y1 = std::min(height_, y0 + kBandRows) - 1;
      for (int it = count[band]; it < count[band + 1]; ++it) {
        const int t = binned[it];
        const Vec3 &p0 = verts_[tris_[t][0]], &p1 = verts_[tris_[t][1]], &p2 = verts_[tris_[t][2]];
        Plane zp, up, vp;
        const Vec2 &t0 = uv_[tris_[t][0]], &t1 = uv_[tris_[t][1]], &t2 = uv_[tris_[t][2]];
        const Trim* trim = triTrim_[t] ? partTrim_[triPart_[t]] : nullptr;
        bool ok;
        if (persp) {
          ok = planeThrough(p0, p1, p2, 1.0 / p0.z(), 1.0 / p1.z(), 1.0 / p2.z(), zp);
          if (ok && trim) {
            planeThrough(p0, p1, p2, t0.x() / p0.z(), t1.x() / p1.z(), t2.x() / p2.z(), up);
            planeThrough(p0, p1, p2, t0.y() / p0.z(), t1.y() / p1.z(), t2.y() / p2.z(), vp);
          }
        } else {
          ok = planeThrough(p0, p1, p2, p0.z(), p1.z(), p2.z(), zp);
          if (ok && trim) {
            planeThrough(p0, p1, p2, t0.x(), t1.x(), t2.x(), up);
            planeThrough(p0, p1, p2, t0.y(), t1.y(), t2.y(), vp);
          }
        }
        if (!ok) continue;  // degenerate on screen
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
}

Vec3 DepthBuffer::barycentric(int prim, double bx, double by) const {
  const Vec3 &p0 = verts_[tris_[prim][0]], &p1 = verts_[tris_[prim][1]], &p2 = verts_[tris_[prim][2]];
  const double x1 = p1.x() - p0.x(), y1 = p1.y() - p0.y(), x2 = p2.x() - p0.x(), y2 = p2.y() - p0.y();
  const double det = x1 * y2 - x2 * y1;
  if (!(std::abs(det) > 1e-300)) return {1.0, 0.0, 0.0};
  const double dx = bx - p0.x(), dy = by - p0.y();
  const double b1 = (dx * y2 - x2 * dy) / det, b2 = (x1 * dy - dx * y1) / det;
  return {1.0 - b1 - b2, b1, b2};
}

double DepthBuffer::planeDepth(int prim, double bx, double by) const {
  const Vec3 b = barycentric(prim, bx, by);
  const Vec3 &p0 = verts_[tris_[prim][0]], &p1 = verts_[tris_[prim][1]], &p2 = verts_[tris_[prim][2]];
  if (camera_.projection() == Projection::Orthographic) return b[0] * p0.z() + b[1] * p1.z() + b[2] * p2.z();
  const double iz = b[0] / p0.z() + b[1] / p1.z() + b[2] / p2.z();
  return iz > 0.0 ? 1.0 / iz : HUGE_VAL;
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
