#include "silimp/geometry.hpp"

#include "api/guard.hpp"
#include "api/scene_data.hpp"
#include "importance/compare.hpp"

namespace silimp::api {
namespace {

const Face& faceOf(const Scene& scene, int object, int face) {
  const auto& objects = scene.data().scene.objects;
  if (object < 0 || object >= static_cast<int>(objects.size()) || face < 0 ||
      face >= static_cast<int>(objects[object].faces.size()))
    throw InputError(scene.path() + ": no face " + std::to_string(face) + " of object " + std::to_string(object));
  return objects[object].faces[face];
}

}  // namespace

std::array<double, 4> faceDomain(const Scene& scene, int object, int face) {
  return guarded([&] {
    const Domain d = faceOf(scene, object, face).surface->domain();
    return std::array<double, 4>{d.u0, d.u1, d.v0, d.v1};
  });
}

SurfaceSample probe(const Scene& scene, int object, int face, double u, double v) {
  return guarded([&] {
    const ParametricSurface& s = *faceOf(scene, object, face).surface;
    const auto q = withinDomain(s, u, v);
    if (!q) {
      const Domain d = s.domain();
      throw InputError(scene.path() + ": (" + std::to_string(u) + ", " + std::to_string(v) + ") outside face " +
                       std::to_string(face) + "'s domain [" + std::to_string(d.u0) + ", " + std::to_string(d.u1) +
                       "] x [" + std::to_string(d.v0) + ", " + std::to_string(d.v1) + "]");
    }
    const SurfacePoint sp = s.evaluate(q->x(), q->y());
    const Curvature c = s.curvatureAt(q->x(), q->y());
    SurfaceSample r;
    r.p = toApi(sp.d.p);
    r.su = toApi(sp.d.su);
    r.sv = toApi(sp.d.sv);
    r.suu = toApi(sp.d.suu);
    r.suv = toApi(sp.d.suv);
    r.svv = toApi(sp.d.svv);
    r.n = toApi(sp.f.n);
    r.nu = toApi(sp.f.nu);
    r.nv = toApi(sp.f.nv);
    r.k1 = c.k1;
    r.k2 = c.k2;
    r.degenerate = sp.f.degenerate;
    return r;
  });
}

std::vector<std::string> builtinSurfaces() { return builtinSurfaceNames(); }

std::vector<CompareLevel> compare(const std::string& surface, const std::vector<int>& levels, int monteCarlo,
                                  std::uint64_t seed) {
  return guarded([&] {
    const auto s = builtinSurface(surface);
    if (!s) throw InputError("compare: no builtin surface \"" + surface + "\"");
    if (levels.empty()) throw InputError("compare: no levels");
    for (int n : levels)
      if (n < 1 || n > 4096) throw InputError("compare: levels must lie in 1 to 4096");
    if (monteCarlo < 0) throw InputError("compare: the Monte Carlo count must not be negative");
    CompareOptions options;
    options.levels = levels;
    options.monteCarlo = monteCarlo;
    options.seed = seed;
    std::vector<CompareLevel> out;
    for (const silimp::CompareLevel& l : compareSurface(surface, *s, options).levels) {
      CompareLevel r;
      r.n = l.n;
      r.triangles = l.triangles;
      r.meanError = l.meanError;
      r.maxError = l.maxError;
      r.order = l.order;
      if (l.edges) {
        r.edgeMaxZ = l.edges->maxZ;
        r.edgeMeanZ = l.edges->meanZ;
      }
      out.push_back(r);
    }
    return out;
  });
}

}  // namespace silimp::api
