#include "render/cairo_output.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/path_names.hpp"
#include "render/svg_writer.hpp"

namespace silimp {
namespace {

void draw(cairo_t* cr, const Drawing& d) {
  if (!d.clearBackground) {
    cairo_set_source_rgb(cr, d.background.r, d.background.g, d.background.b);
    cairo_paint(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  for (const DrawGroup& g : d.groups) {
    if (g.dash.empty())
      cairo_set_dash(cr, nullptr, 0, 0.0);
    else
      cairo_set_dash(cr, g.dash.data(), static_cast<int>(g.dash.size()), 0.0);
    for (const DrawPath& p : g.paths) {
      if (p.points.size() < 2) continue;
      const Rgb& c = p.color ? *p.color : g.color;
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
      cairo_new_path(cr);
      cairo_move_to(cr, p.points[0].x(), p.points[0].y());
      for (std::size_t i = 1; i < p.points.size(); ++i) cairo_line_to(cr, p.points[i].x(), p.points[i].y());
      if (g.filled) {
        cairo_close_path(cr);
        cairo_fill(cr);
      } else {
        cairo_set_line_width(cr, p.width > 0.0 ? p.width : g.width);
        cairo_stroke(cr);
      }
    }
  }
}

}  // namespace

PictureFormat pictureFormatOf(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".svg") return PictureFormat::Svg;
  if (ext == ".pdf") return PictureFormat::Pdf;
  if (ext == ".png") return PictureFormat::Png;
  throw InputError(path + ": unknown picture format (expected .svg, .pdf or .png)");
}

namespace {

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

cairo_status_t writeBytes(void* closure, const unsigned char* data, unsigned int length) {
  return std::fwrite(data, 1, length, static_cast<std::FILE*>(closure)) == length ? CAIRO_STATUS_SUCCESS
                                                                                  : CAIRO_STATUS_WRITE_ERROR;
}

// Draws on a surface of `format` whose bytes go to write(closure, ...) as
// Cairo makes them (a file then grows while a large PDF is drawn).
void paint(const std::string& name, PictureFormat format, int width, int height,
           const std::function<void(cairo_t*)>& draw, const CairoPictureOptions& options, cairo_write_func_t write,
           void* closure) {
  width = std::max(1, width);
  height = std::max(1, height);
  cairo_surface_t* s = nullptr;
  switch (format) {
    case PictureFormat::Svg:
      s = cairo_svg_surface_create_for_stream(write, closure, width, height);
      break;
    case PictureFormat::Pdf:
      s = cairo_pdf_surface_create_for_stream(write, closure, width, height);
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "silimp");
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
      break;
    case PictureFormat::Png:
      s = cairo_image_surface_create(options.opaque ? CAIRO_FORMAT_RGB24 : CAIRO_FORMAT_ARGB32, width, height);
      break;
  }
  cairo_t* cr = cairo_create(s);
  draw(cr);
  if (format != PictureFormat::Png) cairo_show_page(cr);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (format == PictureFormat::Png && st == CAIRO_STATUS_SUCCESS)
    st = cairo_surface_write_to_png_stream(s, write, closure);
  cairo_surface_finish(s);  // the vector surfaces write their last bytes here
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS)
    throw InputError(name + ": cannot write picture (" + cairo_status_to_string(st) + ")");
}

void drawDrawing(const Drawing& d, PictureFormat format, cairo_t* cr) {
  if (format == PictureFormat::Png) cairo_set_antialias(cr, CAIRO_ANTIALIAS_GOOD);
  draw(cr, d);
}

}  // namespace

std::string cairoPicture(const std::string& name, PictureFormat format, int width, int height,
                         const std::function<void(cairo_t*)>& draw, const CairoPictureOptions& options) {
  std::string bytes;
  paint(name, format, width, height, draw, options, appendBytes, &bytes);
  return bytes;
}

void writeCairoPicture(const std::string& path, PictureFormat format, int width, int height,
                       const std::function<void(cairo_t*)>& draw, const CairoPictureOptions& options) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    try {
      paint(path, format, width, height, draw, options, writeBytes, f);
    } catch (...) {
      std::fclose(f);
      throw;
    }
    if (std::fclose(f) != 0) throw InputError(path + ": write failed (" + std::strerror(errno) + ")");
  });
}

std::string drawingBytes(const Drawing& d, PictureFormat format) {
  if (format == PictureFormat::Svg) return svgDocument(d);
  return cairoPicture("drawing", format, d.width, d.height, [&](cairo_t* cr) { drawDrawing(d, format, cr); });
}

std::vector<std::uint8_t> drawingRgb(const Drawing& d) {
  const int w = std::max(1, d.width), h = std::max(1, d.height);
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);  // a video has no transparency
  cairo_paint(cr);
  drawDrawing(d, PictureFormat::Png, cr);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(s);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
  std::vector<std::uint8_t> rgb;
  if (st == CAIRO_STATUS_SUCCESS) {
    rgb.resize(static_cast<std::size_t>(w) * h * 3);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < h; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
      std::uint8_t* out = rgb.data() + static_cast<std::size_t>(y) * w * 3;
      for (int x = 0; x < w; ++x) {  // RGB24: 0x00RRGGBB in a native-endian word
        out[3 * x] = static_cast<std::uint8_t>(row[x] >> 16);
        out[3 * x + 1] = static_cast<std::uint8_t>(row[x] >> 8);
        out[3 * x + 2] = static_cast<std::uint8_t>(row[x]);
      }
    }
  }
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS)
    throw InputError(std::string("drawing: cannot paint (") + cairo_status_to_string(st) + ")");
  return rgb;
}

void writePdf(const Drawing& d, const std::string& path) {
  writeCairoPicture(path, PictureFormat::Pdf, d.width, d.height,
                    [&](cairo_t* cr) { drawDrawing(d, PictureFormat::Pdf, cr); });
}

void writePng(const Drawing& d, const std::string& path) {
  writeCairoPicture(path, PictureFormat::Png, d.width, d.height,
                    [&](cairo_t* cr) { drawDrawing(d, PictureFormat::Png, cr); });
}

void writeDrawing(const Drawing& d, const std::string& path) {
  switch (pictureFormatOf(path)) {
    case PictureFormat::Svg:
      writeSvg(d, path);
      break;
    case PictureFormat::Pdf:
      writePdf(d, path);
      break;
    case PictureFormat::Png:
      writePng(d, path);
      break;
  }
}

}  // namespace silimp
