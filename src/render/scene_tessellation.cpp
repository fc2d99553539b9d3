#include "render/scene_tessellation.hpp"

#include <stdexcept>
#include <string>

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

SceneTessellation tessellateScene(const PreparedScene& scene, const std::vector<double>& tolerances, bool opaque,
                                  int maxCellsPerSide) {
  if (static_cast<int>(tolerances.size()) != scene.partCount())
    throw std::invalid_argument("tessellateScene: one tolerance per part");
  SceneTessellation st;
  st.parts.resize(tolerances.size());
  for (const MeshPart& m : scene.meshes()) {
    TessellatedPart& p = st.parts[m.id.index];
    p.part = m.id;
    p.kind = PartKind::Mesh;
    p.transparent = m.transparent && !opaque;
    p.mesh = m.data.mesh;
  }
  const auto surfaces = scene.surfaces();
  parallelFor(surfaces.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const SurfacePart& s = surfaces[i];
      TessellatedPart& p = st.parts[s.id.index];
      p.part = s.id;
      p.kind = PartKind::Surface;
      p.transparent = s.transparent && !opaque;
      p.trim = s.face->trim;
      p.reversed = s.face->reversed;
      p.tolerance = tolerances[s.id.index];
      TessellationOptions opt;
      opt.tolerance = p.tolerance;
      opt.maxCellsPerSide = maxCellsPerSide;
      try {
        p.surface = std::make_shared<const FaceTessellation>(tessellateFace(*s.face, opt));
      } catch (const InputError& err) {
        throw InputError("object '" + scene.scene().objects[s.object].name + "' face " + std::to_string(s.faceIndex) +
                         ": " + err.what());
      }
    }
  });
  return st;
}

}  // namespace silimp
