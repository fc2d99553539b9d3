#include "render_options.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/scene_json.hpp"
#include "render/cairo_output.hpp"
#include "render/lines_json.hpp"
#include "scene/colour.hpp"
#include "scene/style_preset.hpp"

namespace silimp::cli {
namespace {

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
  std::map<std::string, bool> on;
  for (int k = 0; k < kStrokeKindCount; ++k) on[std::string(strokeKindName(StrokeKind(k)))] = false;
  std::istringstream in(list);
  std::string k;
  while (std::getline(in, k, ',')) {
    if (k.empty()) continue;
    auto it = on.find(k);
    if (it == on.end())
      throw InputError("--kinds: unknown stroke kind \"" + k + "\" (expected " + strokeKindNames() + ")");
    it->second = true;
  }
  s.silhouettes = on["silhouette"];
  s.boundaries = on["boundary"];
  s.creases = on["crease"];
  s.suggestive = on["suggestive"];
  s.ridges = on["ridge"];
  s.valleys = on["valley"];
  auto count = [](bool enabled, int current, int fallback) {
    return enabled ? (current != 0 ? current : fallback) : 0;
  };
  s.isoclines = count(on["isocline"], s.isoclines, Style::kFollowTone);
  s.orthoclines = count(on["orthocline"], s.orthoclines, Style::kFollowTone);
  s.curvatureLines = count(on["curvature"], s.curvatureLines, kDefaultCurvature);
  s.isoparametric = count(on["isoparametric"], s.isoparametric, kDefaultIsoparametric);
}

}  // namespace

void addRenderOptions(CLI::App& sub, RenderCliOptions& o) {
  sub.add_option("INPUT", o.input, "Scene JSON, or a STEP, IGES, IRIT (.itd), surface JSON, mesh or teapot file")
      ->required();
  sub.add_option("-o,--output", o.output,
                 "Picture to write: .svg, .pdf or .png (by extension); with --plot .svg or .hpgl")
      ->required();
  addPictureOptions(sub, o);
  sub.add_option("--lines-json", o.linesJson, "Also write the visible strokes as JSON (docs/rendering.md)");
  addPlotOptions(sub, o.plot);
}

void addPictureOptions(CLI::App& sub, RenderCliOptions& o) {
  sub.add_option("--width", o.width,
                 "Picture width in pixels (scene: output.width); alone, the height follows the framed scene")
      ->check(numberIn(16, 16384));
  sub.add_option("--height", o.height,
                 "Picture height in pixels (scene: output.height); alone, the width follows the framed scene")
      ->check(numberIn(16, 16384));
  // The scene JSON's words, and their short forms.
  sub.add_option("--camera", o.camera, "Projection: orthographic (ortho) or perspective (persp)")
      ->check(CLI::IsMember({"orthographic", "perspective", "ortho", "persp"}));
  sub.add_option("--dir", o.dir, "View direction x,y,z (into the scene; orthographic)");
  sub.add_option("--eye", o.eye, "Eye position x,y,z");
  sub.add_option("--target", o.target, "Point looked at x,y,z");
  sub.add_option("--up", o.up, "Up direction x,y,z");
  sub.add_option("--fov", o.fov, "Vertical field of view in degrees (perspective)")->check(numberIn(1.0, 170.0));
  sub.add_option("--margin", o.margin, "Automatic framing: fraction of the frame left empty")
      ->check(numberIn(0.0, 0.45));
  sub.add_option("--view-height", o.viewHeight,
                 "Orthographic: the picture spans this height in scene units, instead of framing the scene "
                 "(scene: camera.view_height)")
      ->check(positiveNumber());
  sub.add_option("--isocline-direction", o.isoclineDirection,
                 "Importance strokes along isoclines of this fixed direction x,y,z (into the scene), made once "
                 "for every view, instead of the view's own (scene: style.isocline_direction)");
  sub.add_option("--density-camera", o.densityCamera,
                 "A camera as a scene's JSON \"camera\" object, whose view of this picture's size sets the seed "
                 "counts that follow the tone (silimp animate: its first frame)");
  // A later one wins: a frame's options from `animate --cameras` follow the animation's own.
  for (const char* name : {"--width", "--height", "--camera", "--dir", "--eye", "--target", "--up", "--fov", "--margin",
                           "--view-height", "--isocline-direction", "--density-camera"})
    sub.get_option(name)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sub.add_option("--light", o.light, "Direction towards the (first) light x,y,z");
  sub.add_option("--kinds", o.kinds,
                 "Stroke kinds to draw, comma-separated: " + strokeKindNames() + " (the others are off)");
  sub.add_flag("--no-silhouettes", o.noSilhouettes, "No silhouette lines");
  sub.add_flag("--no-boundaries", o.noBoundaries, "No boundary lines");
  sub.add_flag("--no-creases", o.noCreases, "No crease lines");
  sub.add_flag("--no-isoclines", o.noIsoclines, "No importance strokes");
  sub.add_flag("--no-orthoclines", o.noOrthoclines, "No shading strokes");
  sub.add_option("--isoclines", o.isoclines,
                 "Importance strokes (seed count; default: as many as give the tone in this picture)")
      ->check(numberIn(0, 10000000));
  sub.add_option("--orthoclines", o.orthoclines,
                 "Shading strokes (seed count; default: as many as give the tone in this picture)")
      ->check(numberIn(0, 10000000));
  sub.add_option("--tone", o.tone,
                 "Share of each object's area on screen that its outlines and default-count strokes ink "
                 "(scene: style.tone; default 0.12)")
      ->check(numberIn(0.001, 1.0));
  sub.add_option("--curvature", o.curvature, "Strokes along lines of curvature (seed count)")
      ->check(numberIn(0, 10000000));
  sub.add_option("--isoparametric", o.isoparametric, "Iso-parametric strokes (count)")->check(numberIn(0, 10000000));
  sub.add_option("--length", o.length, "Stroke length: fraction of the scene's diagonal (or absolute, see below)")
      ->check(positiveNumber());
  sub.add_flag("--absolute-length", o.absoluteLength, "--length is in scene units");
  sub.add_option("--threshold", o.threshold, "Importance threshold in [0, 1] for importance strokes")
      ->check(numberIn(0.0, 1.0));
  sub.add_option("--suggestive-threshold", o.suggestiveThreshold,
                 "Suggestive contours where D_w k_r / |w| is at least this (1/length^2, scene units)")
      ->check(numberIn(0.0, 1e300));
  sub.add_option("--ridge-threshold", o.ridgeThreshold,
                 "Ridges and valleys where the dominant curvature is at least this (1/length, scene units)")
      ->check(numberIn(0.0, 1e300));
  sub.add_option("--line-width", o.lineWidth, "Base stroke width in pixels")->check(numberIn(0.0, 100.0));
  sub.add_option("--silhouette-width", o.silhouetteWidth, "Silhouette width in pixels")->check(numberIn(0.0, 100.0));
  sub.add_option("--seed", o.seed, "Random seed (same seed, same picture)")->check(seedNumber());
  sub.add_option("--hidden", o.hidden, "Hidden lines: drop, or dashed (grey dashes)")
      ->check(CLI::IsMember({"drop", "dashed"}));
  sub.add_option("--style", o.style,
                 "Named style, which the other options override: illustration (the paper's look, the default), "
                 "technical (outlines, creases, hatched flat faces, hidden lines dashed) or sketch (looser, "
                 "wobbling lines) (scene: style.preset)")
      ->check(CLI::IsMember({"illustration", "technical", "sketch"}));
  sub.add_option("--jitter", o.jitter,
                 "Lines wobble across by up to this many pixels, keyed to each stroke "
                 "(scene: style.jitter; the sketch style: 1.2)")
      ->check(numberIn(0.0, 100.0));
  sub.add_option("--smooth-normals", o.normalSmoothing,
                 "Meshes: filter the normals over this many edge lengths, keeping creases, before importance "
                 "and strokes, so scan noise draws no small loops; 0: as they are (scene: style.normal_smoothing; "
                 "default 3)")
      ->check(numberIn(0.0, 10.0));
  sub.add_option("--background", o.background,
                 "Background colour #rrggbb, or none (transparent PNG; no background "
                 "in SVG and PDF) (scene: style.background)");
  sub.add_option("--color", o.kindColors,
                 "KIND=#rrggbb: the colour of one kind of line (repeatable; scene: "
                 "style.colors)");
  sub.add_option("--colors", o.colorSource,
                 "Line colours: ink (each kind's), or file (the faces' colours from "
                 "STEP/IGES and objects[].color, else ink) (scene: style.color_source)")
      ->check(CLI::IsMember({"ink", "file"}));
  sub.add_option("--buffer-scale", o.scale, "Depth buffer resolution over the picture's")->check(numberIn(1, 4));
}

ViewRequest viewOf(const RenderCliOptions& o, const Scene& scene) {
  ViewRequest view{scene.camera, scene.width, scene.height};
  if (o.width) view.width = *o.width;
  if (o.height) view.height = *o.height;
  // One side alone: the other follows the framed scene (Camera::fittedSize).
  if (o.width && !o.height) view.height = 0;
  if (o.height && !o.width) view.width = 0;
  if (view.width < 0 || view.height < 0 || (view.width == 0 && view.height == 0) || view.width > 16384 ||
      view.height > 16384)
    throw InputError("picture size must be between 1x1 and 16384x16384 pixels");
  CameraSpec& c = view.camera;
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
  if (o.viewHeight) c.viewHeight = *o.viewHeight;
  return view;
}

void applyStyleOptions(const RenderCliOptions& o, Scene& scene) {
  if (!o.light.empty()) {
    const Vec3 l = parseVec3(o.light, "--light");
    if (!(l.norm() > 0.0)) throw InputError("--light: direction must not be zero");
    if (scene.lights.empty()) scene.lights.push_back(Light{});
    scene.lights[0].direction = l.normalized();
  }
  Style& s = scene.style;
  if (!o.style.empty()) applyStylePreset(o.style, s);
  if (!o.isoclineDirection.empty()) {
    const Vec3 d = parseVec3(o.isoclineDirection, "--isocline-direction");
    if (!(d.norm() > 0.0)) throw InputError("--isocline-direction: direction must not be zero");
    s.isoclineDirection = d.normalized();
  }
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
  if (o.suggestiveThreshold) s.suggestiveThreshold = *o.suggestiveThreshold;
  if (o.ridgeThreshold) s.ridgeThreshold = *o.ridgeThreshold;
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

RenderCliOptions preparationOptions(RenderCliOptions o) {
  const RenderCliOptions none;
  o.output = none.output;
  o.linesJson = none.linesJson;
  o.width = none.width;
  o.height = none.height;
  o.camera = none.camera;
  o.dir = none.dir;
  o.eye = none.eye;
  o.target = none.target;
  o.up = none.up;
  o.fov = none.fov;
  o.margin = none.margin;
  o.viewHeight = none.viewHeight;
  o.plot = none.plot;
  o.common = none.common;
  o.strict = none.strict;
  return o;
}

void settleDensity(const RenderCliOptions& o, SceneRenderer& renderer, int width, int height) {
  if (o.densityCamera.empty() || renderer.keepsFixedStrokes()) return;
  ViewRequest view{CameraSpec{}, width, height};
  applyCameraJson(o.densityCamera, view.camera, "--density-camera");
  renderer.keepDensityOf(view);
}

void checkOutputs(const RenderCliOptions& o) {
  if (isPlotOutput(o.plot, o.output))
    checkPlotOptions(o.plot, o.output);
  else
    pictureFormatOf(o.output);
  if (!o.linesJson.empty() && sameFile(o.output, o.linesJson))
    throw InputError(o.linesJson + ": --lines-json names the picture's own file (-o); give it another name");
}

std::size_t writeRenderOutputs(const RenderCliOptions& o, const SceneRenderer& renderer, const RenderResult& r) {
  const bool plot = isPlotOutput(o.plot, o.output);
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
  return paths;
}

}  // namespace silimp::cli
