#include "strokes/generate.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "strokes/edges.hpp"
#include "strokes/feature_lines.hpp"
#include "strokes/hatching.hpp"
#include "strokes/line_joins.hpp"
#include "strokes/mesh_tracer.hpp"
#include "strokes/seam_crossing.hpp"
#include "strokes/separation.hpp"
#include "strokes/shading.hpp"
#include "strokes/silhouette_mesh.hpp"
#include "strokes/silhouette_surface.hpp"
#include "strokes/surface_tracer.hpp"

namespace silimp {
namespace {

// The many short seeded strokes stay within this fraction of the scene's
// diagonal of the true curves (0.5 px in a 1024 px picture of the scene).
constexpr double kStrokeChordFraction = 5e-4;
// Texels per side of the shading seed grids (at most; fewer when the face's
// importance map is coarser).
constexpr int kShadingGrid = 48;

// What a family's strokes follow: f = N.d for a direction d (the view's, or
// a fixed one: the main light's, Style::isoclineDirection), or a field that
// needs none.
enum class Towards { Nothing, View, Fixed };

// One family of seeded strokes: where its seeds go and how each is traced.
struct Family {
  StrokeKind kind = StrokeKind::Isocline;
  SeedStream stream = kIsoclineSeeds;
  std::vector<Seed> seeds;
  bool importanceStroke = true;                                     // threshold stop and length by importance apply
  FieldKind even = FieldKind::Isocline, odd = FieldKind::Isocline;  // fields of even- and odd-numbered seeds
  Towards towards = Towards::Nothing;
  Vec3 direction = Vec3::UnitZ();  // Towards::Fixed
};

bool byKindAndPart(const Stroke& a, const Stroke& b) {
  return std::pair(int(a.kind), a.part) < std::pair(int(b.kind), b.part);
}

// Strokes of at least two vertices with their tones, sorted (stably).
std::vector<Stroke> finished(std::vector<Stroke> built, std::span<const Light> lights) {
  std::stable_sort(built.begin(), built.end(), byKindAndPart);
  std::vector<Stroke> out;
  out.reserve(built.size());
  for (Stroke& s : built)
    if (s.points.size() >= 2) out.push_back(std::move(s));
  parallelFor(out.size(), 64, [&](std::size_t a, std::size_t b) {
    for (std::size_t i = a; i < b; ++i)
      for (StrokeVertex& v : out[i].points) v.tone = shadingTone(v.n, lights);
  });
  return out;
}

// A view's own strokes and the fixed ones in (kind, part) order, its own
// first among equals; the fixed ones copied or moved as the iterators say.
template <class FixedIt>
std::vector<Stroke> merged(std::vector<Stroke> own, FixedIt first, FixedIt last) {
  std::vector<Stroke> out;
  out.reserve(own.size() + static_cast<std::size_t>(std::distance(first, last)));
  std::merge(std::make_move_iterator(own.begin()), std::make_move_iterator(own.end()), first, last,
             std::back_inserter(out), byKindAndPart);
  return out;
}

class Generator {
 public:
  explicit Generator(const PreparedScene& scene) : scene_(scene), style_(scene.scene().style) {
    diag_ = scene.diagonal();
    if (scene.scene().objects.empty()) return;
    if (!(diag_ > 0.0) || !std::isfinite(diag_))
      throw InputError("scene: the geometry has no extent (its bounding box is empty, flat to a point or not finite)");
    tol_ = kStrokeChordFraction * diag_;
    length_ = seededStrokeLength(scene);
    const bool seeded =
        style_.isoclines != 0 || style_.orthoclines != 0 || style_.curvatureLines > 0 || style_.isoparametric > 0;
    if (seeded && !(length_ > 0.0 && std::isfinite(length_)))
      throw InputError("style: strokeLength must be a positive number");
  }

  FixedStrokes fixed(const ToneSeeds* tone) const {
    FixedStrokes out;
    if (scene_.scene().objects.empty()) return out;
    std::vector<Stroke> built = edgeLines();
    for (Stroke& s : ridges()) built.push_back(std::move(s));
    if (style_.isoclines != 0) {
      std::vector<SeedTarget> targets = importanceTargets(true);
      out.isoclines = seedCount(style_.isoclines, tone, false, targets);
      out.isoclineSeeds = placeSeeds(targets, out.isoclines, style_.placement, style_.seed, kIsoclineSeeds);
    }
    if (style_.isoclines != 0 && style_.isoclineDirection) {
      // Isoclines of a world direction: view-free, traced once here.
      Family f = importanceIsoclines(out.isoclineSeeds);
      f.towards = Towards::Fixed;
      f.direction = *style_.isoclineDirection;  // into the scene, as a view's
      traceFamily(f, nullptr, built);
    }
    const std::vector<Family> families = fixedFamilies(tone);
    for (const Family& f : families) {
      if (f.stream == kShadingSeeds) out.orthoclines = static_cast<int>(f.seeds.size());
      traceFamily(f, nullptr, built);
    }
    if (tone) out.tonedSeeds = tonedSeeds(out.isoclineSeeds, families);
    hatching(tone, built);
    out.strokes = finished(std::move(built), scene_.scene().lights);
    return out;
  }

  // A view's own strokes (silhouettes, importance isoclines), finished.
  std::vector<Stroke> view(const FixedStrokes& fixed, const ViewSpec& view) const {
    std::vector<Stroke> built;
    if (!scene_.scene().objects.empty()) {
      built = silhouettes(view);
      for (Stroke& s : suggestiveContours(view)) built.push_back(std::move(s));
      if (style_.isoclines != 0 && !style_.isoclineDirection) {
        Family f = importanceIsoclines(fixed.isoclineSeeds);
        f.towards = Towards::View;
        traceFamily(f, &view, built);
      }
    }
    return finished(std::move(built), scene_.scene().lights);
  }

 private:
  static Family importanceIsoclines(std::vector<Seed> seeds) {
    Family f;
    f.kind = StrokeKind::Isocline;
    f.stream = kIsoclineSeeds;
    f.seeds = std::move(seeds);
    return f;
  }

  std::span<const float> vertexImportance(const MeshPart& m) const {
    return m.importance ? std::span<const float>(m.importance->vertexNormalized) : std::span<const float>();
  }

  // --- lines -----------------------------------------------------------------
  // Lines of one kind, one job per surface part and then per mesh part,
  // with importance, joined where they run on from part to part (surface
  // lines carry `level`, the equation their points satisfy, if any).
  template <class OnSurface, class OnMesh>
  std::vector<Stroke> perPart(StrokeKind kind, const std::optional<StrokeLevel>& level, const OnSurface& onSurface,
                              const OnMesh& onMesh) const {
    const auto surfaces = scene_.surfaces();
    const auto meshes = scene_.meshes();
    std::vector<std::vector<Stroke>> jobs(surfaces.size() + meshes.size());
    parallelFor(jobs.size(), 1, [&](std::size_t a, std::size_t b) {
      for (std::size_t j = a; j < b; ++j) {
        if (j < surfaces.size()) {
          const SurfacePart& p = surfaces[j];
          for (auto& line : onSurface(p)) {
            sampleImportance(p, line);
            jobs[j].push_back({kind, p.id, std::move(line), level});
          }
        } else {
          const MeshPart& m = meshes[j - surfaces.size()];
          for (auto& line : onMesh(m)) jobs[j].push_back({kind, m.id, std::move(line)});
        }
      }
    });
    std::vector<Stroke> out;
    for (auto& job : jobs)
      for (Stroke& s : job) out.push_back(std::move(s));
    joinLines(out, 4.0 * scene_.lineTolerance(), 0);
    return out;
  }

  std::vector<Stroke> silhouettes(const ViewSpec& view) const {
    if (!style_.silhouettes) return {};
    SilhouetteOptions so;
    so.chordTol = scene_.lineTolerance();
    return perPart(
        StrokeKind::Silhouette, silhouetteLevel(view),
        [&](const SurfacePart& p) { return surfaceSilhouettes(*p.face, p.patches, view, so); },
        [&](const MeshPart& m) { return meshSmoothSilhouettes(m.data, view, vertexImportance(m)); });
  }

  // --- feature lines -------------------------------------------------------------
  FeatureOptions featureOptions() const {
    FeatureOptions o;
    o.chordTol = scene_.lineTolerance();
    o.size = diag_;
    const FeatureDefaults d = featureDefaults(diag_);
    o.suggestiveThreshold = style_.suggestiveThreshold.value_or(d.suggestiveThreshold);
    o.ridgeThreshold = style_.ridgeThreshold.value_or(d.ridgeThreshold);
    return o;
  }

  std::vector<Stroke> suggestiveContours(const ViewSpec& view) const {
    if (!style_.suggestive) return {};
    const FeatureOptions o = featureOptions();
    return perPart(
        StrokeKind::Suggestive, std::nullopt,
        [&](const SurfacePart& p) { return surfaceSuggestiveContours(*p.face, p.patches, view, o); },
        [&](const MeshPart& m) { return meshSuggestiveContours(m.data, view, o, vertexImportance(m)); });
  }

  // Ridges and valleys (smooth faces only), view-free: made once with the
  // fixed strokes.
  std::vector<Stroke> ridges() const {
    std::vector<Stroke> out;
    const FeatureOptions o = featureOptions();
    for (const StrokeKind kind : {StrokeKind::Ridge, StrokeKind::Valley}) {
      if (!(kind == StrokeKind::Ridge ? style_.ridges : style_.valleys)) continue;
      for (Stroke& s : perPart(
               kind, std::nullopt, [&](const SurfacePart& p) { return surfaceRidges(*p.face, p.patches, o, kind); },
               [](const MeshPart&) { return std::vector<std::vector<StrokeVertex>>{}; }))
        out.push_back(std::move(s));
    }
    return out;
  }

  static void sampleImportance(const SurfacePart& p, std::vector<StrokeVertex>& pts) {
    if (p.importance)
      for (StrokeVertex& v : pts) v.importance = p.importance->sample(v.uv.x(), v.uv.y());
  }

  // Boundaries and creases: one job per object (its faces' edges, its mesh).
  std::vector<Stroke> edgeLines() const {
    std::vector<Stroke> out;
    if (!style_.boundaries && !style_.creases) return out;
    const Scene& scene = scene_.scene();
    std::vector<std::vector<Stroke>> jobs(scene.objects.size());
    parallelFor(jobs.size(), 1, [&](std::size_t a, std::size_t b) {
      for (std::size_t o = a; o < b; ++o) objectEdges(static_cast<int>(o), jobs[o]);
    });
    for (auto& job : jobs)
      for (Stroke& s : job) out.push_back(std::move(s));
    return out;
  }

  void objectEdges(int o, std::vector<Stroke>& out) const {
    const SceneObject& obj = scene_.scene().objects[o];
    if (!obj.faces.empty()) {
      EdgeOptions eo;
      eo.boundaries = style_.boundaries;
      eo.creases = style_.creases;
      eo.creaseAngleDegrees = style_.creaseAngleDegrees;
      for (FaceEdgeLine& l : surfaceEdgeLines(obj.faces, scene_.edges(o), eo)) {
        const SurfacePart& p = scene_.surface(scene_.surfacePart(o, l.face));
        sampleImportance(p, l.points);
        out.push_back({l.kind, p.id, std::move(l.points)});
      }
    }
    const std::optional<PartId> id = scene_.meshPart(o);
    if (!id) return;
    const MeshPart& m = scene_.mesh(*id);
    const auto imp = vertexImportance(m);
    if (style_.boundaries)
      for (auto& l : meshBoundaries(m.data, imp)) out.push_back({StrokeKind::Boundary, m.id, std::move(l)});
    if (style_.creases)
      for (auto& l : meshCreases(m.data, style_.creaseAngleDegrees, imp))
        out.push_back({StrokeKind::Crease, m.id, std::move(l)});
  }

  // --- hatching ----------------------------------------------------------------
  bool isFlat(PartId part) const { return scene_.surface(part).flat.has_value(); }

  // Hatching lines on the flat faces of objects with importance, as shading
  // strokes (one job per face).
  void hatching(const ToneSeeds* tone, std::vector<Stroke>& built) const {
    const Light* light = mainLight(scene_.scene().lights);
    if (!light || style_.orthoclines == 0) return;
    // Without a picture: ink the style's tone in a 1024 px picture of the scene.
    const double nominal =
        Style::kShadingWidthShare * style_.lineWidth * (diag_ / 1024.0) / std::max(style_.tone, 1e-3);
    const auto optionsFor = [&](int object) -> std::optional<HatchOptions> {
      if (!scene_.scene().objects[object].importance) return std::nullopt;
      HatchOptions ho;
      ho.spacing = tone ? tone->hatchSpacing[object] : nominal;
      if (!std::isfinite(ho.spacing)) return std::nullopt;
      ho.light = light->direction.normalized();
      ho.up = scene_.scene().up();
      return ho;
    };
    const auto toneOf = [&](const Vec3& normal) {
      const float t = shadingTone(normal, scene_.scene().lights);
      return style_.inverseShading ? 1.0f - t : t;
    };
    // One job per face, then one per mesh (each over its flat regions).
    const auto surfaces = scene_.surfaces();
    const auto meshes = scene_.meshes();
    std::vector<std::vector<Stroke>> jobs(surfaces.size() + meshes.size());
    parallelFor(jobs.size(), 4, [&](std::size_t a, std::size_t b) {
      for (std::size_t i = a; i < b; ++i) {
        if (i < surfaces.size()) {
          const SurfacePart& p = surfaces[i];
          const std::optional<HatchOptions> ho = p.flat ? optionsFor(p.object) : std::nullopt;
          if (!ho) continue;
          for (auto& line : hatchFace(*p.face, *p.framing, *p.flat, toneOf(*p.flat), *ho)) {
            sampleImportance(p, line);
            jobs[i].push_back({StrokeKind::Orthocline, p.id, std::move(line)});
          }
          continue;
        }
        const MeshPart& m = meshes[i - surfaces.size()];
        const std::optional<HatchOptions> ho = m.flat.empty() ? std::nullopt : optionsFor(m.object);
        if (!ho) continue;
        for (const FlatRegion& r : m.flat)
          for (auto& line : hatchRegion(m.data, r, toneOf(r.normal), *ho, vertexImportance(m)))
            jobs[i].push_back({StrokeKind::Orthocline, m.id, std::move(line)});
      }
    });
    for (auto& job : jobs)
      for (Stroke& s : job) built.push_back(std::move(s));
  }

  // The object of each seed of the families whose count follows the tone.
  std::array<std::vector<int>, 2> tonedSeeds(std::span<const Seed> isoclines, std::span<const Family> families) const {
    std::array<std::vector<int>, 2> out;
    auto objects = [&](std::span<const Seed> seeds, std::vector<int>& to) {
      to.reserve(seeds.size());
      for (const Seed& s : seeds) to.push_back(scene_.objectOf(s.part));
    };
    if (style_.isoclines == Style::kFollowTone) objects(isoclines, out[0]);
    for (const Family& f : families)
      if (f.stream == kShadingSeeds && style_.orthoclines == Style::kFollowTone) objects(f.seeds, out[1]);
    return out;
  }

  // --- seed counts -------------------------------------------------------------
  // A family's seed count: the style's, or with kFollowTone the one that
  // gives each object its ToneSeeds (shading: in proportion to its mean tone,
  // the targets' mass over its area), shared out by setting the targets' shares.
  static constexpr int kMaxToneSeeds = 400000;
  int seedCount(int count, const ToneSeeds* tone, bool shading, std::vector<SeedTarget>& targets) const {
    if (count != Style::kFollowTone) return count;
    if (!tone) return Style::kNominalSeeds;
    const std::size_t objects = scene_.scene().objects.size();
    std::vector<double> mass(objects, 0.0), perMass(objects, 0.0);
    for (const SeedTarget& t : targets) mass[t.object] += targetMass(t);
    double total = 0.0;
    for (std::size_t o = 0; o < objects; ++o) {
      if (!(mass[o] > 0.0)) continue;
      const double denominator = shading ? tone->area[o] : mass[o];
      if (!(denominator > 0.0) || !std::isfinite(tone->seeds[o])) continue;
      perMass[o] = tone->seeds[o] / denominator;
      total += perMass[o] * mass[o];
    }
    for (SeedTarget& t : targets) t.share = perMass[t.object];
    return static_cast<int>(std::min<double>(std::llround(total), kMaxToneSeeds));
  }

  // --- seed targets ------------------------------------------------------------
  static SeedTarget surfaceTarget(const SurfacePart& p) {
    SeedTarget t;
    t.part = p.id;
    t.kind = PartKind::Surface;
    t.object = p.object;
    t.face = p.faceIndex;
    t.surface = p.face;
    return t;
  }
  static SeedTarget meshTarget(const MeshPart& m) {
    SeedTarget t;
    t.part = m.id;
    t.kind = PartKind::Mesh;
    t.object = m.object;
    t.mesh = m.data.mesh;
    return t;
  }

  // Importance seed targets: every part with importance, in part order
  // (meshes only when asked: they have no iso-parametric lines).
  std::vector<SeedTarget> importanceTargets(bool meshesToo) const {
    std::vector<SeedTarget> ts;
    const float thr = static_cast<float>(std::max(0.0, style_.threshold));
    const auto surfaces = scene_.surfaces();
    const auto meshes = scene_.meshes();
    std::size_t si = 0, mi = 0;
    for (int k = 0; k < scene_.partCount(); ++k) {
      if (scene_.kind(PartId{k}) == PartKind::Surface) {
        const SurfacePart& p = surfaces[si++];
        if (!p.importance) continue;
        SeedTarget t = surfaceTarget(p);
        t.width = p.importance->width;
        t.height = p.importance->height;
        t.domain = p.importance->domain;
        t.weight = p.importance->seedWeight;
        t.density = p.importance->normalized;
        t.threshold = thr;
        ts.push_back(t);
      } else {
        const MeshPart& m = meshes[mi++];
        if (!meshesToo || !m.importance) continue;
        SeedTarget t = meshTarget(m);
        t.weight = m.importance->seedWeight;
        t.density = m.importance->triangleNormalized;
        t.threshold = thr;
        ts.push_back(t);
      }
    }
    return ts;
  }

  // Shading seed targets: tone x area over the surface parts, then the mesh
  // parts, of objects with importance (the grids kept in `grids`, `meshWeights`).
  // Flat faces are hatched instead: orthoclines are undefined there.
  std::vector<SeedTarget> shadingTargets(std::vector<ShadingGrid>& grids,
                                         std::vector<std::vector<float>>& meshWeights) const {
    const Scene& scene = scene_.scene();
    std::vector<const SurfacePart*> faces;
    for (const SurfacePart& p : scene_.surfaces())
      if (scene.objects[p.object].importance && !isFlat(p.id)) faces.push_back(&p);
    grids.resize(faces.size());
    parallelFor(faces.size(), 1, [&](std::size_t a, std::size_t b) {
      for (std::size_t i = a; i < b; ++i) {
        const FaceImportance* fi = faces[i]->importance;
        const int w = fi ? std::clamp(fi->width, 8, kShadingGrid) : kShadingGrid / 2;
        const int h = fi ? std::clamp(fi->height, 8, kShadingGrid) : kShadingGrid / 2;
        grids[i] = shadingGrid(*faces[i]->face, scene.lights, style_.inverseShading, w, h);
      }
    });
    std::vector<SeedTarget> ts;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      SeedTarget t = surfaceTarget(*faces[i]);
      t.width = grids[i].width;
      t.height = grids[i].height;
      t.domain = grids[i].domain;
      t.weight = grids[i].weight;
      t.density = grids[i].density;
      ts.push_back(t);
    }
    const auto meshes = scene_.meshes();
    meshWeights.resize(2 * meshes.size());
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      const MeshPart& m = meshes[k];
      if (!scene.objects[m.object].importance) continue;
      auto& w = meshWeights[2 * k];
      auto& dens = meshWeights[2 * k + 1];
      const int n = m.data.mesh->triangleCount();
      w.resize(n);
      dens.resize(n);
      for (int tri = 0; tri < n; ++tri) {
        const float tone = shadingTone(m.data.faces->normals[tri], scene.lights);
        dens[tri] = style_.inverseShading ? 1.0f - tone : tone;
        w[tri] = static_cast<float>(dens[tri] * m.data.faces->areas[tri]);
      }
      SeedTarget t = meshTarget(m);
      t.weight = w;
      t.density = dens;
      ts.push_back(t);
    }
    return ts;
  }

  // --- seeded strokes ----------------------------------------------------------
  std::vector<Family> fixedFamilies(const ToneSeeds* tone) const {
    std::vector<Family> families;
    auto seeded = [&](StrokeKind kind, std::span<const SeedTarget> targets, int count, SeedStream stream) {
      Family f;
      f.kind = kind;
      f.stream = stream;
      f.seeds = placeSeeds(targets, count, style_.placement, style_.seed, stream);
      return f;
    };
    std::vector<ShadingGrid> grids;
    std::vector<std::vector<float>> meshWeights;
    const Light* light = mainLight(scene_.scene().lights);
    if (style_.orthoclines != 0 && style_.curvedShading && light) {
      const bool iso = style_.shadingIsoclines;
      std::vector<SeedTarget> targets = shadingTargets(grids, meshWeights);
      const int count = seedCount(style_.orthoclines, tone, true, targets);
      Family f = seeded(iso ? StrokeKind::Isocline : StrokeKind::Orthocline, targets, count, kShadingSeeds);
      f.importanceStroke = false;
      f.even = f.odd = iso ? FieldKind::Isocline : FieldKind::Orthocline;
      f.towards = Towards::Fixed;
      f.direction = light->direction.normalized();
      families.push_back(std::move(f));
    }
    if (style_.curvatureLines > 0) {
      // The two families alternate by seed number.
      Family f = seeded(StrokeKind::Curvature, importanceTargets(true), style_.curvatureLines, kCurvatureSeeds);
      f.even = FieldKind::Curvature1;
      f.odd = FieldKind::Curvature2;
      families.push_back(std::move(f));
    }
    if (style_.isoparametric > 0) {
      // u- and v-lines alternate by seed number; meshes have no parameters.
      Family f = seeded(StrokeKind::Isoparametric, importanceTargets(false), style_.isoparametric, kIsoparametricSeeds);
      f.even = FieldKind::IsoU;
      f.odd = FieldKind::IsoV;
      families.push_back(std::move(f));
    }
    return families;
  }

  void traceFamily(const Family& f, const ViewSpec* view, std::vector<Stroke>& built) const {
    // Strokes that leave their face through a smooth join run on across it
    // (after even spacing, which may shorten them, when that is asked for).
    const bool spaced = style_.separation > 0.0;
    std::vector<TracedStroke> traced(f.seeds.size());
    std::vector<Crossings> crossings(traced.size());
    parallelFor(f.seeds.size(), 16, [&](std::size_t a, std::size_t b) {
      for (std::size_t i = a; i < b; ++i) {
        traced[i] = trace(f, static_cast<int>(i), view);
        if (!spaced) crossings[i] = crossed(f, static_cast<int>(i), view, traced[i]);
      }
    });
    if (spaced) {
      separateStrokes(traced, style_.separation * diag_);
      parallelFor(traced.size(), 16, [&](std::size_t a, std::size_t b) {
        for (std::size_t i = a; i < b; ++i) crossings[i] = crossed(f, static_cast<int>(i), view, traced[i]);
      });
    }
    std::size_t count = built.size();
    for (const Crossings& c : crossings) count += 1 + c.before.size() + c.after.size();
    built.reserve(count);
    int next = 0;
    for (std::size_t i = 0; i < traced.size(); ++i) {
      Crossings& c = crossings[i];
      const std::size_t first = built.size();
      for (auto it = c.before.rbegin(); it != c.before.rend(); ++it) {
        std::reverse(it->points.begin(), it->points.end());
        built.push_back(std::move(*it));
      }
      built.push_back({f.kind, f.seeds[i].part, std::move(traced[i].points), c.level});
      for (Stroke& s : c.after) built.push_back(std::move(s));
      if (built.size() - first > 1) lineUp(std::span(built).subspan(first), next++);
      for (std::size_t k = first; k < built.size(); ++k) built[k].seed = Stroke::SeedTag{f.stream, static_cast<int>(i)};
    }
  }

  // Seed i's stroke t: its level, and the strokes that continue it on the
  // faces beyond where it leaves its face through a smooth join (at most
  // kMaxCrossings each way), each in order away from t.
  static constexpr int kMaxCrossings = 8;
  struct Crossings {
    std::optional<StrokeLevel> level;
    std::vector<Stroke> before, after;
  };
  Crossings crossed(const Family& f, int i, const ViewSpec* view, const TracedStroke& t) const {
    Crossings out;
    out.level = isoclineLevel(f, i, view);
    const Seed& seed = f.seeds[i];
    const FieldKind kind = i % 2 ? f.odd : f.even;
    // Only traced strokes cross smooth joins (iso-parametric lines stay on their face).
    const bool crosses =
        kind != FieldKind::IsoU && kind != FieldKind::IsoV && scene_.kind(seed.part) == PartKind::Surface;
    if (crosses && t.points.size() >= 2 && (t.exitBefore || t.exitAfter)) {
      const DirectionField field{kind, directionFor(f, seed, view), diag_};
      continueLine(f, seed.part, t.exitBefore, field, out.before);
      continueLine(f, seed.part, t.exitAfter, field, out.after);
    }
    return out;
  }

  // The strokes of one line, in order along it: its number and each one's
  // share of its arc length.
  static void lineUp(std::span<Stroke> line, int number) {
    std::vector<double> length(line.size(), 0.0);
    double total = 0.0;
    for (std::size_t k = 0; k < line.size(); ++k) {
      line[k].line = number;
      for (std::size_t v = 1; v < line[k].points.size(); ++v)
        length[k] += (line[k].points[v].p - line[k].points[v - 1].p).norm();
      total += length[k];
    }
    double at = 0.0;
    for (std::size_t k = 0; k < line.size() && total > 0.0; ++k) {
      line[k].arcBegin = at / total;
      at += length[k];
      line[k].arcEnd = at / total;
    }
  }

  // Follows an exit across smooth joins, appending one stroke per face.
  void continueLine(const Family& f, PartId part, std::optional<TraceExit> exit, const DirectionField& field,
                    std::vector<Stroke>& out) const {
    for (int hop = 0; hop < kMaxCrossings && exit; ++hop) {
      const std::optional<SeamEntry> entry =
          acrossSeam(scene_, scene_.surface(part), exit->uv, style_.creaseAngleDegrees);
      if (!entry || isFlat(entry->part)) return;
      const SurfacePart& p = scene_.surface(entry->part);
      TraceOptions to = traceOptions(f, p);
      TracedStroke t = continueOnSurface(*p.face, entry->uv, exit->tangent, exit->remaining, field, to);
      if (t.points.size() < 2) return;
      std::optional<StrokeLevel> level;
      if (field.kind == FieldKind::Isocline) {
        level = StrokeLevel{field.d, p.face->surface->evaluate(entry->uv.x(), entry->uv.y()).f.n.dot(field.d), {}};
      }
      out.push_back({f.kind, p.id, std::move(t.points), level});
      part = p.id;
      exit = t.exitAfter;
    }
  }

  // An isocline on a surface part keeps N.d at its seed's value.
  std::optional<StrokeLevel> isoclineLevel(const Family& f, int i, const ViewSpec* view) const {
    const Seed& s = f.seeds[i];
    if ((i % 2 ? f.odd : f.even) != FieldKind::Isocline || scene_.kind(s.part) != PartKind::Surface)
      return std::nullopt;
    StrokeLevel level;
    level.d = directionFor(f, s, view);
    level.f0 = scene_.surface(s.part).face->surface->evaluate(s.uv.x(), s.uv.y()).f.n.dot(level.d);
    return level;
  }

  // The direction d of f = N.d for a seed: perspective isoclines keep the
  // direction to the eye at their seed.
  Vec3 directionFor(const Family& f, const Seed& s, const ViewSpec* view) const {
    switch (f.towards) {
      case Towards::View:
        return view->projection == Projection::Orthographic ? view->direction : Vec3(-view->toViewer(s.p));
      case Towards::Fixed:
        return f.direction;
      case Towards::Nothing:
        break;
    }
    return Vec3::UnitZ();  // unused by curvature and iso-parametric lines
  }

  TraceOptions traceOptions(const Family& f, const SurfacePart& p) const {
    TraceOptions to;
    to.length = length_;
    to.chordTol = tol_;
    to.importance = p.importance;
    if (f.importanceStroke && style_.threshold > 0.0) to.threshold = style_.threshold;
    return to;
  }

  TracedStroke trace(const Family& f, int i, const ViewSpec* view) const {
    const Seed& s = f.seeds[i];
    const DirectionField field{i % 2 ? f.odd : f.even, directionFor(f, s, view), diag_};
    const bool imp = f.importanceStroke;
    if (scene_.kind(s.part) == PartKind::Mesh) {
      const MeshPart& m = scene_.mesh(s.part);
      MeshTraceOptions mo;
      mo.vertexImportance = vertexImportance(m);
      mo.length = length_;
      if (imp && style_.threshold > 0.0) mo.threshold = style_.threshold;
      const Vec3 bary(1.0 - s.mesh.bary.x() - s.mesh.bary.y(), s.mesh.bary.x(), s.mesh.bary.y());
      const float seedImportance = meshVertex(m.data, s.mesh.triangle, bary, mo.vertexImportance).importance;
      // Seeds go by triangle values; the stroke's vertices carry the
      // interpolated vertex values, which the threshold also applies to.
      if (mo.threshold > 0.0 && seedImportance < mo.threshold) return {};
      if (imp && style_.lengthByImportance) {
        mo.length *= seedImportance;
        if (!(mo.length > 0.0)) return {};
      }
      return traceOnMesh(m.data, s.mesh, field, mo);
    }
    const SurfacePart& p = scene_.surface(s.part);
    TraceOptions to = traceOptions(f, p);
    const float seedImportance = p.importance ? p.importance->sample(s.uv.x(), s.uv.y()) : 0.0f;
    // Seeds go by texel values; the threshold applies to the interpolated
    // importance along the stroke, the seed included.
    if (to.threshold > 0.0 && seedImportance < to.threshold) return {};
    if (imp && style_.lengthByImportance && p.importance) {
      to.length *= seedImportance;
      if (!(to.length > 0.0)) return {};
    }
    return traceOnSurface(*p.face, s.uv, field, to);
  }

  const PreparedScene& scene_;
  const Style& style_;
  double diag_ = 0.0, tol_ = 0.0, length_ = 0.0;
};

}  // namespace

FixedStrokes fixedStrokes(const PreparedScene& scene, const ToneSeeds* tone) { return Generator(scene).fixed(tone); }

double seededStrokeLength(const PreparedScene& scene) {
  const Style& s = scene.scene().style;
  return s.lengthAbsolute ? s.strokeLength : s.strokeLength * scene.diagonal();
}

std::vector<Stroke> generateStrokes(const PreparedScene& scene, const FixedStrokes& fixed, const ViewSpec& view) {
  return merged(Generator(scene).view(fixed, view), fixed.strokes.begin(), fixed.strokes.end());
}

std::vector<Stroke> generateStrokes(const PreparedScene& scene, FixedStrokes&& fixed, const ViewSpec& view) {
  std::vector<Stroke> own = Generator(scene).view(fixed, view);
  if (own.empty()) return std::move(fixed.strokes);
  return merged(std::move(own), std::make_move_iterator(fixed.strokes.begin()),
                std::make_move_iterator(fixed.strokes.end()));
}

std::vector<Stroke> generateStrokes(const PreparedScene& scene, const ViewSpec& view) {
  return generateStrokes(scene, Generator(scene).fixed(nullptr), view);
}

}  // namespace silimp
