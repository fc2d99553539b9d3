#include "plotter/pen_plot.hpp"

namespace silimp {

double pathLength(const PlotPath& path) {
  double s = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) s += (path[i] - path[i - 1]).norm();
  return s;
}

double penUpTravel(const std::vector<PlotPath>& paths, const Vec2& home) {
  double s = 0.0;
  Vec2 at = home;
  for (const PlotPath& p : paths) {
    if (p.empty()) continue;
    s += (p.front() - at).norm();
    at = p.back();
  }
  return s + (home - at).norm();
}

}  // namespace silimp
