// Readers for the plot files written by silimp, independent of its writers:
// the SVG through the strict XML reader of the render tests, HPGL by its
// own small parser, and a spatial index of segments to measure how far ink
// lies from other ink. Plumbing for the plot tests.
#pragma once

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/vec.hpp"

namespace silimp::test {

using Polyline = std::vector<Vec2>;

struct PlotLayer {
  int pen = 0;
  std::string label, stroke, groupmode;
  double strokeWidth = 0;
  std::vector<Polyline> paths;
};

struct PlotFile {
  double widthMm = 0, heightMm = 0;
  std::vector<PlotLayer> layers;
};

// An SVG plot: size from width/height in mm (checked against the viewBox),
// one <g> per layer with absolute M/L paths. Throws on anything else.
PlotFile readSvgPlot(const std::string& text);

// HPGL pen-down polylines per pen, in millimetres with y down on a page of
// the given height. Throws on an unknown instruction or malformed number.
struct HpglPlot {
  std::map<int, std::vector<Polyline>> byPen;
  bool initialised = false, parked = false;  // IN first; PU and SP0 last
};
HpglPlot readHpgl(const std::string& text, double pageHeightMm);

// Segments in a uniform grid; distance from a point to the nearest one.
class SegmentIndex {
 public:
  explicit SegmentIndex(double cell) : cell_(cell) {}
  void add(const Polyline& p);
  // Distance to the nearest segment, if closer than the cell size; else +inf.
  double distance(const Vec2& q) const;

 private:
  long long key(long long i, long long j) const { return i * 1000003LL + j; }
  double cell_;
  std::vector<std::pair<Vec2, Vec2>> segments_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

// Points along a polyline at spacing <= step (vertices included).
std::vector<Vec2> samplePolyline(const Polyline& p, double step);

double polylineLength(const Polyline& p);

}  // namespace silimp::test
