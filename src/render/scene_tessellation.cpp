#include "render/scene_tessellation.hpp"

#include "core/parallel.hpp"

namespace silimp {

std::span<const Vec3> TessellatedPart::positions() const {
  if (surface) return surface->positions;
  if (mesh) return mesh->positions;
  return {};
}

std::span<const Eigen::Vector3i> TessellatedPart::triangles() const {
  if (surface) return surface->triangles;
  if (mesh) return mesh->triangles;
  return {};
}

int SceneTessellation::triangleCount() const {
  long n = 0;
  for (const TessellatedPart& p : parts) n += static_cast<long>(p.triangles().size());
  return static_cast<int>(n);
}

std::vector<Vec3> SceneTessellation::vertices() const {
  std::vector<Vec3> v;
  for (const TessellatedPart& p : parts) {
    const auto pos = p.positions();
    v.insert(v.end(), pos.begin(), pos.end());
  }
  return v;
}

SceneTessellation tessellateScene(const Scene& scene, double tolerance, int maxCellsPerSide) {
  SceneTessellation st;
  st.tolerance = tolerance;
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const SceneObject& obj = scene.objects[o];
    for (int f = 0; f < static_cast<int>(obj.faces.size()); ++f) {
      TessellatedPart p;
      p.object = o;
      p.face = f;
      p.transparent = obj.transparent;
      p.trim = obj.faces[f].trim;
      p.reversed = obj.faces[f].reversed;
      st.parts.push_back(std::move(p));
    }
    if (obj.mesh && obj.mesh->triangleCount() > 0) {
      TessellatedPart p;
      p.object = o;
      p.transparent = obj.transparent;
      p.mesh = obj.mesh;
      st.parts.push_back(std::move(p));
    }
  }
  TessellationOptions opt;
  opt.tolerance = tolerance;
  opt.maxCellsPerSide = maxCellsPerSide;
  parallelFor(st.parts.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      TessellatedPart& p = st.parts[i];
      if (p.face < 0) continue;
      p.surface = std::make_shared<const FaceTessellation>(tessellateFace(scene.objects[p.object].faces[p.face], opt));
    }
  });
  return st;
}

}  // namespace silimp
