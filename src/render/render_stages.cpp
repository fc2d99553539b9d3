// prepareView and renderStrokes (render_scene.hpp): the per-view stages
// that need no strokes of their own. SceneRenderer and renderScene, which
// also call the importance and stroke stages, live in render_scene.cpp.
#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "render/front_view.hpp"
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

bool finite(const StrokeVertex& v) {
  return v.p.allFinite() && v.n.allFinite() && v.uv.allFinite() && v.mesh.bary.allFinite();
}

// x - x is 0 for a finite x and NaN otherwise, so one sum over the whole
// stroke says whether any coordinate is not finite (without a branch per value).
bool allFinite(const Stroke& s) {
  double acc = 0.0;
  for (const StrokeVertex& v : s.points)
    acc += (v.p - v.p).sum() + (v.n - v.n).sum() + (v.uv - v.uv).sum() + (v.mesh.bary - v.mesh.bary).sum();
  return acc == 0.0;
}

// Strokes enter visibility here: a non-finite vertex is an internal error
// (debug builds stop on it); in release the stroke is cut there into its
// finite runs, and the number of strokes cut is reported.
int cutAtNonFinite(std::vector<Stroke>& strokes) {
  std::vector<std::uint8_t> whole(strokes.size());
  parallelFor(strokes.size(), 256, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) whole[i] = allFinite(strokes[i]);
  });
  int cut = 0;
  std::vector<Stroke> extra;
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    if (whole[k]) continue;
    Stroke& s = strokes[k];
    ++cut;
    std::vector<StrokeVertex> all = std::move(s.points);
    s.points.clear();
    bool first = true;
    for (std::size_t i = 0; i < all.size();) {
      std::size_t j = i;
      while (j < all.size() && finite(all[j])) ++j;
      if (j > i) {
        Stroke piece{s.kind,
                     s.part,
                     {all.begin() + static_cast<std::ptrdiff_t>(i), all.begin() + static_cast<std::ptrdiff_t>(j)},
                     s.level,
                     std::nullopt,
                     0.0,
                     1.0,
                     s.seed};  // each piece its own line, of the same seed
        if (first)
          s = std::move(piece), first = false;
        else
          extra.push_back(std::move(piece));
      }
      i = j + 1;
    }
  }
  assert(cut == 0 && "a stroke with a non-finite vertex reached visibility");
  for (Stroke& s : extra) strokes.push_back(std::move(s));
  return cut;
}

}  // namespace

std::vector<std::span<const Vec3>> framingVertices(const PreparedScene& scene) {
  std::vector<std::span<const Vec3>> v(scene.partCount());
  for (const SurfacePart& p : scene.surfaces())
    if (p.framing) v[p.id.index] = p.framing->positions;
  for (const MeshPart& m : scene.meshes()) v[m.id.index] = m.data.mesh->positions;
  return v;
}

SceneView prepareView(const PreparedScene& scene, const ViewRequest& request, const RenderOptions& options) {
  if (!(options.tessellationPixels > 0.0)) throw InputError("render: tessellation tolerance must be positive");
  if (!(options.sampleSpacing > 0.0 && options.sampleSpacing <= 4.0))
    throw InputError("render: sample spacing must be in (0, 4] buffer pixels");
  const double diag = scene.diagonal();
  if (!(diag > 0.0) || !std::isfinite(diag)) throw InputError("render: the scene has no geometry to draw");
  auto t0 = std::chrono::steady_clock::now();
  // The framing vertices lie on the surfaces, so the frame is right up to
  // their chord error; the fine pass corrects it. Each face is tessellated
  // for the pixel size at its nearest point.
  const CameraSpec spec = viewSpecFor(scene, request.camera);
  const std::vector<std::span<const Vec3>> framing = framingVertices(scene);
  const auto [width, height] = Camera::fittedSize(spec, framing, request.width, request.height);
  const Camera coarse = Camera::frame(spec, framing, width, height);
  std::vector<double> tol(framing.size());
  for (std::size_t i = 0; i < tol.size(); ++i)
    tol[i] = std::max(options.tessellationPixels * finestPixel(coarse, framing[i]), 1e-6 * diag);
  SceneView v;
  v.tessellation = tessellateScene(scene, tol, options.opaque);
  v.camera = Camera::frame(spec, v.tessellation.vertices(), width, height);
  v.msTessellate = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  v.buffer = std::make_shared<const DepthBuffer>(v.tessellation, v.camera, options.bufferScale);
  v.msDepth = msSince(t0);
  return v;
}

RenderResult splitStrokes(const PreparedScene& scene, const SceneView& view, std::vector<Stroke> strokes,
                          const RenderOptions& options) {
  const Style& style = scene.scene().style;
  RenderResult r;
  r.camera = view.camera;
  r.triangles = view.tessellation.triangleCount();
  r.ms.tessellate = view.msTessellate;
  r.ms.depth = view.msDepth;
  r.strokesCut = cutAtNonFinite(strokes);
  const auto t0 = std::chrono::steady_clock::now();
  VisibilityOptions vo;
  vo.spacing = options.sampleSpacing;
  vo.keepHidden = style.hidden == HiddenStyle::Dashed;
  r.pieces = splitByVisibility(strokes, scene, *view.buffer, vo);
  r.ms.visibility = msSince(t0);
  r.strokes = std::move(strokes);
  return r;
}

void styleStrokes(const PreparedScene& scene, const SceneView& view, RenderResult& r, const RenderOptions& options) {
  if (!options.drawing) return;
  if (options.progress) options.progress("style", 0.95);
  const auto t0 = std::chrono::steady_clock::now();
  r.drawing = drawStrokes(r.pieces, r.strokes, strokeStyleFor(scene, view.camera.width(), view.camera.height()),
                          view.camera.width(), view.camera.height());
  r.ms.style = msSince(t0);
}

RenderResult renderStrokes(const PreparedScene& scene, const SceneView& view, std::vector<Stroke> strokes,
                           const RenderOptions& options) {
  RenderResult r = splitStrokes(scene, view, std::move(strokes), options);
  styleStrokes(scene, view, r, options);
  return r;
}

}  // namespace silimp
