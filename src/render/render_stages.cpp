// prepareView and renderStrokes (render_scene.hpp). renderScene, which also
// calls the importance and stroke stages, lives in render_scene.cpp so that
// programs drawing their own strokes need not link those stages.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "render/render_scene.hpp"

namespace silimp {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// World size of an output pixel at the nearest point of a part in front of
// the eye (orthographic: everywhere the same).
double finestPixel(const Camera& cam, std::span<const Vec3> pts) {
  if (cam.projection() == Projection::Orthographic) return cam.orthoScale();
  double zmin = HUGE_VAL;
  for (const Vec3& p : pts) zmin = std::min(zmin, cam.depthOf(p));
  return cam.pixelSize(std::isfinite(zmin) ? std::max(zmin, cam.nearDepth()) : cam.nearDepth());
}

}  // namespace

SceneView prepareView(const Scene& scene, const RenderOptions& options) {
  if (!(options.tessellationPixels > 0.0)) throw InputError("render: tessellation tolerance must be positive");
  if (!(options.sampleSpacing > 0.0 && options.sampleSpacing <= 4.0))
    throw InputError("render: sample spacing must be in (0, 4] buffer pixels");
  const double diag = scene.bounds().diagonal();
  if (!(diag > 0.0) || !std::isfinite(diag)) throw InputError("render: the scene has no geometry to draw");
  auto t0 = std::chrono::steady_clock::now();
  // Coarse pass for framing: vertices lie on the surfaces, so the frame is
  // right up to the coarse chord error; the fine pass corrects it. Each
  // face is then tessellated for the pixel size at its nearest point.
  const CameraSpec spec = cameraSpecFor(scene);
  std::vector<double> tol;
  {  // the coarse pass is freed before the fine one, which reuses its memory
    const SceneTessellation coarse = tessellateScene(scene, diag / 256.0, 64);
    const Camera cam = Camera::frame(spec, coarse.vertices(), scene.width, scene.height);
    tol.resize(coarse.parts.size());
    for (std::size_t i = 0; i < tol.size(); ++i)
      tol[i] = std::max(options.tessellationPixels * finestPixel(cam, coarse.parts[i].positions()), 1e-6 * diag);
  }
  SceneView v;
  v.tessellation = tessellateScene(scene, tol);
  v.camera = Camera::frame(spec, v.tessellation.vertices(), scene.width, scene.height);
  v.msTessellate = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  v.buffer = std::make_shared<const DepthBuffer>(v.tessellation, v.camera, options.bufferScale);
  v.msDepth = msSince(t0);
  return v;
}

RenderResult renderStrokes(const Scene& scene, const SceneView& view, std::vector<Stroke> strokes,
                           const RenderOptions& options) {
  RenderResult r;
  r.camera = view.camera;
  r.triangles = view.tessellation.triangleCount();
  r.ms.tessellate = view.msTessellate;
  r.ms.depth = view.msDepth;
  auto t0 = std::chrono::steady_clock::now();
  VisibilityOptions vo;
  vo.spacing = options.sampleSpacing;
  vo.keepHidden = scene.style.hidden == HiddenStyle::Dashed;
  r.pieces = splitByVisibility(strokes, scene, *view.buffer, vo);
  r.ms.visibility = msSince(t0);
  if (options.progress) options.progress("style", 0.95);
  t0 = std::chrono::steady_clock::now();
  r.drawing = drawStrokes(r.pieces, strokes, strokeStyleFor(scene.style), scene.width, scene.height);
  r.ms.style = msSince(t0);
  r.strokes = std::move(strokes);
  return r;
}

}  // namespace silimp
