// Log-log line plots drawn with Cairo (SVG, PDF or PNG): the convergence
// picture of `silimp compare --plot` (paper §2's Theorem 1 against §2.2's
// analytic importance). Plumbing, self-contained in this file pair.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace silimp {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  // points with x, y > 0 (others are skipped)
  bool dashed = false;
  int colour = -1;  // index into the palette; -1: the series' own index
};

struct LogLogPlot {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
  // A dotted reference line of this slope (e.g. -2: "order 2") through the
  // geometric middle of the data.
  std::optional<double> referenceSlope;
  std::string referenceLabel;
  int width = 760, height = 540;
};

// Format by extension (.svg, .pdf, .png). Written atomically; InputError
// for an unknown extension, no drawable point, or a failed write.
void writeLogLogPlot(const std::string& path, const LogLogPlot& plot);

}  // namespace silimp
