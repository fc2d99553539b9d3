#include "strokes/shading.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {

float shadingTone(const Vec3& n, std::span<const Light> lights) {
  double lit = 0.0;
  for (const Light& l : lights) lit += l.intensity * std::max(0.0, n.dot(l.direction.normalized()));
  return static_cast<float>(1.0 - std::clamp(lit, 0.0, 1.0));
}

const Light* mainLight(std::span<const Light> lights) {
  const Light* best = nullptr;
  for (const Light& l : lights)
    if (!best || l.intensity > best->intensity) best = &l;
  return best;
}

ShadingGrid shadingGrid(const Face& face, std::span<const Light> lights, bool inverse, int width, int height) {
  ShadingGrid g;
  g.width = std::max(1, width);
  g.height = std::max(1, height);
  g.domain = face.surface->domain();
  const double du = g.domain.width() / g.width, dv = g.domain.height() / g.height;
  std::vector<double> us(g.width), vs(g.height);
  for (int c = 0; c < g.width; ++c) us[c] = g.domain.u0 + (c + 0.5) * du;
  for (int r = 0; r < g.height; ++r) vs[r] = g.domain.v0 + (r + 0.5) * dv;
  std::vector<SurfaceDerivs> d(us.size() * vs.size());
  face.surface->derivsGrid(us, vs, d, 1);
  g.weight.assign(d.size(), 0.0f);
  g.density.assign(d.size(), 0.0f);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const std::size_t k = std::size_t(r) * g.width + c;
      if (!face.inside(us[c], vs[r])) continue;
      const Vec3 n = d[k].su.cross(d[k].sv);
      const double area = n.norm();
      if (!(area > 0.0) || !std::isfinite(area)) continue;
      const float tone = shadingTone(face.outward(n / area), lights);
      const float dens = inverse ? 1.0f - tone : tone;
      g.density[k] = dens;
      g.weight[k] = static_cast<float>(dens * area * du * dv);
    }
  return g;
}

}  // namespace silimp
