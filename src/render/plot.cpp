#include "render/plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.hpp"
#include "render/cairo_output.hpp"

namespace silimp {
namespace {

// Colour-blind-safe palette (Okabe & Ito).
constexpr double kPalette[][3] = {{0.0, 0.45, 0.70},  {0.84, 0.37, 0.0}, {0.0, 0.62, 0.45}, {0.80, 0.47, 0.65},
                                  {0.34, 0.71, 0.91}, {0.90, 0.62, 0.0}, {0.0, 0.0, 0.0},   {0.6, 0.6, 0.6}};
constexpr int kColours = sizeof(kPalette) / sizeof(kPalette[0]);

struct Frame {
  double left = 84, right = 190, top = 50, bottom = 64;
  double lx0 = 0, lx1 = 1, ly0 = 0, ly1 = 1;
  int width = 0, height = 0;
  double x(double v) const { return left + (std::log10(v) - lx0) / (lx1 - lx0) * (width - left - right); }
  double y(double v) const { return top + (ly1 - std::log10(v)) / (ly1 - ly0) * (height - top - bottom); }
  double x1() const { return width - right; }
  double y1() const { return height - bottom; }
};

bool drawable(double x, double y) { return std::isfinite(x) && std::isfinite(y) && x > 0.0 && y > 0.0; }

void text(cairo_t* cr, double x, double y, const std::string& s, double alignX, double alignY) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - alignX * e.width - e.x_bearing, y - alignY * e.height - e.y_bearing);
  cairo_show_text(cr, s.c_str());
}

std::string decade(int k) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "1e%d", k);
  return buf;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void draw(cairo_t* cr, const LogLogPlot& p, const Frame& f, const std::set<double>& xs) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 12);

  // Grid at the decades of y and at the data's x values, then the frame.
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  for (int k = static_cast<int>(std::ceil(f.ly0)); k <= static_cast<int>(std::floor(f.ly1)); ++k) {
    cairo_move_to(cr, f.left, f.y(std::pow(10.0, k)));
    cairo_line_to(cr, f.x1(), f.y(std::pow(10.0, k)));
  }
  for (double x : xs) {
    cairo_move_to(cr, f.x(x), f.top);
    cairo_line_to(cr, f.x(x), f.y1());
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, f.left, f.top, f.x1() - f.left, f.y1() - f.top);
  cairo_stroke(cr);
  for (int k = static_cast<int>(std::ceil(f.ly0)); k <= static_cast<int>(std::floor(f.ly1)); ++k)
    text(cr, f.left - 6, f.y(std::pow(10.0, k)), decade(k), 1.0, 0.5);
  for (double x : xs) text(cr, f.x(x), f.y1() + 6, number(x), 0.5, 0.0);
  text(cr, 0.5 * (f.left + f.x1()), f.height - 14, p.xLabel, 0.5, 1.0);
  cairo_save(cr);
  cairo_translate(cr, 18, 0.5 * (f.top + f.y1()));
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, p.yLabel, 0.5, 0.5);
  cairo_restore(cr);
  cairo_set_font_size(cr, 15);
  text(cr, 0.5 * f.width, 18, p.title, 0.5, 0.0);
  cairo_set_font_size(cr, 12);

  // Data and reference, clipped to the frame.
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.x1() - f.left, f.y1() - f.top);
  cairo_clip(cr);
  if (p.referenceSlope) {
    double sx = 0, sy = 0;
    int n = 0;
    for (const PlotSeries& s : p.series)
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (drawable(s.x[i], s.y[i])) sx += std::log10(s.x[i]), sy += std::log10(s.y[i]), ++n;
    const double cx = sx / n, cy = sy / n, k = *p.referenceSlope;
    const double dash[] = {2.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_line_width(cr, 1.5);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_move_to(cr, f.x(std::pow(10.0, f.lx0)), f.y(std::pow(10.0, cy + k * (f.lx0 - cx))));
    cairo_line_to(cr, f.x(std::pow(10.0, f.lx1)), f.y(std::pow(10.0, cy + k * (f.lx1 - cx))));
    cairo_stroke(cr);
  }
  for (std::size_t si = 0; si < p.series.size(); ++si) {
    const PlotSeries& s = p.series[si];
    const double* c = kPalette[(s.colour >= 0 ? s.colour : static_cast<int>(si)) % kColours];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0.0);
    cairo_set_line_width(cr, 2.0);
    bool first = true;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], s.y[i])) continue;
      if (first)
        cairo_move_to(cr, f.x(s.x[i]), f.y(s.y[i]));
      else
        cairo_line_to(cr, f.x(s.x[i]), f.y(s.y[i]));
      first = false;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], s.y[i])) continue;
      cairo_arc(cr, f.x(s.x[i]), f.y(s.y[i]), s.dashed ? 2.0 : 3.0, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);

  // Legend to the right of the frame.
  double ly = f.top + 8;
  const auto entry = [&](const double* c, bool dashed, bool dotted, const std::string& name) {
    const double dash[] = {6.0, 4.0}, dots[] = {2.0, 4.0};
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_dash(cr, dotted ? dots : dash, dashed || dotted ? 2 : 0, 0.0);
    cairo_set_line_width(cr, dotted ? 1.5 : 2.0);
    cairo_move_to(cr, f.x1() + 12, ly);
    cairo_line_to(cr, f.x1() + 36, ly);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, f.x1() + 42, ly, name, 0.0, 0.5);
    ly += 18;
  };
  for (std::size_t si = 0; si < p.series.size(); ++si) {
    const PlotSeries& s = p.series[si];
    entry(kPalette[(s.colour >= 0 ? s.colour : static_cast<int>(si)) % kColours], s.dashed, false, s.name);
  }
  const double grey[] = {0.3, 0.3, 0.3};
  if (p.referenceSlope) entry(grey, false, true, p.referenceLabel);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

}  // namespace

void writeLogLogPlot(const std::string& path, const LogLogPlot& p) {
  const PictureFormat format = pictureFormatOf(path);
  Frame f;
  f.width = std::max(p.width, 320);
  f.height = std::max(p.height, 240);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  std::set<double> xs;
  for (const PlotSeries& s : p.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!drawable(s.x[i], s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
      xs.insert(s.x[i]);
    }
  if (xs.empty()) throw InputError(path + ": nothing to plot (no positive values)");
  const double pad = 0.08 * std::max(std::log10(x1 / x0), 0.5);
  f.lx0 = std::log10(x0) - pad;
  f.lx1 = std::log10(x1) + pad;
  f.ly0 = std::floor(std::log10(y0) - 0.05);
  f.ly1 = std::ceil(std::log10(y1) + 0.05);

  writeCairoPicture(path, format, f.width, f.height, [&](cairo_t* cr) { draw(cr, p, f, xs); });
}

}  // namespace silimp
