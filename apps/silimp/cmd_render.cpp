// `silimp render INPUT -o OUT.svg|.pdf|.png`: the line drawing (paper §3
// Algorithm 1 and §4, Fig. 12) of a scene JSON or a single geometry file,
// with automatic camera and defaults; options override the scene's values.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "commands.hpp"
#include "core/parallel.hpp"
#include "io/cad_model.hpp"
#include "io/load.hpp"
#include "render_options.hpp"

namespace silimp::cli {
namespace {

// One-line progress bar on stderr, redrawn in place.
class ProgressBar {
 public:
  explicit ProgressBar(bool on) : on_(on) {}
  ~ProgressBar() { finish(); }
  void operator()(std::string_view stage, double f) {
    if (!on_) return;
    const int width = 30, filled = static_cast<int>(f * width + 0.5);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %3d%% %-14.*s", bar.c_str(), static_cast<int>(f * 100 + 0.5),
                 static_cast<int>(stage.size()), stage.data());
    std::fflush(stderr);
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }

 private:
  bool on_;
  bool drawn_ = false;
};

int runRender(const RenderCliOptions& o) {
  checkOutputs(o);  // a bad extension or plot option fails before any work
  const bool plot = isPlotOutput(o.plot, o.output);
  ThreadLimit threads(o.common.threads);
  Scene scene = loadScene(o.input);
  const bool partial = !reportReadingLosses(scene, o.strict).empty();
  const ViewRequest view = viewOf(o, scene);
  applyStyleOptions(o, scene);

  std::size_t skipped = 0;  // faces of the input missing from the drawing
  for (const SceneObject& obj : scene.objects)
    for (const std::string& w : obj.warnings) skipped += isSkippedFaceWarning(w);

  ProgressBar bar(!o.common.quiet && ::isatty(STDERR_FILENO));
  RenderOptions ro;
  ro.bufferScale = o.scale;
  ro.drawing = !plot;  // the plot is made from the visible pieces
  ro.progress = [&bar](std::string_view stage, double f) { bar(stage, f); };
  SceneRenderer renderer(std::move(scene), ro);
  settleDensity(o, renderer, view.width, view.height);
  RenderResult r = renderer.render(view);
  r.ms.importance += renderer.preparation().importance;
  r.ms.strokes += renderer.preparation().strokes;
  bar("writing", 1.0);
  const std::size_t paths = writeRenderOutputs(o, renderer, r);
  bar.finish();
  if (!o.common.quiet) {
    std::size_t visible = 0;
    for (const StrokePiece& p : r.pieces) visible += p.visible;
    std::string missing =
        skipped == 0 ? "" : ", " + std::to_string(skipped) + (skipped == 1 ? " face skipped" : " faces skipped");
    if (partial) missing += ", input read only in part";
    if (r.strokesCut > 0)
      missing += ", " + std::to_string(r.strokesCut) + " strokes cut at non-finite points (an internal error)";
    std::fprintf(stderr,
                 "silimp: wrote %s (%dx%d): %zu strokes (%d importance and %d shading seeds), %zu visible pieces, "
                 "%zu paths%s; %.0f ms "
                 "(tessellation %.0f, depth %.0f, importance %.0f, strokes %.0f, visibility %.0f, style %.0f)\n",
                 o.output.c_str(), r.camera.width(), r.camera.height(), r.strokes.size(), r.isoclineSeeds,
                 r.orthoclineSeeds, visible, paths, missing.c_str(),
                 r.ms.tessellate + r.ms.depth + r.ms.importance + r.ms.strokes + r.ms.visibility + r.ms.style,
                 r.ms.tessellate, r.ms.depth, r.ms.importance, r.ms.strokes, r.ms.visibility, r.ms.style);
  }
  return kExitOk;
}

const CommandRegistration reg(
    30, "render", "Line drawing of a scene or geometry file as SVG, PDF or PNG (paper Fig. 12)", [](CLI::App& sub) {
      auto o = std::make_shared<RenderCliOptions>();
      addRenderOptions(sub, *o);
      addThreadsOption(sub, o->common);
      addStrictOption(sub, o->strict);
      sub.add_flag("--quiet", o->common.quiet, "No progress bar or summary on stderr (warnings still)");
      sub.footer(
          "Exit status: 0 success, 1 failure, 2 bad input (unreadable or invalid file, bad option value).\n"
          "The picture (and --lines-json) is written to a hidden temporary file beside it and renamed when\n"
          "complete: an interrupted or failed render leaves no partial output (see docs/cli.md).");
      return [o] { return runRender(*o); };
    });

}  // namespace
}  // namespace silimp::cli
