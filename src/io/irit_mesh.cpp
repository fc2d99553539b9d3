#include "io/irit_mesh.hpp"

#include "io/mesh_welding.hpp"

namespace silimp {

TriMesh polygonsToMesh(RawPolygons polygons, std::vector<std::string>& warnings) {
  weldAndCompact(polygons, true, &warnings);
  TriMesh mesh;
  mesh.positions = std::move(polygons.positions);
  const std::vector<Vec3>& p = mesh.positions;
  std::size_t at = 0, concave = 0;
  bool anyPolygon = false;
  for (int size : polygons.faceSizes) {
    const int* c = polygons.faceIndices.data() + at;
    Vec3 normal = Vec3::Zero();  // Newell's
    for (int k = 0; k < size; ++k) normal += p[c[k]].cross(p[c[(k + 1) % size]]);
    bool convex = true;
    for (int k = 0; k < size; ++k) {
      const Vec3 &a = p[c[k]], &b = p[c[(k + 1) % size]], &d = p[c[(k + 2) % size]];
      convex = convex && (b - a).cross(d - b).dot(normal) >= 0.0;
    }
    concave += convex ? 0 : 1;
    for (int k = 1; k + 1 < size; ++k) mesh.triangles.emplace_back(c[0], c[k], c[k + 1]);
    anyPolygon = anyPolygon || size > 3;
    at += static_cast<std::size_t>(size);
  }
  if (anyPolygon) mesh.polygonSizes = polygons.faceSizes;
  if (concave)
    warnings.push_back(std::to_string(concave) +
                       " non-convex polygon(s) cut into triangles from their first vertex (may overlap)");
  if (!mesh.triangles.empty()) validateMesh(mesh);
  return mesh;
}

}  // namespace silimp
