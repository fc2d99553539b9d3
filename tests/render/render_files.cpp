#include "render_files.hpp"

#include <cairo.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sys/wait.h>

#include "support/test_support.hpp"

namespace silimp::test {

std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(binaryPath("tests/scratch")) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

int run(const std::string& command) {
  const int st = std::system(command.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

bool haveTool(const std::string& name) { return run("command -v " + name + " >/dev/null 2>&1") == 0; }

bool svgRenders(const std::string& path) {
  const std::string out = path + ".check.png";
  const bool ok = rasteriseSvg(path, out);
  std::filesystem::remove(out);
  return ok;
}

bool pdfRenders(const std::string& path) {
  const std::string out = path + ".check.png";
  const bool ok = rasterisePdf(path, out);
  std::filesystem::remove(out);
  return ok;
}

bool xmlWellFormed(const std::string& path) { return run("xmllint --noout '" + path + "' 2>/dev/null") == 0; }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

GrayImage readPng(const std::string& path) {
  GrayImage g;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const cairo_format_t f = cairo_image_surface_get_format(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    g.width = w;
    g.height = h;
    g.v.resize(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double level = 255.0;
        if (f == CAIRO_FORMAT_ARGB32 || f == CAIRO_FORMAT_RGB24) {
          std::uint32_t px;
          std::memcpy(&px, data + static_cast<std::size_t>(y) * stride + 4 * x, 4);
          // Premultiplied ARGB: over white, a channel c of alpha a shows c + (255 - a).
          const int a = f == CAIRO_FORMAT_ARGB32 ? int(px >> 24) : 255;
          const int r = (px >> 16) & 255, gr = (px >> 8) & 255, b = px & 255;
          level = (r + gr + b) / 3.0 + (255 - a);
        } else if (f == CAIRO_FORMAT_A8) {
          level = 255 - data[static_cast<std::size_t>(y) * stride + x];
        }
        g.v[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint8_t>(std::clamp(level, 0.0, 255.0));
      }
  }
  cairo_surface_destroy(s);
  return g;
}

bool rasteriseSvg(const std::string& svg, const std::string& png) {
  return run("rsvg-convert '" + svg + "' -o '" + png + "' 2>/dev/null") == 0 && pngSize(png).first > 0;
}

bool rasterisePdf(const std::string& pdf, const std::string& png) {
  std::string base = png;
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".png") == 0) base.resize(base.size() - 4);
  return run("pdftoppm -r 72 -png -singlefile '" + pdf + "' '" + base + "' 2>/dev/null") == 0 &&
         pngSize(base + ".png").first > 0;
}

}  // namespace silimp::test
