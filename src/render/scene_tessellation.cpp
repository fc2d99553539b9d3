#include "render/scene_tessellation.hpp"

#include <stdexcept>

#include "core/error.hpp"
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

std::vector<std::span<const Vec3>> SceneTessellation::vertices() const {
  std::vector<std::span<const Vec3>> v;
  for (const TessellatedPart& p : parts) v.push_back(p.positions());
  return v;
}

std::vector<std::pair<int, int>> sceneParts(const Scene& scene) {
  std::vector<std::pair<int, int>> parts;
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const SceneObject& obj = scene.objects[o];
    for (int f = 0; f < static_cast<int>(obj.faces.size()); ++f) parts.emplace_back(o, f);
    if (obj.mesh && obj.mesh->triangleCount() > 0) parts.emplace_back(o, -1);
  }
  return parts;
}

SceneTessellation tessellateScene(const Scene& scene, const std::vector<double>& tolerances, int maxCellsPerSide) {
  const auto list = sceneParts(scene);
  if (tolerances.size() != list.size()) throw std::invalid_argument("tessellateScene: one tolerance per part");
  SceneTessellation st;
  st.parts.resize(list.size());
  parallelFor(list.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      TessellatedPart& p = st.parts[i];
      const SceneObject& obj = scene.objects[list[i].first];
      p.object = list[i].first;
      p.face = list[i].second;
      p.transparent = obj.transparent;
      if (p.face < 0) {
        p.mesh = obj.mesh;
        continue;
      }
      const Face& face = obj.faces[p.face];
      p.trim = face.trim;
      p.reversed = face.reversed;
      p.tolerance = tolerances[i];
      TessellationOptions opt;
      opt.tolerance = tolerances[i];
      opt.maxCellsPerSide = maxCellsPerSide;
      try {
        p.surface = std::make_shared<const FaceTessellation>(tessellateFace(face, opt));
      } catch (const InputError& err) {
        throw InputError("object '" + obj.name + "' face " + std::to_string(p.face) + ": " + err.what());
      }
    }
  });
  return st;
}

SceneTessellation tessellateScene(const Scene& scene, double tolerance, int maxCellsPerSide) {
  return tessellateScene(scene, std::vector<double>(sceneParts(scene).size(), tolerance), maxCellsPerSide);
}

}  // namespace silimp
