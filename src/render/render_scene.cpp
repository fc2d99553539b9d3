#include "render/render_scene.hpp"

#include <chrono>

#include "strokes/generate.hpp"

namespace silimp {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

RenderResult renderScene(const Scene& scene, const RenderOptions& options) {
  auto report = [&](std::string_view stage, double f) {
    if (options.progress) options.progress(stage, f);
  };
  report("tessellation", 0.0);
  const SceneView view = prepareView(scene, options);
  report("importance", 0.15);
  auto t0 = std::chrono::steady_clock::now();
  const SceneImportance importance = computeImportance(scene, options.importance);
  const double impMs = msSince(t0);
  report("strokes", 0.35);
  t0 = std::chrono::steady_clock::now();
  std::vector<Stroke> strokes = generateStrokes(scene, importance, view.camera.view());
  const double strokeMs = msSince(t0);
  report("visibility", 0.8);
  RenderResult r = renderStrokes(scene, view, std::move(strokes), options);
  r.ms.importance = impMs;
  r.ms.strokes = strokeMs;
  report("done", 1.0);
  return r;
}

}  // namespace silimp
