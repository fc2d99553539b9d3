#include "plotter/plot_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/path_names.hpp"
#include "render/svg_writer.hpp"

namespace silimp {
namespace {

constexpr double kHpglUnitsPerMm = 40.0;
constexpr int kHpglPointsPerCommand = 32;  // small plotter buffers take short commands

// Millimetres to 1 µm, without trailing zeros.
void number(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::abs(v) < 5e-4 ? 0.0 : v);
  std::string s = buf;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  out += s;
}

}  // namespace

PlotFormat plotFormatOf(const std::string& path) {
  const std::string e = lowerExtension(path);
  if (e == ".svg") return PlotFormat::Svg;
  if (e == ".hpgl" || e == ".plt" || e == ".hpg") return PlotFormat::Hpgl;
  throw InputError(path + ": a plot is written as .svg or .hpgl (.plt), not \"" + e + "\"");
}

std::string plotSvg(const PenPlot& plot) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                    "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"";
  number(out, plot.widthMm);
  out += "mm\" height=\"";
  number(out, plot.heightMm);
  out += "mm\" viewBox=\"0 0 ";
  number(out, plot.widthMm);
  out += ' ';
  number(out, plot.heightMm);
  out += "\">\n";
  for (const PenLayer& layer : plot.layers) {
    // A pen with nothing to draw gets no layer.
    if (std::none_of(layer.paths.begin(), layer.paths.end(), [](const PlotPath& p) { return p.size() >= 2; })) continue;
    const Pen& pen = layer.pen;
    const std::string n = std::to_string(pen.number);
    out += "<g id=\"pen" + n + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + n + " pen ";
    number(out, pen.widthMm);
    out += " mm\" fill=\"none\" stroke=\"" + svgColour(pen.color) + "\" stroke-width=\"";
    number(out, pen.widthMm);
    out += "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    for (const PlotPath& p : layer.paths) {
      if (p.size() < 2) continue;
      out += "<path d=\"M";
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (i == 1) out += " L";
        out += ' ';
        number(out, p[i].x());
        out += ',';
        number(out, p[i].y());
      }
      out += "\"/>\n";
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

std::string plotHpgl(const PenPlot& plot) {
  std::string out = "IN;";
  auto point = [&](const Vec2& p) {
    const long x = std::lround(p.x() * kHpglUnitsPerMm);
    const long y = std::lround((plot.heightMm - p.y()) * kHpglUnitsPerMm);
    out += std::to_string(x) + ',' + std::to_string(y);
  };
  for (const PenLayer& layer : plot.layers) {
    out += "SP" + std::to_string(layer.pen.number) + ";\n";
    for (const PlotPath& p : layer.paths) {
      if (p.size() < 2) continue;
      out += "PU";
      point(p.front());
      out += ';';
      for (std::size_t i = 1; i < p.size(); ++i) {
        out += (i - 1) % kHpglPointsPerCommand == 0 ? (i > 1 ? ";PD" : "PD") : ",";
        point(p[i]);
      }
      out += ";\n";
    }
  }
  out += "PU;SP0;\n";
  return out;
}

void writePlot(const std::string& path, const PenPlot& plot) {
  const PlotFormat f = plotFormatOf(path);
  writeFileAtomically(path, f == PlotFormat::Svg ? plotSvg(plot) : plotHpgl(plot));
}

}  // namespace silimp
