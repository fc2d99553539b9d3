#include "strokes/generate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <tuple>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "strokes/edges.hpp"
#include "strokes/mesh_tracer.hpp"
#include "strokes/seeding.hpp"
#include "strokes/separation.hpp"
#include "strokes/shading.hpp"
#include "strokes/silhouette_mesh.hpp"
#include "strokes/silhouette_surface.hpp"
#include "strokes/surface_tracer.hpp"

namespace silimp {
namespace {

// Polylines stay within these fractions of the scene's diagonal of the true
// curves: 0.5 px in a 1024 px picture of the whole scene for the many short
// seeded strokes, 0.1 px for silhouettes, boundaries and creases.
constexpr double kStrokeChordTolerance = 5e-4;
constexpr double kLineChordTolerance = 1e-4;
// Texels per side of the shading seed grids (at most; fewer when the face's
// importance map is coarser).
constexpr int kShadingGrid = 48;

// Seed streams, one per stroke family.
enum Purpose : std::uint64_t { kIsoclineSeeds = 1, kShadingSeeds = 2, kCurvatureSeeds = 3, kIsoparametricSeeds = 4 };

struct Built {
  StrokeKind kind;
  int object, face;
  std::vector<StrokeVertex> points;
};

// One family of seeded strokes: where its seeds go and how each is traced.
struct Family {
  StrokeKind kind = StrokeKind::Isocline;
  std::vector<Seed> seeds;
  bool importanceStroke = true;  // threshold stop and length by importance apply
  // Field per seed (index in `seeds`).
  std::function<FieldKind(int)> surfaceField;
  std::function<std::optional<MeshField>(int)> meshField;
  std::function<Vec3(const Seed&)> direction;  // d for f = N.d
};

class Generator {
 public:
  Generator(const Scene& scene, const SceneImportance& imp, const ViewSpec& view)
      : scene_(scene), imp_(imp), view_(view), style_(scene.style) {
    diag_ = scene.bounds().diagonal();
  }

  std::vector<Stroke> run() {
    std::vector<Stroke> out;
    if (scene_.objects.empty()) return out;
    if (!(diag_ > 0.0) || !std::isfinite(diag_))
      throw InputError("scene: the geometry has no extent (its bounding box is empty, flat to a point or not finite)");
    tol_ = kStrokeChordTolerance * diag_;
    lineTol_ = kLineChordTolerance * diag_;
    length_ = style_.lengthAbsolute ? style_.strokeLength : style_.strokeLength * diag_;
    const bool seeded = style_.isoclines > 0 || style_.orthoclines > 0 || style_.curvatureLines > 0 ||
                        style_.isoparametric > 0;
    if (seeded && !(length_ > 0.0 && std::isfinite(length_)))
      throw InputError("style: strokeLength must be a positive number");
    prepareMeshes();

    std::vector<Built> built;
    lines(built);
    seededFamilies(built);

    std::stable_sort(built.begin(), built.end(), [](const Built& a, const Built& b) {
      return std::tuple(int(a.kind), a.object, a.face) < std::tuple(int(b.kind), b.object, b.face);
    });
    for (Built& b : built) {
      if (b.points.size() < 2) continue;
      for (StrokeVertex& v : b.points) v.tone = shadingTone(v.n, scene_.lights);
      out.push_back(Stroke{b.kind, b.object, b.face, std::move(b.points)});
    }
    return out;
  }

 private:
  // --- per-object data -----------------------------------------------------
  const ObjectImportance* objectImportance(int o) const {
    if (!scene_.objects[o].importance || o >= static_cast<int>(imp_.objects.size())) return nullptr;
    return &imp_.objects[o];
  }
  const FaceImportance* faceImportance(int o, int f) const {
    const ObjectImportance* oi = objectImportance(o);
    if (!oi || f >= static_cast<int>(oi->faces.size()) || oi->faces[f].width <= 0) return nullptr;
    return &oi->faces[f];
  }
  std::span<const float> vertexImportance(int o) const {
    const ObjectImportance* oi = objectImportance(o);
    if (!oi || !oi->mesh) return {};
    return oi->mesh->vertexNormalized;
  }

  void prepareMeshes() {
    meshes_.resize(scene_.objects.size());
    for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
      const SceneObject& obj = scene_.objects[o];
      if (!obj.mesh) continue;
      const ObjectImportance* oi = objectImportance(o);
      std::shared_ptr<const MeshTopology> topo = oi && oi->mesh ? oi->mesh->topology : nullptr;
      meshes_[o] = prepareMesh(*obj.mesh, topo, style_.curvatureLines > 0 && obj.importance);
    }
  }

  // --- silhouettes, boundaries, creases -----------------------------------
  void lines(std::vector<Built>& built) const {
    struct FaceRef {
      int object, face;
    };
    std::vector<FaceRef> faces;
    for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o)
      for (int f = 0; f < static_cast<int>(scene_.objects[o].faces.size()); ++f) faces.push_back({o, f});
    const int nObj = static_cast<int>(scene_.objects.size());
    // Jobs: one per face (silhouettes), then one per object (edges, meshes).
    std::vector<std::vector<Built>> parts(faces.size() + nObj);
    parallelFor(parts.size(), 1, [&](std::size_t a, std::size_t b) {
      for (std::size_t j = a; j < b; ++j) {
        if (j < faces.size()) {
          if (style_.silhouettes) silhouettesOf(faces[j].object, faces[j].face, parts[j]);
        } else {
          objectLines(static_cast<int>(j - faces.size()), parts[j]);
        }
      }
    });
    for (auto& p : parts)
      for (Built& b : p) built.push_back(std::move(b));
  }

  void fillImportance(int o, int f, std::vector<StrokeVertex>& pts) const {
    if (const FaceImportance* fi = faceImportance(o, f))
      for (StrokeVertex& v : pts) v.importance = fi->sample(v.uv.x(), v.uv.y());
  }

  void silhouettesOf(int o, int f, std::vector<Built>& out) const {
    SilhouetteOptions so;
    so.chordTol = lineTol_;
    for (auto& line : surfaceSilhouettes(scene_.objects[o].faces[f], view_, so)) {
      fillImportance(o, f, line);
      out.push_back({StrokeKind::Silhouette, o, f, std::move(line)});
    }
  }

  void objectLines(int o, std::vector<Built>& out) const {
    const SceneObject& obj = scene_.objects[o];
    if (!obj.faces.empty() && (style_.boundaries || style_.creases)) {
      EdgeOptions eo;
      eo.boundaries = style_.boundaries;
      eo.creases = style_.creases;
      eo.creaseAngleDegrees = style_.creaseAngleDegrees;
      eo.chordTol = lineTol_;
      for (FaceEdgeLine& l : surfaceEdgeLines(obj.faces, eo)) {
        fillImportance(o, l.face, l.points);
        out.push_back({l.kind, o, l.face, std::move(l.points)});
      }
    }
    if (!meshes_[o]) return;
    const MeshData& m = *meshes_[o];
    const auto imp = vertexImportance(o);
    if (style_.silhouettes)
      for (auto& l : meshSmoothSilhouettes(m, view_, imp)) out.push_back({StrokeKind::Silhouette, o, -1, std::move(l)});
    if (style_.boundaries)
      for (auto& l : meshBoundaries(m, imp)) out.push_back({StrokeKind::Boundary, o, -1, std::move(l)});
    if (style_.creases)
      for (auto& l : meshCreases(m, style_.creaseAngleDegrees, imp))
        out.push_back({StrokeKind::Crease, o, -1, std::move(l)});
  }

  // --- seeded strokes --------------------------------------------------------
  // Importance seed targets: every face map and mesh of objects with importance.
  std::vector<SeedTarget> importanceTargets(bool meshesToo) const {
    std::vector<SeedTarget> ts;
    const float thr = static_cast<float>(std::max(0.0, style_.threshold));
    for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
      const ObjectImportance* oi = objectImportance(o);
      if (!oi) continue;
      const SceneObject& obj = scene_.objects[o];
      for (int f = 0; f < static_cast<int>(obj.faces.size()); ++f) {
        const FaceImportance* fi = faceImportance(o, f);
        if (!fi) continue;
        SeedTarget t;
        t.object = o;
        t.face = f;
        t.surface = &obj.faces[f];
        t.width = fi->width;
        t.height = fi->height;
        t.domain = fi->domain;
        t.weight = fi->seedWeight;
        t.density = fi->normalized;
        t.threshold = thr;
        ts.push_back(t);
      }
      if (meshesToo && obj.mesh && oi->mesh) {
        SeedTarget t;
        t.object = o;
        t.mesh = obj.mesh.get();
        t.weight = oi->mesh->seedWeight;
        t.density = oi->mesh->triangleNormalized;
        t.threshold = thr;
        ts.push_back(t);
      }
    }
    return ts;
  }

  // Shading seed targets: tone x area grids (the grids are kept in `store`).
  std::vector<SeedTarget> shadingTargets(std::vector<ShadingGrid>& grids,
                                         std::vector<std::vector<float>>& meshWeights) const {
    struct Ref {
      int object, face;
    };
    std::vector<Ref> refs;
    for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
      if (!scene_.objects[o].importance) continue;
      for (int f = 0; f < static_cast<int>(scene_.objects[o].faces.size()); ++f) refs.push_back({o, f});
    }
    grids.resize(refs.size());
    parallelFor(refs.size(), 1, [&](std::size_t a, std::size_t b) {
      for (std::size_t i = a; i < b; ++i) {
        const FaceImportance* fi = faceImportance(refs[i].object, refs[i].face);
        const int w = fi ? std::clamp(fi->width, 8, kShadingGrid) : kShadingGrid / 2;
        const int h = fi ? std::clamp(fi->height, 8, kShadingGrid) : kShadingGrid / 2;
        grids[i] = shadingGrid(scene_.objects[refs[i].object].faces[refs[i].face], scene_.lights,
                               style_.inverseShading, w, h);
      }
    });
    std::vector<SeedTarget> ts;
    for (std::size_t i = 0; i < refs.size(); ++i) {
      SeedTarget t;
      t.object = refs[i].object;
      t.face = refs[i].face;
      t.surface = &scene_.objects[t.object].faces[t.face];
      t.width = grids[i].width;
      t.height = grids[i].height;
      t.domain = grids[i].domain;
      t.weight = grids[i].weight;
      t.density = grids[i].density;
      ts.push_back(t);
    }
    meshWeights.resize(2 * scene_.objects.size());
    for (int o = 0; o < static_cast<int>(scene_.objects.size()); ++o) {
      if (!scene_.objects[o].importance || !meshes_[o]) continue;
      const MeshData& m = *meshes_[o];
      auto& w = meshWeights[2 * o];
      auto& dens = meshWeights[2 * o + 1];
      w.resize(m.mesh->triangleCount());
      dens.resize(w.size());
      for (int tri = 0; tri < m.mesh->triangleCount(); ++tri) {
        const float tone = shadingTone(m.faces.normals[tri], scene_.lights);
        dens[tri] = style_.inverseShading ? 1.0f - tone : tone;
        w[tri] = static_cast<float>(dens[tri] * m.faces.areas[tri]);
      }
      SeedTarget t;
      t.object = o;
      t.mesh = m.mesh;
      t.weight = w;
      t.density = dens;
      ts.push_back(t);
    }
    return ts;
  }

  Vec3 viewInclinationDirection(const Seed& s) const {
    // Perspective: the direction to the eye at the seed, kept along the stroke.
    return view_.projection == Projection::Orthographic ? view_.direction : Vec3(-view_.toViewer(s.p));
  }

  Family seeded(StrokeKind kind, std::span<const SeedTarget> targets, int count, Purpose purpose) const {
    Family f;
    f.kind = kind;
    f.seeds = placeSeeds(targets, count, style_.placement, style_.seed, purpose);
    f.direction = [](const Seed&) { return Vec3::UnitZ(); };  // unused by curvature and iso-parametric lines
    return f;
  }

  void seededFamilies(std::vector<Built>& built) const {
    std::vector<Family> families;
    if (style_.isoclines > 0) {
      Family f = seeded(StrokeKind::Isocline, importanceTargets(true), style_.isoclines, kIsoclineSeeds);
      f.surfaceField = [](int) { return FieldKind::Isocline; };
      f.meshField = [](int) { return std::optional(MeshField::Isocline); };
      f.direction = [this](const Seed& s) { return viewInclinationDirection(s); };
      families.push_back(std::move(f));
    }
    std::vector<ShadingGrid> grids;
    std::vector<std::vector<float>> meshWeights;
    if (const Light* light = mainLight(scene_.lights); style_.orthoclines > 0 && light) {
      const bool iso = style_.shadingIsoclines;
      Family f = seeded(iso ? StrokeKind::Isocline : StrokeKind::Orthocline, shadingTargets(grids, meshWeights),
                        style_.orthoclines, kShadingSeeds);
      f.importanceStroke = false;
      f.surfaceField = [iso](int) { return iso ? FieldKind::Isocline : FieldKind::Orthocline; };
      f.meshField = [iso](int) { return std::optional(iso ? MeshField::Isocline : MeshField::Orthocline); };
      f.direction = [L = Vec3(light->direction.normalized())](const Seed&) { return L; };
      families.push_back(std::move(f));
    }
    if (style_.curvatureLines > 0) {
      // The two families alternate by seed number.
      Family f = seeded(StrokeKind::Curvature, importanceTargets(true), style_.curvatureLines, kCurvatureSeeds);
      f.surfaceField = [](int i) { return i % 2 ? FieldKind::Curvature2 : FieldKind::Curvature1; };
      f.meshField = [](int i) { return std::optional(i % 2 ? MeshField::Curvature2 : MeshField::Curvature1); };
      families.push_back(std::move(f));
    }
    if (style_.isoparametric > 0) {
      // u- and v-lines alternate by seed number; meshes have no parameters.
      Family f = seeded(StrokeKind::Isoparametric, importanceTargets(false), style_.isoparametric, kIsoparametricSeeds);
      f.surfaceField = [](int i) { return i % 2 ? FieldKind::IsoV : FieldKind::IsoU; };
      f.meshField = [](int) { return std::optional<MeshField>(); };
      families.push_back(std::move(f));
    }
    for (const Family& f : families) {
      std::vector<TracedStroke> traced(f.seeds.size());
      parallelFor(f.seeds.size(), 16, [&](std::size_t a, std::size_t b) {
        for (std::size_t i = a; i < b; ++i) traced[i] = trace(f, static_cast<int>(i));
      });
      if (style_.separation > 0.0) separateStrokes(traced, style_.separation * diag_);
      for (std::size_t i = 0; i < traced.size(); ++i)
        built.push_back({f.kind, f.seeds[i].object, f.seeds[i].face, std::move(traced[i].points)});
    }
  }

  TracedStroke trace(const Family& f, int i) const {
    const Seed& s = f.seeds[i];
    const Vec3 d = f.direction(s);
    const bool imp = f.importanceStroke;
    if (s.triangle >= 0) {
      const std::optional<MeshField> field = f.meshField(i);
      if (!field || !meshes_[s.object]) return {};
      MeshTraceOptions mo;
      mo.vertexImportance = vertexImportance(s.object);
      mo.length = length_;
      if (imp && style_.threshold > 0.0) mo.threshold = style_.threshold;
      const float seedImportance = meshVertex(*meshes_[s.object], s.triangle,
                                              Vec3(1.0 - s.uv.x() - s.uv.y(), s.uv.x(), s.uv.y()), mo.vertexImportance)
                                       .importance;
      // Seeds go by triangle values; the stroke's vertices carry the
      // interpolated vertex values, which the threshold also applies to.
      if (mo.threshold > 0.0 && seedImportance < mo.threshold) return {};
      if (imp && style_.lengthByImportance) {
        mo.length *= seedImportance;
        if (!(mo.length > 0.0)) return {};
      }
      return traceOnMesh(*meshes_[s.object], s.triangle, s.uv, *field, d, mo);
    }
    const FaceImportance* fi = faceImportance(s.object, s.face);
    TraceOptions to;
    to.length = length_;
    to.chordTol = tol_;
    to.importance = fi;
    if (imp && style_.threshold > 0.0) to.threshold = style_.threshold;
    const float seedImportance = fi ? fi->sample(s.uv.x(), s.uv.y()) : 0.0f;
    // Seeds go by texel values; the threshold applies to the interpolated
    // importance along the stroke, the seed included.
    if (to.threshold > 0.0 && seedImportance < to.threshold) return {};
    if (imp && style_.lengthByImportance && fi) {
      to.length *= seedImportance;
      if (!(to.length > 0.0)) return {};
    }
    DirectionField field;
    field.kind = f.surfaceField(i);
    field.d = d;
    field.scale = diag_;
    return traceOnSurface(scene_.objects[s.object].faces[s.face], s.uv, field, to);
  }

  const Scene& scene_;
  const SceneImportance& imp_;
  const ViewSpec& view_;
  const Style& style_;
  double diag_ = 0.0, tol_ = 0.0, lineTol_ = 0.0, length_ = 0.0;
  std::vector<std::optional<MeshData>> meshes_;
};

}  // namespace

std::vector<Stroke> generateStrokes(const Scene& scene, const SceneImportance& importance, const ViewSpec& view) {
  return Generator(scene, importance, view).run();
}

}  // namespace silimp
