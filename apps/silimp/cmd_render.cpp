// `silimp render INPUT -o OUT.svg|.pdf|.png`: the line drawing (paper §3
// Algorithm 1 and §4, Fig. 12) of a scene JSON or a single geometry file,
// with automatic camera and defaults; options override the scene's values.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/cad_model.hpp"
#include "io/load.hpp"
#include "plot_output.hpp"
#include "render/cairo_output.hpp"
#include "render/lines_json.hpp"
#include "render/render_scene.hpp"
#include "scene/colour.hpp"
#include "scene/style_preset.hpp"

namespace silimp::cli {
namespace {

struct RenderCliOptions {
  std::string input, output, linesJson;
  std::optional<int> width, height;
  std::string camera;  // "", "orthographic" ("ortho"), "perspective" ("persp")
  std::string dir, eye, target, up, light;
  std::optional<double> fov, margin;
  std::string kinds;
  bool noSilhouettes = false, noBoundaries = false, noCreases = false, noIsoclines = false, noOrthoclines = false;
  std::optional<int> isoclines, orthoclines, curvature, isoparametric;
  std::optional<double> length, threshold, lineWidth, silhouetteWidth, tone, jitter, normalSmoothing;
  std::string style;  // a preset (scene/style_preset.hpp)
  bool absoluteLength = false;
  bool strict = false;
  std::optional<std::uint64_t> seed;
  std::string hidden;
  std::string background, colorSource;
  std::vector<std::string> kindColors;  // KIND=#rrggbb
  int scale = 2;
  PlotCliOptions plot;
  CommonOptions common;
};

Vec3 parseVec3(const std::string& text, const char* option) {
  std::istringstream in(text);
  double v[3];
  char comma;
  if (!(in >> v[0] >> comma) || comma != ',' || !(in >> v[1] >> comma) || comma != ',' || !(in >> v[2]))
    throw InputError(std::string(option) + ": expected three numbers x,y,z, got \"" + text + "\"");
  std::string rest;
  if (in >> rest) throw InputError(std::string(option) + ": expected three numbers x,y,z, got \"" + text + "\"");
  const Vec3 r(v[0], v[1], v[2]);
  if (!r.allFinite()) throw InputError(std::string(option) + ": coordinates must be finite");
  return r;
}

// Default seed counts for kinds named in --kinds whose count is 0.
constexpr int kDefaultCurvature = 2000, kDefaultIsoparametric = 400;

void applyKinds(const std::string& list, Style& s) {
  std::map<std::string, bool> on{{"silhouette", false},   {"boundary", false},   {"crease", false},
                                 {"isocline", false},     {"orthocline", false}, {"curvature", false},
                                 {"isoparametric", false}};
  std::istringstream in(list);
  std::string k;
  while (std::getline(in, k, ',')) {
    if (k.empty()) continue;
    auto it = on.find(k);
    if (it == on.end())
      throw InputError("--kinds: unknown stroke kind \"" + k +
                       "\" (expected silhouette, boundary, crease, isocline, orthocline, curvature, isoparametric)");
    it->second = true;
  }
  s.silhouettes = on["silhouette"];
  s.boundaries = on["boundary"];
  s.creases = on["crease"];
  auto count = [](bool enabled, int current, int fallback) {
    return enabled ? (current != 0 ? current : fallback) : 0;
  };
  s.isoclines = count(on["isocline"], s.isoclines, Style::kFollowTone);
  s.orthoclines = count(on["orthocline"], s.orthoclines, Style::kFollowTone);
  s.curvatureLines = count(on["curvature"], s.curvatureLines, kDefaultCurvature);
  s.isoparametric = count(on["isoparametric"], s.isoparametric, kDefaultIsoparametric);
}

// Command-line values over the scene's.
void applyOptions(const RenderCliOptions& o, Scene& scene) {
  if (o.width) scene.width = *o.width;
  if (o.height) scene.height = *o.height;
  // One side alone: the other follows the framed scene (Camera::fittedSize).
  if (o.width && !o.height) scene.height = 0;
  if (o.height && !o.width) scene.width = 0;
  CameraSpec& c = scene.camera;
  if (o.camera == "orthographic" || o.camera == "ortho") c.projection = Projection::Orthographic;
  if (o.camera == "perspective" || o.camera == "persp") c.projection = Projection::Perspective;
  if (!o.dir.empty()) {
    c.direction = parseVec3(o.dir, "--dir");
    if (!(c.direction->norm() > 0.0)) throw InputError("--dir: view direction must not be zero");
  }
  if (!o.eye.empty()) c.eye = parseVec3(o.eye, "--eye");
  if (!o.target.empty()) c.target = parseVec3(o.target, "--target");
  if (!o.up.empty()) c.up = parseVec3(o.up, "--up");
  if (o.fov) c.fovDegrees = *o.fov;
  if (o.margin) c.margin = *o.margin;
  if (!o.light.empty()) {
    const Vec3 l = parseVec3(o.light, "--light");
    if (!(l.norm() > 0.0)) throw InputError("--light: direction must not be zero");
    if (scene.lights.empty()) scene.lights.push_back(Light{});
    scene.lights[0].direction = l.normalized();
  }
  Style& s = scene.style;
  if (!o.style.empty()) applyStylePreset(o.style, s);
  if (o.isoclines) s.isoclines = *o.isoclines;
  if (o.orthoclines) s.orthoclines = *o.orthoclines;
  if (o.curvature) s.curvatureLines = *o.curvature;
  if (o.isoparametric) s.isoparametric = *o.isoparametric;
  if (!o.kinds.empty()) applyKinds(o.kinds, s);
  if (o.noSilhouettes) s.silhouettes = false;
  if (o.noBoundaries) s.boundaries = false;
  if (o.noCreases) s.creases = false;
  if (o.noIsoclines) s.isoclines = 0;
  if (o.noOrthoclines) s.orthoclines = 0;
  if (o.length) {
    s.strokeLength = *o.length;
    s.lengthAbsolute = o.absoluteLength;
  }
  if (o.threshold) s.threshold = *o.threshold;
  if (o.tone) s.tone = *o.tone;
  if (o.jitter) s.jitter = *o.jitter;
  if (o.normalSmoothing) s.normalSmoothing = *o.normalSmoothing;
  if (o.lineWidth) s.lineWidth = *o.lineWidth;
  if (o.silhouetteWidth) s.silhouetteWidth = *o.silhouetteWidth;
  if (o.seed) s.seed = *o.seed;
  if (o.hidden == "drop") s.hidden = HiddenStyle::Drop;
  if (o.hidden == "dashed") s.hidden = HiddenStyle::Dashed;
  if (o.background == "none") {
    s.clearBackground = true;
  } else if (!o.background.empty()) {
    const std::optional<Vec3> c = parseColour(o.background);
    if (!c) throw InputError("--background: expected #rrggbb or none, got \"" + o.background + "\"");
    s.background = *c;
    s.clearBackground = false;
  }
  for (const std::string& spec : o.kindColors) {
    const std::size_t eq = spec.find('=');
    const std::optional<StrokeKind> k = strokeKindNamed(std::string_view(spec).substr(0, eq));
    const std::optional<Vec3> c = eq == std::string::npos ? std::nullopt : parseColour(spec.substr(eq + 1));
    if (!k || !c)
      throw InputError("--color: expected KIND=#rrggbb (KIND: " + strokeKindNames() + "), got \"" + spec + "\"");
    s.kindColors[static_cast<int>(*k)] = *c;
  }
  if (o.colorSource == "ink") s.colors = ColorSource::Ink;
  if (o.colorSource == "file") s.colors = ColorSource::File;
}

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
  // Fail on a bad extension or plot option before any work.
  const bool plot = isPlotOutput(o.plot, o.output);
  if (plot)
    checkPlotOptions(o.plot, o.output);
  else
    pictureFormatOf(o.output);
  if (!o.linesJson.empty() && sameFile(o.output, o.linesJson))
    throw InputError(o.linesJson + ": --lines-json names the picture's own file (-o); give it another name");
  ThreadLimit threads(o.common.threads);
  Scene scene = loadScene(o.input);
  const bool partial = !reportReadingLosses(scene, o.strict).empty();
  applyOptions(o, scene);
  if (scene.width < 0 || scene.height < 0 || (scene.width == 0 && scene.height == 0) || scene.width > 16384 ||
      scene.height > 16384)
    throw InputError("picture size must be between 1x1 and 16384x16384 pixels");

  std::size_t skipped = 0;  // faces of the input missing from the drawing
  for (const SceneObject& obj : scene.objects)
    for (const std::string& w : obj.warnings) skipped += isSkippedFaceWarning(w);

  ProgressBar bar(!o.common.quiet && ::isatty(STDERR_FILENO));
  RenderOptions ro;
  ro.bufferScale = o.scale;
  ro.drawing = !plot;  // the plot is made from the visible pieces
  ro.progress = [&bar](std::string_view stage, double f) { bar(stage, f); };
  const SceneRenderer renderer(std::move(scene), ro);
  RenderResult r = renderer.render();
  r.ms.importance += renderer.preparation().importance;
  r.ms.strokes += renderer.preparation().strokes;
  bar("writing", 1.0);
  std::size_t paths = r.drawing.pathCount();
  auto write = [&] {
    if (plot)
      paths = writePlotOutput(o.plot, o.output, r, renderer.prepared().scene().style);
    else
      writeDrawing(r.drawing, o.output);
  };
  if (o.linesJson.empty()) {
    write();
  } else {
    // Both files or neither: the lines JSON goes to its temporary first (a
    // bad path fails before the picture is written) and is renamed only
    // once the picture is in place.
    writeAtomically(o.linesJson, [&](const std::string& tmp) {
      std::ofstream out(tmp, std::ios::binary);
      if (!out) throw InputError(o.linesJson + ": cannot open for writing (" + std::strerror(errno) + ")");
      out << linesJson(r.camera, renderer.prepared(), r.strokes, r.pieces);
      out.close();
      if (!out) throw InputError(o.linesJson + ": write failed");
      write();
    });
  }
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
      sub.add_option("INPUT", o->input, "Scene JSON, or a STEP, IGES, IRIT (.itd), surface JSON, mesh or teapot file")
          ->required();
      sub.add_option("-o,--output", o->output,
                     "Picture to write: .svg, .pdf or .png (by extension); with --plot .svg or .hpgl")
          ->required();
      sub.add_option("--width", o->width,
                     "Picture width in pixels (scene: output.width); alone, the height follows the framed scene")
          ->check(numberIn(16, 16384));
      sub.add_option("--height", o->height,
                     "Picture height in pixels (scene: output.height); alone, the width follows the framed scene")
          ->check(numberIn(16, 16384));
      // The scene JSON's words, and their short forms.
      sub.add_option("--camera", o->camera, "Projection: orthographic (ortho) or perspective (persp)")
          ->check(CLI::IsMember({"orthographic", "perspective", "ortho", "persp"}));
      sub.add_option("--dir", o->dir, "View direction x,y,z (into the scene; orthographic)");
      sub.add_option("--eye", o->eye, "Eye position x,y,z");
      sub.add_option("--target", o->target, "Point looked at x,y,z");
      sub.add_option("--up", o->up, "Up direction x,y,z");
      sub.add_option("--fov", o->fov, "Vertical field of view in degrees (perspective)")->check(numberIn(1.0, 170.0));
      sub.add_option("--margin", o->margin, "Automatic framing: fraction of the frame left empty")
          ->check(numberIn(0.0, 0.45));
      sub.add_option("--light", o->light, "Direction towards the (first) light x,y,z");
      sub.add_option("--kinds", o->kinds,
                     "Stroke kinds to draw, comma-separated: silhouette, boundary, crease, isocline, orthocline, "
                     "curvature, isoparametric (the others are off)");
      sub.add_flag("--no-silhouettes", o->noSilhouettes, "No silhouette lines");
      sub.add_flag("--no-boundaries", o->noBoundaries, "No boundary lines");
      sub.add_flag("--no-creases", o->noCreases, "No crease lines");
      sub.add_flag("--no-isoclines", o->noIsoclines, "No importance strokes");
      sub.add_flag("--no-orthoclines", o->noOrthoclines, "No shading strokes");
      sub.add_option("--isoclines", o->isoclines,
                     "Importance strokes (seed count; default: as many as give the tone in this picture)")
          ->check(numberIn(0, 10000000));
      sub.add_option("--orthoclines", o->orthoclines,
                     "Shading strokes (seed count; default: as many as give the tone in this picture)")
          ->check(numberIn(0, 10000000));
      sub.add_option("--tone", o->tone,
                     "Share of each object's area on screen that its outlines and default-count strokes ink "
                     "(scene: style.tone; default 0.12)")
          ->check(numberIn(0.001, 1.0));
      sub.add_option("--curvature", o->curvature, "Strokes along lines of curvature (seed count)")
          ->check(numberIn(0, 10000000));
      sub.add_option("--isoparametric", o->isoparametric, "Iso-parametric strokes (count)")
          ->check(numberIn(0, 10000000));
      sub.add_option("--length", o->length, "Stroke length: fraction of the scene's diagonal (or absolute, see below)")
          ->check(positiveNumber());
      sub.add_flag("--absolute-length", o->absoluteLength, "--length is in scene units");
      sub.add_option("--threshold", o->threshold, "Importance threshold in [0, 1] for importance strokes")
          ->check(numberIn(0.0, 1.0));
      sub.add_option("--line-width", o->lineWidth, "Base stroke width in pixels")->check(numberIn(0.0, 100.0));
      sub.add_option("--silhouette-width", o->silhouetteWidth, "Silhouette width in pixels")
          ->check(numberIn(0.0, 100.0));
      sub.add_option("--seed", o->seed, "Random seed (same seed, same picture)")->check(seedNumber());
      sub.add_option("--hidden", o->hidden, "Hidden lines: drop, or dashed (grey dashes)")
          ->check(CLI::IsMember({"drop", "dashed"}));
      sub.add_option("--style", o->style,
                     "Named style, which the other options override: illustration (the paper's look, the default), "
                     "technical (outlines, creases, hatched flat faces, hidden lines dashed) or sketch (looser, "
                     "wobbling lines) (scene: style.preset)")
          ->check(CLI::IsMember({"illustration", "technical", "sketch"}));
      sub.add_option("--jitter", o->jitter,
                     "Lines wobble across by up to this many pixels, keyed to each stroke "
                     "(scene: style.jitter; the sketch style: 1.2)")
          ->check(numberIn(0.0, 100.0));
      sub.add_option("--smooth-normals", o->normalSmoothing,
                     "Meshes: filter the normals over this many edge lengths, keeping creases, before importance "
                     "and strokes, so scan noise draws no small loops; 0: as they are (scene: style.normal_smoothing; "
                     "default 3)")
          ->check(numberIn(0.0, 10.0));
      sub.add_option("--background", o->background,
                     "Background colour #rrggbb, or none (transparent PNG; no background "
                     "in SVG and PDF) (scene: style.background)");
      sub.add_option("--color", o->kindColors,
                     "KIND=#rrggbb: the colour of one kind of line (repeatable; scene: "
                     "style.colors)");
      sub.add_option("--colors", o->colorSource,
                     "Line colours: ink (each kind's), or file (the faces' colours from "
                     "STEP/IGES and objects[].color, else ink) (scene: style.color_source)")
          ->check(CLI::IsMember({"ink", "file"}));
      sub.add_option("--lines-json", o->linesJson, "Also write the visible strokes as JSON (docs/rendering.md)");
      sub.add_option("--buffer-scale", o->scale, "Depth buffer resolution over the picture's")->check(numberIn(1, 4));
      addPlotOptions(sub, o->plot);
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
