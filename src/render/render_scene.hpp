// The render pipeline: scene -> camera -> importance -> strokes ->
// hidden-line removal -> style -> picture (paper §3 Algorithm 1 and §4,
// Fig. 12), with a progress callback.
#pragma once

#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "importance/scene_importance.hpp"
#include "render/camera.hpp"
#include "render/depth_buffer.hpp"
#include "render/drawing.hpp"
#include "render/scene_tessellation.hpp"
#include "render/style.hpp"
#include "render/visibility.hpp"
#include "scene/scene.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// Called at the start of each stage with the fraction of the whole work
// done so far (0 .. 1; 1 once finished). From the calling thread only.
using RenderProgress = std::function<void(std::string_view stage, double fraction)>;

struct RenderOptions {
  int bufferScale = 2;              // depth buffer resolution / output resolution
  double tessellationPixels = 0.25; // chord tolerance of the faces, in output pixels (nearest depth)
  double sampleSpacing = 0.5;       // visibility samples along strokes, in buffer pixels
  ImportanceOptions importance;
  RenderProgress progress;
};

struct RenderTimings {  // milliseconds
  double tessellate = 0, importance = 0, strokes = 0, depth = 0, visibility = 0, style = 0;
};

// The view-dependent but stroke-independent part: framed camera, tessellation
// at a tolerance below a fraction of a pixel, and the depth buffer of the
// opaque objects.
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
  int triangles = 0;  // rasterised by the depth buffer's tessellation
};

// Frames the camera (scene.camera, scene.width x scene.height) on the
// scene's tessellation, then tessellates finely and rasterises.
SceneView prepareView(const Scene& scene, const RenderOptions& options);

// Hidden-line removal and styling of given strokes (the back half of the
// pipeline; tests and tools may bring their own strokes).
RenderResult renderStrokes(const Scene& scene, const SceneView& view, std::vector<Stroke> strokes,
                           const RenderOptions& options);

// The whole pipeline: prepareView, computeImportance, generateStrokes with
// the camera's ViewSpec, renderStrokes. Deterministic for the scene's seed
// whatever the thread count.
RenderResult renderScene(const Scene& scene, const RenderOptions& options = {});

}  // namespace silimp
