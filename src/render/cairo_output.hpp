// Pictures through Cairo: the one writer that makes a surface for SVG, PDF
// or PNG and writes it atomically (drawings, the importance picture, plots),
// and a Drawing's PDF and anti-aliased PNG (the same groups and paths as the
// SVG). Plumbing (output of paper §4).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "render/drawing.hpp"

typedef struct _cairo cairo_t;  // as cairo.h declares it

namespace silimp {

enum class PictureFormat { Svg, Pdf, Png };

// From the path's extension (.svg, .pdf, .png; any case); InputError otherwise.
PictureFormat pictureFormatOf(const std::string& path);

struct CairoPictureOptions {
  bool opaque = false;  // PNG without an alpha channel (for pictures painted edge to edge)
};

// Makes a width x height surface in `format` (one pixel is one PDF point;
// PDFs carry a fixed creation date and creator, so equal drawings give equal
// files), calls draw on it and returns the file's bytes. InputError naming
// `name` when Cairo fails.
std::string cairoPicture(const std::string& name, PictureFormat format, int width, int height,
                         const std::function<void(cairo_t*)>& draw, const CairoPictureOptions& options = {});
// The same, streamed into a temporary beside `path` as Cairo makes it and
// renamed when complete (core/atomic_file.hpp).
void writeCairoPicture(const std::string& path, PictureFormat format, int width, int height,
                       const std::function<void(cairo_t*)>& draw, const CairoPictureOptions& options = {});

// A drawing's file in memory: the SVG text (render/svg_writer.hpp), or a
// PDF or anti-aliased PNG through cairoPicture.
std::string drawingBytes(const Drawing& drawing, PictureFormat format);

// A drawing's pixels as its PNG paints them, on its background (white when
// it has none): height rows of width packed 8-bit RGB (a video's frame).
std::vector<std::uint8_t> drawingRgb(const Drawing& drawing);

// The same files, through writeCairoPicture.
void writePdf(const Drawing& drawing, const std::string& path);
void writePng(const Drawing& drawing, const std::string& path);

// Any of the three, by extension.
void writeDrawing(const Drawing& drawing, const std::string& path);

}  // namespace silimp
