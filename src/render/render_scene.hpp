// The render pipeline: scene -> prepared scene (importance, parts) and its
// view-independent strokes, kept; then per view: camera -> tessellation and
// depth buffer -> silhouettes and isoclines -> hidden-line removal -> style
// -> picture (paper §3 Algorithm 1 and §4, Fig. 12), with a progress callback.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "prepared/prepared_scene.hpp"
#include "render/camera.hpp"
#include "render/depth_buffer.hpp"
#include "render/drawing.hpp"
#include "render/scene_tessellation.hpp"
#include "render/style.hpp"
#include "render/visibility.hpp"
#include "strokes/generate.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// Called at the start of each stage with the fraction of the whole work
// done so far (0 .. 1; 1 once finished). From the calling thread only.
using RenderProgress = std::function<void(std::string_view stage, double fraction)>;

struct RenderOptions {
  int bufferScale = 2;               // depth buffer resolution / output resolution
  double tessellationPixels = 0.25;  // chord tolerance of the faces, in output pixels (nearest depth)
  double sampleSpacing = 0.5;        // visibility samples along strokes, in buffer pixels
  bool opaque = false;               // transparent objects hide too (pictures of the model itself)
  bool drawing = true;               // style the picture (RenderResult::drawing); a plot needs only the pieces
  ImportanceOptions importance;
  RenderProgress progress;
};

struct RenderTimings {  // milliseconds
  double tessellate = 0, importance = 0, strokes = 0, depth = 0, visibility = 0, style = 0;
};

// One view to draw: a camera (unset fields framed automatically) and a
// picture size (one side 0: it follows the framed scene's proportions).
struct ViewRequest {
  CameraSpec camera;
  int width = 1024, height = 1024;
};

// The view-dependent but stroke-independent part: framed camera, tessellation
// at a tolerance below a fraction of a pixel, and the depth buffer of the
// opaque parts.
struct SceneView {
  Camera camera;
  SceneTessellation tessellation;
  std::shared_ptr<const DepthBuffer> buffer;
  double msTessellate = 0, msDepth = 0;  // framing and tessellation; rasterisation
};

struct RenderResult {
  Camera camera;
  std::vector<Stroke> strokes;
  std::vector<StrokePiece> pieces;  // visible pieces (and hidden ones for the dashed style)
  Drawing drawing;
  RenderTimings ms;
  int triangles = 0;                           // rasterised by the depth buffer's tessellation
  int isoclineSeeds = 0, orthoclineSeeds = 0;  // seeds of the importance and shading strokes
  // Strokes that reached visibility with a non-finite vertex (an internal
  // error: debug builds stop; release cuts them there and says so).
  int strokesCut = 0;
};

// Every part's framing vertices (SurfacePart::framing, a mesh's own), in
// PartId order: what a camera is framed on before the view's tessellation.
std::vector<std::span<const Vec3>> framingVertices(const PreparedScene& scene);

// Frames the camera on the parts' framing triangles, then tessellates each
// face for the pixel size at its nearest point, and rasterises.
SceneView prepareView(const PreparedScene& scene, const ViewRequest& view, const RenderOptions& options);

// Hidden-line removal and styling of given strokes on the scene's parts
// (the back half of the pipeline; tests and tools may bring their own
// strokes), drawn at the view's size. The one place strokes enter
// visibility: non-finite vertices are caught here (RenderResult::strokesCut).
RenderResult renderStrokes(const PreparedScene& scene, const SceneView& view, std::vector<Stroke> strokes,
                           const RenderOptions& options);
// Its two halves: hidden-line removal (strokes and pieces, no drawing), then
// the drawing of the result's pieces (unless RenderOptions::drawing is off).
RenderResult splitStrokes(const PreparedScene& scene, const SceneView& view, std::vector<Stroke> strokes,
                          const RenderOptions& options);
void styleStrokes(const PreparedScene& scene, const SceneView& view, RenderResult& r, const RenderOptions& options);

// What a caller keeps to draw a scene from many views: the prepared scene
// (importance, parts) and its view-independent strokes, made once. Each
// render() does only the view's own work: tessellation and depth buffer,
// silhouettes and importance isoclines, visibility, style. Deterministic for
// the scene's seed whatever the thread count; const and safe to call from
// several threads.
//
// Seed counts that follow the tone (Style::followsTone) depend on the
// picture: then each view makes its own fixed strokes for its picture,
// until keepDensityOf settles them from one view for all later ones.
class SceneRenderer {
 public:
  explicit SceneRenderer(Scene scene, const RenderOptions& options = {});
  SceneRenderer(std::shared_ptr<const PreparedScene> prepared, const RenderOptions& options = {});

  const PreparedScene& prepared() const { return *prepared_; }
  // The same, for results that outlive the renderer (its lines need it).
  std::shared_ptr<const PreparedScene> sharedPrepared() const { return prepared_; }
  // The fixed strokes every view draws; none (and no seeds) while each view makes its own.
  const FixedStrokes& fixedStrokes() const { return fixed_; }
  bool keepsFixedStrokes() const { return kept_; }
  // Makes the fixed strokes with the seed counts that give the tone in this
  // view, and keeps them for every later view (frames stay coherent).
  void keepDensityOf(const ViewRequest& view);
  // What making them cost (importance: the prepared scene; strokes: the fixed ones).
  const RenderTimings& preparation() const { return prepareMs_; }

  // The scene's own camera and picture size.
  RenderResult render() const;
  RenderResult render(const ViewRequest& view) const;

 private:
  RenderOptions options_;
  std::shared_ptr<const PreparedScene> prepared_;
  FixedStrokes fixed_;
  bool kept_ = false;
  RenderTimings prepareMs_;
};

// The whole pipeline once: SceneRenderer(scene).render(), with its
// preparation's time in the timings.
RenderResult renderScene(const Scene& scene, const RenderOptions& options = {});

}  // namespace silimp
