#include "render/svg_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.hpp"
#include "scene/colour.hpp"

namespace silimp {
namespace {

// Fixed-point number with at most `decimals` decimals, trailing zeros
// dropped ("12.5", "3", "-0.25").
void appendNumber(std::string& out, double x, int decimals = 2) {
  if (!std::isfinite(x)) x = 0.0;
  const double scale = std::pow(10.0, decimals);
  long long q = std::llround(x * scale);
  if (q == 0) {
    out += '0';
    return;
  }
  if (q < 0) {
    out += '-';
    q = -q;
  }
  const long long p = static_cast<long long>(scale);
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, q / p);
  out.append(buf, r.ptr);
  long long frac = q % p;
  if (frac) {
    int d = decimals;
    while (frac % 10 == 0) {
      frac /= 10;
      --d;
    }
    out += '.';
    char fb[32];
    auto fr = std::to_chars(fb, fb + sizeof fb, frac);
    for (int pad = d - static_cast<int>(fr.ptr - fb); pad > 0; --pad) out += '0';
    out.append(fb, fr.ptr);
  }
}

}  // namespace

std::string svgColour(const Rgb& c) { return colourText(Vec3(c.r, c.g, c.b)); }

std::string svgDocument(const Drawing& d) {
  std::string out;
  out.reserve(256 + d.pointCount() * 14);
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + std::to_string(d.width) +
         "\" height=\"" + std::to_string(d.height) + "\" viewBox=\"0 0 " + std::to_string(d.width) + " " +
         std::to_string(d.height) + "\">\n";
  if (!d.clearBackground)
    out += "<rect width=\"" + std::to_string(d.width) + "\" height=\"" + std::to_string(d.height) + "\" fill=\"" +
           svgColour(d.background) + "\"/>\n";
  for (const DrawGroup& g : d.groups) {
    // A kind that is off, or has nothing visible, writes no group.
    if (std::none_of(g.paths.begin(), g.paths.end(), [](const DrawPath& p) { return p.points.size() >= 2; })) continue;
    out += "<g id=\"" + g.id + "\"";
    if (g.filled) {
      out += " fill=\"" + svgColour(g.color) + "\" stroke=\"none\"";
    } else {
      out += " fill=\"none\" stroke=\"" + svgColour(g.color) + "\" stroke-width=\"";
      appendNumber(out, g.width, 3);
      out += "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
      if (!g.dash.empty()) {
        out += " stroke-dasharray=\"";
        for (std::size_t i = 0; i < g.dash.size(); ++i) {
          if (i) out += ' ';
          appendNumber(out, g.dash[i], 3);
        }
        out += "\"";
      }
    }
    out += ">\n";
    for (const DrawPath& p : g.paths) {
      if (p.points.size() < 2) continue;
      out += "<path d=\"M";
      for (std::size_t i = 0; i < p.points.size(); ++i) {
        if (i == 1) out += 'L';
        else if (i > 1) out += ' ';
        appendNumber(out, p.points[i].x());
        out += ' ';
        appendNumber(out, p.points[i].y());
      }
      if (g.filled) out += 'Z';
      out += '"';
      if (p.color) out += (g.filled ? " fill=\"" : " stroke=\"") + svgColour(*p.color) + '"';
      if (!g.filled && p.width > 0.0) {
        out += " stroke-width=\"";
        appendNumber(out, p.width, 3);
        out += '"';
      }
      out += "/>\n";
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

void writeSvg(const Drawing& drawing, const std::string& path) { writeFileAtomically(path, svgDocument(drawing)); }

}  // namespace silimp
