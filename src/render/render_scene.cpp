#include "render/render_scene.hpp"

#include <chrono>

#include "render/seed_density.hpp"

namespace silimp {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void report(const RenderOptions& o, std::string_view stage, double f) {
  if (o.progress) o.progress(stage, f);
}

// The progress of a whole render: preparation up to kPrepared, the view after.
constexpr double kPrepared = 0.35;

}  // namespace

SceneRenderer::SceneRenderer(Scene scene, const RenderOptions& options) : options_(options) {
  report(options_, "importance", 0.0);
  auto t0 = std::chrono::steady_clock::now();
  PrepareOptions po;
  po.importance = options.importance;
  po.importance.normalSmoothing = scene.style.normalSmoothing;
  prepared_ = std::make_shared<const PreparedScene>(std::move(scene), po);
  prepareMs_.importance = msSince(t0);
  report(options_, "strokes", 0.2);
  if (prepared_->scene().style.followsTone()) return;
  t0 = std::chrono::steady_clock::now();
  fixed_ = silimp::fixedStrokes(*prepared_);
  kept_ = true;
  prepareMs_.strokes = msSince(t0);
}

SceneRenderer::SceneRenderer(std::shared_ptr<const PreparedScene> prepared, const RenderOptions& options)
    : options_(options), prepared_(std::move(prepared)) {
  if (prepared_->scene().style.followsTone()) return;
  const auto t0 = std::chrono::steady_clock::now();
  fixed_ = silimp::fixedStrokes(*prepared_);
  kept_ = true;
  prepareMs_.strokes = msSince(t0);
}

void SceneRenderer::keepDensityOf(const ViewRequest& request) {
  const SceneView view = prepareView(*prepared_, request, options_);
  const auto t0 = std::chrono::steady_clock::now();
  const ToneSeeds tone = toneSeeds(*prepared_, view);
  fixed_ = silimp::fixedStrokes(*prepared_, &tone);
  kept_ = true;
  prepareMs_.strokes = msSince(t0);
}

RenderResult SceneRenderer::render() const {
  const Scene& s = prepared_->scene();
  return render(ViewRequest{s.camera, s.width, s.height});
}

RenderResult SceneRenderer::render(const ViewRequest& request) const {
  report(options_, "tessellation", kPrepared);
  const SceneView view = prepareView(*prepared_, request, options_);
  report(options_, "strokes", kPrepared + 0.1);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Stroke> strokes;
  int seeds[2] = {fixed_.isoclines, fixed_.orthoclines};
  if (kept_) {
    strokes = generateStrokes(*prepared_, fixed_, view.camera.view());
  } else {
    const ToneSeeds tone = toneSeeds(*prepared_, view);
    FixedStrokes own = silimp::fixedStrokes(*prepared_, &tone);
    seeds[0] = own.isoclines;
    seeds[1] = own.orthoclines;
    strokes = generateStrokes(*prepared_, std::move(own), view.camera.view());
  }
  const double strokeMs = msSince(t0);
  report(options_, "visibility", 0.8);
  RenderResult r = renderStrokes(*prepared_, view, std::move(strokes), options_);
  r.ms.strokes = strokeMs;
  r.isoclineSeeds = seeds[0];
  r.orthoclineSeeds = seeds[1];
  report(options_, "done", 1.0);
  return r;
}

RenderResult renderScene(const Scene& scene, const RenderOptions& options) {
  const SceneRenderer renderer(scene, options);
  RenderResult r = renderer.render();
  r.ms.importance += renderer.preparation().importance;
  r.ms.strokes += renderer.preparation().strokes;
  return r;
}

}  // namespace silimp
