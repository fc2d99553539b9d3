// The options of `silimp render` for one picture, shared by `silimp batch`,
// whose jobs are each a render's options: how they are declared, laid over
// the scene's values, checked before any work, and how the picture (or plot)
// and its lines JSON are written.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "plot_output.hpp"
#include "render/render_scene.hpp"
#include "scene/scene.hpp"

namespace silimp::cli {

struct RenderCliOptions {
  std::string input, output, linesJson;
  std::optional<int> width, height;
  std::string camera;  // "", "orthographic" ("ortho"), "perspective" ("persp")
  std::string dir, eye, target, up, light;
  std::optional<double> fov, margin, viewHeight;
  std::string isoclineDirection;
  std::string densityCamera;  // JSON camera object whose view settles the tone's seed counts
  std::string kinds;
  bool noSilhouettes = false, noBoundaries = false, noCreases = false, noIsoclines = false, noOrthoclines = false;
  std::optional<int> isoclines, orthoclines, curvature, isoparametric;
  std::optional<double> suggestiveThreshold, ridgeThreshold;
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
  bool operator==(const RenderCliOptions&) const = default;
};

// Declares INPUT, -o and the view, style and output options (not --threads,
// --strict or --quiet, which the command adds)...
void addRenderOptions(CLI::App& sub, RenderCliOptions& o);
// ...of which these are the picture's own: size, view and style (the rest
// are INPUT, -o, --lines-json and the plot's).
void addPictureOptions(CLI::App& sub, RenderCliOptions& o);

// The options over the scene's values: the picture's size and camera
// (InputError unless the size is within 1 to 16384 pixels a side)...
ViewRequest viewOf(const RenderCliOptions& o, const Scene& scene);
// ...and the light and style, which a prepared scene depends on.
void applyStyleOptions(const RenderCliOptions& o, Scene& scene);
// With --density-camera, makes the renderer's fixed strokes with the seed
// counts that give the tone in that camera's view of width x height (an
// animation's first frame: SceneRenderer::keepDensityOf), unless the style
// gives the counts.
void settleDensity(const RenderCliOptions& o, SceneRenderer& renderer, int width, int height);
// The options that applyStyleOptions and the preparation read: two pictures
// whose options agree on these can share one prepared scene.
RenderCliOptions preparationOptions(RenderCliOptions o);

// InputError on a bad output name or plot option, before any work.
void checkOutputs(const RenderCliOptions& o);

// Writes the picture (or the plot) and, with --lines-json, the lines JSON:
// both or neither, each atomically. Returns the paths drawn.
std::size_t writeRenderOutputs(const RenderCliOptions& o, const SceneRenderer& renderer, const RenderResult& r);

}  // namespace silimp::cli
