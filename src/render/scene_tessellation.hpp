// Every face of a scene as triangles (nurbs/tessellate.hpp), plus the
// scene's meshes: what the depth buffer and the importance picture
// rasterise (paper §4: the Z-buffer of Fig. 12). Plumbing.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "nurbs/tessellate.hpp"
#include "scene/scene.hpp"

namespace silimp {

// One rasterisable piece: a tessellated face or an object's mesh.
struct TessellatedPart {
  int object = -1;
  int face = -1;  // index into the object's faces; -1: the object's mesh
  bool transparent = false;
  bool reversed = false;  // faces: outward is -S_u x S_v, so triangles (counter-clockwise in (u,v)) face inwards
  double tolerance = 0.0;  // faces: the chord tolerance they were made with; meshes: 0 (exact)
  std::shared_ptr<const Trim> trim;                // faces: their trim (may be null)
  std::shared_ptr<const FaceTessellation> surface;  // faces
  std::shared_ptr<const TriMesh> mesh;              // meshes

  std::span<const Vec3> positions() const;
  std::span<const Eigen::Vector3i> triangles() const;
  // Faces: whether pixels of triangle t need a trim test.
  bool crossesTrim(int t) const { return surface && surface->crossesTrim[t]; }
  // Faces: (u,v) of vertex i; meshes: zero.
  Vec2 uv(int i) const { return surface ? surface->uv[i] : Vec2(Vec2::Zero()); }
};

struct SceneTessellation {
  std::vector<TessellatedPart> parts;  // object-major: faces in order, then the mesh
  int triangleCount() const;
  // The vertices of every part, one span each (for framing the camera).
  std::vector<std::span<const Vec3>> vertices() const;
};

// The parts a scene tessellates into, in SceneTessellation's order:
// (object, face), face -1 for an object's mesh.
std::vector<std::pair<int, int>> sceneParts(const Scene& scene);

// Tessellates every face of the scene (in parallel, over faces; the result
// does not depend on the thread count), part k of sceneParts() with 3-D
// tolerance tolerances[k] (ignored for meshes). Transparent objects are
// included (flagged) so framing sees them.
SceneTessellation tessellateScene(const Scene& scene, const std::vector<double>& tolerances,
                                  int maxCellsPerSide = 1024);
// The same tolerance everywhere.
SceneTessellation tessellateScene(const Scene& scene, double tolerance, int maxCellsPerSide = 1024);

}  // namespace silimp
