// Every part of a prepared scene as triangles for one view: its faces
// tessellated (nurbs/tessellate.hpp) to that view's tolerances, its meshes
// as they are; what the depth buffer and the importance picture rasterise
// (paper §4: the Z-buffer of Fig. 12). Plumbing.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "nurbs/tessellate.hpp"
#include "prepared/prepared_scene.hpp"

namespace silimp {

// One rasterisable part: a tessellated face or a mesh.
struct TessellatedPart {
  PartId part;
  PartKind kind = PartKind::Surface;
  bool transparent = false;
  bool reversed = false;  // faces: outward is -S_u x S_v, so triangles (counter-clockwise in (u,v)) face inwards
  double tolerance = 0.0;  // faces: the chord tolerance they were made with; meshes: 0 (exact)
  std::shared_ptr<const Trim> trim;                // faces: their trim (may be null)
  std::shared_ptr<const FaceTessellation> surface;  // faces
  const TriMesh* mesh = nullptr;                    // meshes

  std::span<const Vec3> positions() const;
  std::span<const Eigen::Vector3i> triangles() const;
  // Faces: whether pixels of triangle t need a trim test.
  bool crossesTrim(int t) const { return surface && surface->crossesTrim[t]; }
  // Faces: (u,v) of vertex i; meshes: zero.
  Vec2 uv(int i) const { return surface ? surface->uv[i] : Vec2(Vec2::Zero()); }
};

struct SceneTessellation {
  std::vector<TessellatedPart> parts;  // one per part of the prepared scene, in PartId order
  int triangleCount() const;
  // The vertices of every part, one span each (for framing the camera).
  std::vector<std::span<const Vec3>> vertices() const;
};

// Tessellates every face of the scene (in parallel, over faces; the result
// does not depend on the thread count), part k with 3-D tolerance
// tolerances[k] (ignored for meshes). Transparent parts are included
// (flagged) so framing sees them; with `opaque` none is flagged.
SceneTessellation tessellateScene(const PreparedScene& scene, const std::vector<double>& tolerances,
                                  bool opaque = false, int maxCellsPerSide = 1024);

}  // namespace silimp
