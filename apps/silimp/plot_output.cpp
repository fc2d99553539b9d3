#include "plot_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "plotter/optimise.hpp"
#include "plotter/page.hpp"
#include "plotter/pen_passes.hpp"
#include "plotter/plot_files.hpp"
#include "plotter/plot_stats.hpp"

namespace silimp::cli {
namespace {

PenTable penTable(const PlotCliOptions& o) {
  PenTable pens = defaultPens();
  for (const std::string& spec : o.pens) setPen(pens, spec);
  if (!o.penMap.empty()) mapPens(pens, o.penMap);
  return pens;
}

PageSpec pageSpec(const PlotCliOptions& o) {
  PageSpec page = parsePage(o.page);
  page.orientation = o.orientation == "portrait"    ? Orientation::Portrait
                     : o.orientation == "landscape" ? Orientation::Landscape
                                                    : Orientation::Auto;
  page.marginMm = o.marginMm;
  return page;
}

}  // namespace

void addPlotOptions(CLI::App& sub, PlotCliOptions& o) {
  const std::string g = "Plot (pen plotters; docs/plotting.md)";
  sub.add_flag("--plot", o.plot, "Plot-ready output: a page in mm, one layer per pen, optimised paths (.svg or .hpgl)")
      ->group(g);
  sub.add_option("--page", o.page, "Page: a3, a4, a5, a6, letter, legal, tabloid, or WxHmm / WxHin")
      ->capture_default_str()
      ->group(g);
  sub.add_option("--orientation", o.orientation, "Page orientation: auto (as the picture), portrait or landscape")
      ->check(CLI::IsMember({"auto", "portrait", "landscape"}))
      ->capture_default_str()
      ->group(g);
  sub.add_option("--page-margin", o.marginMm, "Margin on every side, mm")
      ->check(numberIn(0.0, 1000.0))
      ->capture_default_str()
      ->group(g);
  sub.add_option("--pen", o.pens, "Define pen N: N:WIDTH[:#RRGGBB], width in mm (repeatable)")->group(g);
  sub.add_option("--pen-map", o.penMap,
                 "Pens per stroke kind: KIND=N,... (kinds as --kinds, and hidden); default: outlines 1, "
                 "importance strokes and feature lines 2, shading 3, hidden lines 4")
      ->group(g);
  sub.add_option("--plot-simplify", o.simplifyMm, "Simplification tolerance, mm")
      ->check(numberIn(0.0, 10.0))
      ->capture_default_str()
      ->group(g);
  sub.add_option("--duplicate-tolerance", o.duplicateMm,
                 "Ink within this of ink already drawn is removed, mm (0: keep)")
      ->check(numberIn(0.0, 10.0))
      ->capture_default_str()
      ->group(g);
  sub.add_option("--cut-length", o.cutLengthMm,
                 "Ink drawn twice in a path's middle is cut out only when longer than this, mm (default 0: "
                 "always; the length the pen draws in one lift time, 8 mm at the defaults, plots faster)")
      ->check(numberIn(0.0, 1000.0))
      ->group(g);
  sub.add_option("--merge-tolerance", o.mergeMm,
                 "Paths whose ends are this close are joined, mm (0: none; default: the pen's width)")
      ->check(numberIn(0.0, 10.0))
      ->group(g);
  sub.add_option("--min-length", o.minLengthMm,
                 "Paths still shorter than this after merging are dropped, mm (0: none; default: the pen's width)")
      ->check(numberIn(0.0, 10.0))
      ->group(g);
  sub.add_flag("--no-plot-optimise", o.noOptimise, "Keep the paths as drawn: no simplification, merging or ordering")
      ->group(g);
  sub.add_flag("--plot-stats", o.stats,
               "Print paths, pen-down and pen-up length and plot time per pen, before and after")
      ->group(g);
  sub.add_option("--plot-stats-json", o.statsJson, "Write the same report as JSON")->group(g);
  sub.add_option("--plot-speed", o.downSpeed, "Plot time estimate: drawing speed, mm/s")
      ->check(numberIn(0.1, 10000.0))
      ->capture_default_str()
      ->group(g);
  sub.add_option("--travel-speed", o.upSpeed, "Plot time estimate: pen-up speed, mm/s")
      ->check(numberIn(0.1, 10000.0))
      ->capture_default_str()
      ->group(g);
  sub.add_option("--lift-time", o.liftSeconds, "Plot time estimate: seconds per pen lift")
      ->check(numberIn(0.0, 60.0))
      ->capture_default_str()
      ->group(g);
}

bool isPlotOutput(const PlotCliOptions& o, const std::string& output) {
  if (o.plot) return true;
  try {
    return plotFormatOf(output) == PlotFormat::Hpgl;
  } catch (const InputError&) {
    return false;
  }
}

void checkPlotOptions(const PlotCliOptions& o, const std::string& output) {
  plotFormatOf(output);
  penTable(o);
  fitPage(pageSpec(o), 1, 1);
  if (!o.statsJson.empty() && sameFile(output, o.statsJson))
    throw InputError(o.statsJson + ": --plot-stats-json names the plot's own file (-o); give it another name");
}

std::size_t writePlotOutput(const PlotCliOptions& o, const std::string& output, const RenderResult& r,
                            const Style& style) {
  const PenTable pens = penTable(o);
  const PageFit fit = fitPage(pageSpec(o), r.camera.width(), r.camera.height());
  PenPlot plot = penPasses(r.pieces, r.strokes, strokeStyleFor(style), pens, fit, 2.0 * o.duplicateMm);
  const PlotSpeeds speeds{o.downSpeed, o.upSpeed, o.liftSeconds};
  const PlotStats before = plotStats(plot, speeds);
  OptimisationReport report;
  if (!o.noOptimise) {
    PlotOptimisation opt;
    opt.simplifyMm = o.simplifyMm;
    opt.duplicateMm = o.duplicateMm;
    opt.mergeMm = o.mergeMm.value_or(-1.0);
    opt.minLengthMm = o.minLengthMm.value_or(-1.0);
    // Every stretch drawn twice is cut by default (docs/plotting.md).
    opt.minCutMm = o.cutLengthMm;
    report = optimisePlot(plot, opt);
  }
  const PlotStats after = plotStats(plot, speeds);
  if (o.statsJson.empty()) {
    writePlot(output, plot);
  } else {
    // Both files or neither, as with --lines-json.
    writeAtomically(o.statsJson, [&](const std::string& tmp) {
      std::ofstream out(tmp, std::ios::binary);
      if (!out) throw InputError(o.statsJson + ": cannot open for writing (" + std::strerror(errno) + ")");
      out << plotStatsJson(before, after, speeds, report);
      out.close();
      if (!out) throw InputError(o.statsJson + ": write failed");
      writePlot(output, plot);
    });
  }
  if (o.stats) std::fputs(formatPlotStats(before, after, report).c_str(), stdout);
  return after.total.paths;
}

}  // namespace silimp::cli
