// `silimp render --plot`: the options of plot-ready output (page, pens,
// optimisation, report) and the step from a render to the plot file
// (docs/plotting.md).
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "render/render_scene.hpp"

namespace silimp::cli {

struct PlotCliOptions {
  bool plot = false;
  std::string page = "a4", orientation = "auto";
  double marginMm = 15.0;
  std::vector<std::string> pens;
  std::string penMap;
  double simplifyMm = 0.02, duplicateMm = 0.1;
  std::optional<double> mergeMm;      // unset: each pen's width
  std::optional<double> minLengthMm;  // unset: each pen's width
  double cutLengthMm = 0.0;           // 0: every duplicate stretch cut
  bool noOptimise = false;
  bool stats = false;
  std::string statsJson;
  double downSpeed = 40.0, upSpeed = 120.0, liftSeconds = 0.2;
  bool operator==(const PlotCliOptions&) const = default;
};

void addPlotOptions(CLI::App& sub, PlotCliOptions& o);

// Whether this output is a plot: --plot, or a plotter-only extension (.hpgl).
bool isPlotOutput(const PlotCliOptions& o, const std::string& output);

// Checks the options before any work: InputError on a bad page, pen, map or
// output name.
void checkPlotOptions(const PlotCliOptions& o, const std::string& output);

// The render as a plot file at `output` (atomically), with the report on
// stdout and in --plot-stats-json. Returns the paths written.
std::size_t writePlotOutput(const PlotCliOptions& o, const std::string& output, const RenderResult& r,
                            const Style& style);

}  // namespace silimp::cli
