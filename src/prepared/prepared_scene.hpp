// A scene made ready for drawing, once: a flat list of parts (each smooth
// face, each triangle mesh) with everything later stages derive from them
// without a view — importance (paper §2), patch bounds, framing triangles,
// mesh adjacency and normals, which faces meet along which edges. Built
// once, then read-only (safe to share across threads and views).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "importance/scene_importance.hpp"
#include "mesh/flat_regions.hpp"
#include "mesh/mesh_data.hpp"
#include "mesh/mesh_reach.hpp"
#include "nurbs/face_adjacency.hpp"
#include "nurbs/segment_grid.hpp"
#include "nurbs/tessellate.hpp"
#include "prepared/part.hpp"
#include "scene/scene.hpp"

namespace silimp {

struct PrepareOptions {
  ImportanceOptions importance;
};

// A smooth face with what every stage derives from it once.
struct SurfacePart {
  PartId id;
  int object = 0, faceIndex = 0;  // Scene::objects[object].faces[faceIndex]
  const Face* face = nullptr;     // surface, trim, orientation
  bool transparent = false;       // drawn, but hides nothing
  const FaceImportance* importance = nullptr;  // null: its object takes no importance
  std::vector<PatchBounds> patches;            // boxes and normal cones (silhouette search)
  // Coarse triangles on the surface (a 256th of the scene's diagonal): for
  // framing a camera and sizing each view's fine tessellation.
  std::shared_ptr<const FaceTessellation> framing;
  // Its outward normal when it is planar (flatNormal of the framing
  // triangles): N is constant there, so it is hatched, not traced.
  std::optional<Vec3> flat;
  // The pieces of its edges that have a face across, as (index into its
  // object's edges, piece), filed within seamReach(): where a stroke that
  // leaves the face goes on. Filed only when the style traces strokes
  // (isoclines, orthoclines, lines of curvature).
  SegmentGrid seams;
};

// A triangle mesh with its adjacency, normals and (when the style draws
// lines of curvature) curvature.
struct MeshPart {
  PartId id;
  int object = 0;
  bool transparent = false;
  MeshData data;                               // data.mesh: the object's mesh
  const MeshImportance* importance = nullptr;  // null: its object takes no importance
  MeshReach reach;                             // how far its own facets may cover its silhouettes
  std::vector<FlatRegion> flat;                // where N is constant: hatched, not traced
};

class PreparedScene {
 public:
  // Computes the importance with options.importance.
  explicit PreparedScene(Scene scene, const PrepareOptions& options = {});
  // With importance computed elsewhere (one ObjectImportance per object).
  PreparedScene(Scene scene, SceneImportance importance);
  // Parts point into the scene and the importance: moves keep them valid, copies would not.
  PreparedScene(const PreparedScene&) = delete;
  PreparedScene& operator=(const PreparedScene&) = delete;
  PreparedScene(PreparedScene&&) = default;
  PreparedScene& operator=(PreparedScene&&) = default;

  const Scene& scene() const { return scene_; }
  const SceneImportance& importance() const { return importance_; }
  // The scene's extent, and the chord tolerance of its silhouettes,
  // boundaries and creases (a 10^4th of the diagonal).
  double diagonal() const { return diagonal_; }
  double lineTolerance() const { return lineTolerance_; }

  int partCount() const { return static_cast<int>(kinds_.size()); }
  PartKind kind(PartId id) const { return kinds_[id.index]; }
  // The surface parts and the mesh parts, each in PartId order.
  std::span<const SurfacePart> surfaces() const { return surfaces_; }
  std::span<const MeshPart> meshes() const { return meshes_; }
  // The part of a given kind (the kind must match).
  const SurfacePart& surface(PartId id) const { return surfaces_[slots_[id.index]]; }
  const MeshPart& mesh(PartId id) const { return meshes_[slots_[id.index]]; }
  int objectOf(PartId id) const;
  bool transparent(PartId id) const;
  // The part of face `face` of object `object`, and an object's mesh part.
  PartId surfacePart(int object, int face) const { return PartId{firstPart_[object] + face}; }
  std::optional<PartId> meshPart(int object) const;

  // The edges of an object's faces and what lies across each piece of them
  // (FaceEdge::face numbers the object's faces).
  std::span<const FaceEdge> edges(int object) const { return edges_[object]; }
  // How far from its edge's polyline a point that a stroke tracer found on
  // a face's boundary may lie: the edges' sampling (chord) tolerance, and
  // the trims' of their curves.
  double seamReach() const { return seamReach_; }

 private:
  void build();
  void fileSeams();

  Scene scene_;
  SceneImportance importance_;
  double diagonal_ = 0.0, lineTolerance_ = 0.0, seamReach_ = 0.0;
  std::vector<PartKind> kinds_;
  std::vector<int> slots_;      // per part: index into surfaces_ or meshes_
  std::vector<int> firstPart_;  // per object: its first part
  std::vector<SurfacePart> surfaces_;
  std::vector<MeshPart> meshes_;
  std::vector<std::vector<FaceEdge>> edges_;  // per object
};

}  // namespace silimp
