#include "plot_readers.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "render/xml_check.hpp"

namespace silimp::test {
namespace {

double mm(const std::string& v) {
  if (v.size() < 3 || v.compare(v.size() - 2, 2, "mm") != 0) throw std::runtime_error("size not in mm: " + v);
  return std::stod(v.substr(0, v.size() - 2));
}

}  // namespace

PlotFile readSvgPlot(const std::string& text) {
  const XmlElement svg = parseXml(text);
  if (svg.name != "svg") throw std::runtime_error("root is not svg");
  PlotFile f;
  f.widthMm = mm(svg.attr("width"));
  f.heightMm = mm(svg.attr("height"));
  double x0, y0, w, h;
  if (std::sscanf(svg.attr("viewBox").c_str(), "%lf %lf %lf %lf", &x0, &y0, &w, &h) != 4 || x0 != 0 || y0 != 0 ||
      std::abs(w - f.widthMm) > 1e-9 || std::abs(h - f.heightMm) > 1e-9)
    throw std::runtime_error("viewBox is not the page in mm: " + svg.attr("viewBox"));
  for (const XmlElement& g : svg.children) {
    if (g.name != "g") throw std::runtime_error("unexpected element " + g.name);
    PlotLayer layer;
    const std::string id = g.attr("id");
    if (id.rfind("pen", 0) != 0) throw std::runtime_error("layer id " + id);
    layer.pen = std::stoi(id.substr(3));
    layer.label = g.attr("inkscape:label");
    layer.groupmode = g.attr("inkscape:groupmode");
    layer.stroke = g.attr("stroke");
    layer.strokeWidth = std::stod(g.attr("stroke-width"));
    for (const XmlElement& p : g.children) {
      if (p.name != "path") throw std::runtime_error("unexpected element " + p.name);
      const PathData d = parsePathData(p.attr("d"));
      if (d.closed || d.points.size() < 2) throw std::runtime_error("bad path " + p.attr("d"));
      layer.paths.push_back(d.points);
    }
    f.layers.push_back(std::move(layer));
  }
  return f;
}

HpglPlot readHpgl(const std::string& text, double pageHeightMm) {
  HpglPlot r;
  int pen = 0;
  bool down = false;
  Vec2 at(0, 0);
  Polyline cur;
  auto flush = [&] {
    if (cur.size() >= 2) r.byPen[pen].push_back(cur);
    cur.clear();
  };
  std::size_t i = 0, count = 0;
  std::string last;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    const std::size_t end = text.find(';', i);
    if (end == std::string::npos) throw std::runtime_error("instruction without ';' at " + std::to_string(i));
    const std::string ins = text.substr(i, end - i);
    i = end + 1;
    if (ins.size() < 2) throw std::runtime_error("short instruction \"" + ins + "\"");
    const std::string op = ins.substr(0, 2), args = ins.substr(2);
    std::vector<long> nums;
    for (std::size_t k = 0; k < args.size();) {
      char* stop = nullptr;
      const long v = std::strtol(args.c_str() + k, &stop, 10);
      if (stop == args.c_str() + k) throw std::runtime_error("bad number in \"" + ins + "\"");
      nums.push_back(v);
      k = stop - args.c_str();
      if (k < args.size() && args[k] != ',') throw std::runtime_error("bad separator in \"" + ins + "\"");
      if (k < args.size()) ++k;
    }
    if (count++ == 0) r.initialised = op == "IN";
    if (op == "IN") continue;
    if (op == "SP") {
      if (nums.size() != 1) throw std::runtime_error("SP takes one number");
      flush();
      pen = static_cast<int>(nums[0]);
    } else if (op == "PU" || op == "PD") {
      if (nums.size() % 2) throw std::runtime_error("odd coordinate count in \"" + ins + "\"");
      const bool d = op == "PD";
      if (!d) flush();
      if (d && !down) cur = {at};
      down = d;
      for (std::size_t k = 0; k < nums.size(); k += 2) {
        at = Vec2(nums[k] / 40.0, pageHeightMm - nums[k + 1] / 40.0);
        if (down) cur.push_back(at);
      }
    } else {
      throw std::runtime_error("unknown instruction \"" + ins + "\"");
    }
    last = ins;
  }
  flush();
  r.parked = last == "SP0" && !down;
  return r;
}

void SegmentIndex::add(const Polyline& p) {
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const int id = static_cast<int>(segments_.size());
    segments_.emplace_back(p[i], p[i + 1]);
    const Vec2 lo = p[i].cwiseMin(p[i + 1]).array() - cell_, hi = p[i].cwiseMax(p[i + 1]).array() + cell_;
    for (long long a = std::llround(std::floor(lo.x() / cell_)); a <= std::llround(std::floor(hi.x() / cell_)); ++a)
      for (long long b = std::llround(std::floor(lo.y() / cell_)); b <= std::llround(std::floor(hi.y() / cell_));
           ++b)
        cells_[key(a, b)].push_back(id);
  }
}

double SegmentIndex::distance(const Vec2& q) const {
  const auto it = cells_.find(key(std::llround(std::floor(q.x() / cell_)), std::llround(std::floor(q.y() / cell_))));
  double best = std::numeric_limits<double>::infinity();
  if (it == cells_.end()) return best;
  for (int id : it->second) {
    const auto& [a, b] = segments_[id];
    const Vec2 d = b - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - q).norm());
  }
  return best < cell_ ? best : std::numeric_limits<double>::infinity();
}

std::vector<Vec2> samplePolyline(const Polyline& p, double step) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((p[i + 1] - p[i]).norm() / step)));
    for (int k = 0; k < n; ++k) out.push_back(p[i] + (double(k) / n) * (p[i + 1] - p[i]));
  }
  if (!p.empty()) out.push_back(p.back());
  return out;
}

double polylineLength(const Polyline& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

}  // namespace silimp::test
