#include "render/render_scene.hpp"

#include <array>
#include <chrono>
#include <optional>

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
  std::array<int, 2> seeds = {fixed_.isoclines, fixed_.orthoclines};
  std::optional<ToneSeeds> tone;
  std::array<std::vector<int>, 2> toned;
  if (kept_) {
    strokes = generateStrokes(*prepared_, fixed_, view.camera.view());
  } else {
    // The view's own seeds, with headroom that thinToTone takes back.
    tone = toneSeeds(*prepared_, view, kToneHeadroom);
    FixedStrokes own = silimp::fixedStrokes(*prepared_, &*tone);
    seeds = {own.isoclines, own.orthoclines};
    toned = std::move(own.tonedSeeds);
    strokes = generateStrokes(*prepared_, std::move(own), view.camera.view());
  }
  double strokeMs = msSince(t0);
  report(options_, "visibility", 0.8);
  RenderResult r = splitStrokes(*prepared_, view, std::move(strokes), options_);
  if (tone) {
    const auto t1 = std::chrono::steady_clock::now();
    const std::array<int, 2> kept =
        thinToTone(*prepared_, *tone, toned, strokeStyleFor(*prepared_, view.camera.width(), view.camera.height()),
                   r.strokes, r.pieces);
    // A family whose count was given keeps it.
    for (int f = 0; f < 2; ++f)
      if (!toned[f].empty()) seeds[f] = kept[f];
    strokeMs += msSince(t1);
  }
  styleStrokes(*prepared_, view, r, options_);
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
