// A scene: objects (NURBS faces, subdivision patches, triangle meshes) with
// per-object options, a camera, lights, a drawing style and an output size.
// Plain data; io/scene_json.hpp reads it, render/ draws it (paper §3–4, Fig. 12).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mesh/trimesh.hpp"
#include "nurbs/face.hpp"
#include "scene/stroke_kind.hpp"

namespace silimp {

struct SceneObject {
  std::string name;
  std::string source;             // file it came from, or "inline"
  std::vector<Face> faces;        // smooth parts: NURBS faces, subdivision limit or Bézier patches
  std::shared_ptr<const TriMesh> mesh;  // polygonal part (may be null)
  bool transparent = false;       // drawn, but hides nothing (glassware, paper Fig. 12)
  bool importance = true;         // false: no importance/shading strokes, only lines
  std::vector<std::string> warnings;  // what loading skipped, and why
  double metersPerUnit = 0.0;     // length unit of the source file (0: not stated)
  std::optional<Vec3> color;      // RGB in [0, 1]: for faces whose file gives none (scene JSON objects[].color)
  Box3 bounds() const;
};

enum class Projection { Orthographic, Perspective };

// Unset fields are chosen by automatic framing of the scene.
struct CameraSpec {
  Projection projection = Projection::Orthographic;
  std::optional<Vec3> direction;  // orthographic view direction (from the viewer into the scene)
  std::optional<Vec3> eye, target, up;
  double fovDegrees = 35.0;       // perspective: vertical field of view
  double margin = 0.05;           // automatic framing: fraction of the frame left empty
  // Orthographic: the world height the picture spans, fixed rather than
  // framed (an animation keeps one scale over its frames).
  std::optional<double> viewHeight;
};

struct Light {
  Vec3 direction = Vec3(1.0, 1.0, 1.0).normalized();  // towards the light
  double intensity = 1.0;
};

enum class SeedPlacement { Random, Stratified, BlueNoise };
enum class HiddenStyle { Drop, Dashed };
// Where the lines' colours come from: each kind's ink, or the colours the
// files give their faces (and the scene its objects), falling back to ink.
enum class ColorSource { Ink, File };

// What to draw and how (paper §3: importance strokes along isoclines, cosine
// shading strokes along orthoclines; plus silhouettes, boundaries, creases).
struct Style {
  // A seed count that follows the picture: the count that gives `tone` in
  // the view being drawn (render/seed_density.hpp), or kNominalSeeds where
  // strokes are made without a picture.
  static constexpr int kFollowTone = -1;
  static constexpr int kNominalSeeds = 4000;
  bool silhouettes = true, boundaries = true, creases = true;
  // Feature lines (docs/feature-lines.md): suggestive contours (on in the
  // sketch style), ridges, valleys.
  bool suggestive = false, ridges = false, valleys = false;
  // Their thresholds in scene units (suggestive: D_w k_r / |w| in
  // 1/length^2; ridges and valleys: curvature in 1/length); unset: relative
  // to the scene's size (featureDefaults in strokes/feature_lines.hpp).
  std::optional<double> suggestiveThreshold, ridgeThreshold;
  int isoclines = kFollowTone;    // importance strokes (seed count; 0: none)
  int orthoclines = kFollowTone;  // cosine shading strokes (seed count; 0: none)
  // The share of an object's area on screen that its outlines and seeded
  // strokes ink, for counts that follow the tone.
  double tone = 0.12;
  int curvatureLines = 0;      // strokes along lines of curvature
  int isoparametric = 0;       // strokes along u and v lines
  double strokeLength = 0.05;  // fraction of the scene's diagonal (absolute if lengthAbsolute)
  bool lengthAbsolute = false;
  bool lengthByImportance = false;  // scale each stroke's length by its seed's importance
  double threshold = 0.0;      // seeds only where normalised importance >= threshold
  double creaseAngleDegrees = 30.0;
  // Meshes: the scale, in mean edge lengths, at which their normals are
  // filtered before importance and tracing (0: as they are), so that scan
  // noise does not draw small loops (mesh/normal_filter.hpp).
  double normalSmoothing = 3.0;
  double separation = 0.0;     // > 0: stop strokes this close (fraction of diagonal) to others
  SeedPlacement placement = SeedPlacement::Stratified;
  bool inverseShading = false;
  bool curvedShading = true;   // false: shading strokes only as hatching of flat faces (the technical style)
  double jitter = 0.0;         // > 0: lines wobble by up to this many pixels, keyed to each stroke (the sketch style)
  bool shadingIsoclines = false;  // shading strokes along isoclines instead of orthoclines
  // Importance strokes along isoclines of this world direction (a view
  // direction, into the scene) instead of each view's own: then they are
  // made once and stay on the surface from view to view (animation).
  std::optional<Vec3> isoclineDirection;
  HiddenStyle hidden = HiddenStyle::Drop;
  double lineWidth = 1.0;      // base stroke width in output pixels
  // Shading strokes and hatching are drawn at this share of lineWidth.
  static constexpr double kShadingWidthShare = 0.8;
  double silhouetteWidth = 2.0;
  std::uint64_t seed = 1;
  // Colours, RGB in [0, 1].
  Vec3 background{1.0, 1.0, 1.0};
  bool clearBackground = false;  // no background at all: a transparent PNG, an SVG or PDF without one
  std::array<std::optional<Vec3>, kStrokeKindCount> kindColors;  // unset: the kind's own ink
  ColorSource colors = ColorSource::Ink;
  bool followsTone() const { return isoclines == kFollowTone || orthoclines == kFollowTone; }
};

struct Scene {
  std::string path;  // the scene file, or the geometry file it was made from
  std::string unit = "mm";  // its length unit's short name; empty: a lone file that states none (a mesh, IRIT)
  std::vector<SceneObject> objects;
  CameraSpec camera;
  std::vector<Light> lights{Light{}};
  Style style;
  int width = 1024, height = 1024;
  Box3 bounds() const;
  int faceCount() const;
  // Made of triangle meshes only (no smooth faces).
  bool meshesOnly() const;
  // The up axis: the camera's when set, else +y for scenes of meshes only
  // (the OBJ/PLY convention: bunny, armadillo, cow), else +z (CAD).
  Vec3 up() const;
};

}  // namespace silimp
