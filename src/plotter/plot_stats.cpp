#include "plotter/plot_stats.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

#include "core/clock_text.hpp"

namespace silimp {
namespace {

double seconds(const LayerStats& s, const PlotSpeeds& v) {
  return s.downMm / v.downMmPerS + s.upMm / v.upMmPerS + static_cast<double>(s.paths) * v.liftSeconds;
}

nlohmann::json row(const LayerStats& s) {
  return {{"pen", s.pen},        {"pen_mm", s.penMm}, {"paths", s.paths},
          {"down_mm", s.downMm}, {"up_mm", s.upMm},   {"seconds", s.seconds}};
}

nlohmann::json stats(const PlotStats& p) {
  nlohmann::json layers = nlohmann::json::array();
  for (const LayerStats& s : p.layers) layers.push_back(row(s));
  nlohmann::json total = row(p.total);
  total.erase("pen");
  total.erase("pen_mm");
  return {{"layers", layers}, {"total", total}};
}

}  // namespace

PlotStats plotStats(const PenPlot& plot, const PlotSpeeds& speeds) {
  PlotStats r;
  for (const PenLayer& layer : plot.layers) {
    LayerStats s;
    s.pen = layer.pen.number;
    s.penMm = layer.pen.widthMm;
    s.paths = layer.paths.size();
    for (const PlotPath& p : layer.paths) s.downMm += pathLength(p);
    s.upMm = penUpTravel(layer.paths, Vec2::Zero());
    s.seconds = seconds(s, speeds);
    r.total.paths += s.paths;
    r.total.downMm += s.downMm;
    r.total.upMm += s.upMm;
    r.layers.push_back(s);
  }
  r.total.seconds = seconds(r.total, speeds);
  return r;
}

std::string formatPlotStats(const PlotStats& before, const PlotStats& after, const OptimisationReport& report) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-9s %21s %21s %21s %19s\n", "pen", "paths (lifts)", "pen down (m)", "pen up (m)",
                "time (h:mm:ss)");
  out += buf;
  auto line = [&](const std::string& name, const LayerStats& b, const LayerStats& a) {
    std::snprintf(buf, sizeof buf, "%-9s %9zu → %9zu %9.2f → %9.2f %9.2f → %9.2f %9s → %7s\n", name.c_str(), b.paths,
                  a.paths, b.downMm / 1000, a.downMm / 1000, b.upMm / 1000, a.upMm / 1000, clockText(b.seconds).c_str(),
                  clockText(a.seconds).c_str());
    out += buf;
  };
  for (std::size_t i = 0; i < after.layers.size(); ++i) {
    const LayerStats& a = after.layers[i];
    LayerStats b;
    for (const LayerStats& s : before.layers)
      if (s.pen == a.pen) b = s;
    char name[32];
    std::snprintf(name, sizeof name, "%d (%.2g mm)", a.pen, a.penMm);
    line(name, b, a);
  }
  line("total", before.total, after.total);
  std::snprintf(buf, sizeof buf, "removed %.2f m drawn twice (%d cuts) and %d specks (%.3f m); %d joins\n",
                report.removedMm / 1000, report.duplicateCuts, report.specks, report.speckMm / 1000, report.merges);
  out += buf;
  return out;
}

std::string plotStatsJson(const PlotStats& before, const PlotStats& after, const PlotSpeeds& speeds,
                          const OptimisationReport& report) {
  nlohmann::json j = {
      {"speeds",
       {{"down_mm_per_s", speeds.downMmPerS}, {"up_mm_per_s", speeds.upMmPerS}, {"lift_seconds", speeds.liftSeconds}}},
      {"before", stats(before)},
      {"after", stats(after)},
      {"optimisation",
       {{"duplicate_mm", report.removedMm},
        {"duplicate_cuts", report.duplicateCuts},
        {"merges", report.merges},
        {"specks", report.specks},
        {"speck_mm", report.speckMm}}}};
  return j.dump(2) + "\n";
}

}  // namespace silimp
