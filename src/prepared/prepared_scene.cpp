#include "prepared/prepared_scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace silimp {
namespace {

// Framing triangles: chords within a 256th of the scene's diagonal, at most
// 64 cells a side (the vertices lie on the surface, so a frame fitted to
// them is right up to that error).
constexpr double kFramingFraction = 1.0 / 256.0;
constexpr int kFramingCells = 64;
// Silhouettes, boundaries and creases stay within this fraction of the
// scene's diagonal of the true curves (0.1 px in a 1024 px picture).
constexpr double kLineFraction = 1e-4;

}  // namespace

PreparedScene::PreparedScene(Scene scene, const PrepareOptions& options) : scene_(std::move(scene)) {
  importance_ = computeImportance(scene_, options.importance);
  build();
}

PreparedScene::PreparedScene(Scene scene, SceneImportance importance)
    : scene_(std::move(scene)), importance_(std::move(importance)) {
  build();
}

int PreparedScene::objectOf(PartId id) const {
  return kind(id) == PartKind::Surface ? surface(id).object : mesh(id).object;
}

bool PreparedScene::transparent(PartId id) const { return scene_.objects[objectOf(id)].transparent; }

std::optional<PartId> PreparedScene::meshPart(int object) const {
  const int last = object + 1 < static_cast<int>(firstPart_.size()) ? firstPart_[object + 1] : partCount();
  if (last > firstPart_[object] && kinds_[last - 1] == PartKind::Mesh) return PartId{last - 1};
  return std::nullopt;
}

void PreparedScene::build() {
  diagonal_ = scene_.bounds().diagonal();
  lineTolerance_ = kLineFraction * diagonal_;
  const int nObj = static_cast<int>(scene_.objects.size());
  importance_.objects.resize(scene_.objects.size());

  // The parts, in order; what each needs is filled in below.
  for (int o = 0; o < nObj; ++o) {
    const SceneObject& obj = scene_.objects[o];
    firstPart_.push_back(partCount());
    const ObjectImportance* oi = obj.importance ? &importance_.objects[o] : nullptr;
    for (int f = 0; f < static_cast<int>(obj.faces.size()); ++f) {
      const Face& face = obj.faces[f];
      if (!face.surface) throw InputError("object \"" + obj.name + "\" face " + std::to_string(f) + ": no surface");
      SurfacePart p;
      p.id = PartId{partCount()};
      p.object = o;
      p.faceIndex = f;
      p.face = &face;
      p.transparent = obj.transparent;
      if (oi && f < static_cast<int>(oi->faces.size()) && oi->faces[f].width > 0) p.importance = &oi->faces[f];
      kinds_.push_back(PartKind::Surface);
      slots_.push_back(static_cast<int>(surfaces_.size()));
      surfaces_.push_back(std::move(p));
    }
    if (obj.mesh && obj.mesh->triangleCount() > 0) {
      kinds_.push_back(PartKind::Mesh);
      slots_.push_back(static_cast<int>(meshes_.size()));
      meshes_.push_back(MeshPart{PartId{partCount() - 1}, o, obj.transparent, MeshData{},
                                 oi && oi->mesh ? &*oi->mesh : nullptr, MeshReach(*obj.mesh)});
    }
  }

  // A scene without extent has no tolerances to work to (the stages that
  // need them say so).
  const bool sized = diagonal_ > 0.0 && std::isfinite(diagonal_);
  parallelFor(surfaces_.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      SurfacePart& p = surfaces_[i];
      p.patches = p.face->surface->patches();
      if (!sized) continue;
      TessellationOptions opt;
      opt.tolerance = kFramingFraction * diagonal_;
      opt.maxCellsPerSide = kFramingCells;
      try {
        p.framing = std::make_shared<const FaceTessellation>(tessellateFace(*p.face, opt));
        p.flat = flatNormal(*p.framing);
      } catch (const InputError& err) {
        throw InputError("object '" + scene_.objects[p.object].name + "' face " + std::to_string(p.faceIndex) + ": " +
                         err.what());
      }
    }
  });
  const bool curvatureLines = scene_.style.curvatureLines > 0;
  parallelFor(meshes_.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      MeshPart& m = meshes_[i];
      const SceneObject& obj = scene_.objects[m.object];
      m.data = prepareMesh(
          *obj.mesh, m.importance ? m.importance->topology : nullptr, m.importance ? m.importance->faces : nullptr,
          (curvatureLines && obj.importance) || scene_.style.suggestive, importance_.options.normalSmoothing);
      m.flat = flatRegions(m.data);
    }
  });
  edges_.resize(scene_.objects.size());
  if (!sized) return;
  parallelFor(scene_.objects.size(), 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t o = b; o < e; ++o)
      if (!scene_.objects[o].faces.empty()) edges_[o] = faceEdges(scene_.objects[o].faces, lineTolerance_);
  });
  // Only traced strokes cross smooth joins (iso-parametric lines stay on their face).
  const Style& style = scene_.style;
  if (style.isoclines != 0 || style.orthoclines != 0 || style.curvatureLines > 0) fileSeams();
}

void PreparedScene::fileSeams() {
  double trimTol = 0.0;
  for (const SurfacePart& p : surfaces_)
    if (p.face->trim) trimTol = std::max(trimTol, p.face->trim->tolerance());
  seamReach_ = 4.0 * lineTolerance_ + trimTol;
  // Each face's edges, per object (faceEdges lists them in no promised order).
  std::vector<std::vector<std::vector<int>>> edgesOfFace(scene_.objects.size());
  for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
    edgesOfFace[o].resize(scene_.objects[o].faces.size());
    for (int e = 0; e < static_cast<int>(edges_[o].size()); ++e) edgesOfFace[o][edges_[o][e].face].push_back(e);
  }
  parallelFor(surfaces_.size(), 1, [&](std::size_t b, std::size_t end) {
    for (std::size_t i = b; i < end; ++i) {
      SurfacePart& p = surfaces_[i];
      const std::vector<FaceEdge>& edges = edges_[p.object];
      const std::vector<int>& own = edgesOfFace[p.object][p.faceIndex];
      // A trim of millions of points costs a lookup per query, not a walk.
      std::vector<std::span<const Vec3>> lines;
      for (int e : own) lines.emplace_back(edges[e].p);
      p.seams = SegmentGrid(SegmentGrid::cellFor(lines, seamReach_), seamReach_);
      for (int e : own) {
        if (edges[e].kind == FaceEdgeKind::Kink) continue;
        for (std::size_t k = 0; k + 1 < edges[e].p.size(); ++k)
          if (edges[e].across[k]) p.seams.add(e, static_cast<int>(k), edges[e].p[k], edges[e].p[k + 1]);
      }
      p.seams.index();
    }
  });
}

}  // namespace silimp
