#include "render/importance_view.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "mesh/barycentric.hpp"
#include "render/cairo_output.hpp"
#include "render/render_scene.hpp"

namespace silimp {
namespace {

constexpr int kScale = 2;  // buffer samples per pixel and direction (anti-aliasing)
const Rgb kNoImportance{0.7, 0.7, 0.7};

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}

// Colour of one buffer sample (background: white, hit false).
struct Shader {
  const PreparedScene& scene;
  const SceneView& view;
  Vec3 light;

  Rgb at(int bx, int by, bool& hit) const {
    const DepthBuffer& B = *view.buffer;
    const int prim = B.primitive(bx, by);
    hit = prim >= 0;
    if (!hit) return {1.0, 1.0, 1.0};
    const double x = bx + 0.5, y = by + 0.5;
    const TessellatedPart& part = view.tessellation.parts[B.partOf(prim)];
    const Eigen::Vector3i tri = part.triangles()[B.sourceTriangle(prim)];
    const auto pos = part.positions();
    const Vec3 P = view.camera.unproject(x / kScale, y / kScale, B.planeDepth(prim, x, y));
    const Vec3 w = barycentricOf(P, pos[tri[0]], pos[tri[1]], pos[tri[2]]);
    Vec3 n;
    double value = -1.0;  // < 0: no importance here
    if (part.kind == PartKind::Surface) {
      const auto& N = part.surface->normals;
      n = w[0] * N[tri[0]] + w[1] * N[tri[1]] + w[2] * N[tri[2]];
      if (const FaceImportance* fi = scene.surface(part.part).importance) {
        const Vec2 uv = B.planeUV(prim, x, y);
        value = fi->sample(uv.x(), uv.y());
      }
    } else {
      n = (pos[tri[1]] - pos[tri[0]]).cross(pos[tri[2]] - pos[tri[0]]);
      if (const MeshImportance* m = scene.mesh(part.part).importance) {
        const int t = B.sourceTriangle(prim);
        if (m->vertexNormalized.size() == pos.size())
          value = w[0] * m->vertexNormalized[tri[0]] + w[1] * m->vertexNormalized[tri[1]] +
                  w[2] * m->vertexNormalized[tri[2]];
        else if (t < static_cast<int>(m->triangleNormalized.size()))
          value = m->triangleNormalized[t];
      }
    }
    const double len = n.norm();
    n = len > 0.0 ? Vec3(n / len) : Vec3(view.camera.toViewer(P));
    if (n.dot(view.camera.toViewer(P)) < 0.0) n = -n;  // the side we see
    const double shade = 0.3 + 0.7 * std::max(0.0, n.dot(light));
    const Rgb c = value >= 0.0 ? importanceColour(value) : kNoImportance;
    return {c.r * shade, c.g * shade, c.b * shade};
  }
};

int legendWidth(int width) { return std::clamp(width / 6, 60, 110); }

void drawLegend(cairo_t* cr, int width, int height) {
  const int lw = legendWidth(width);
  const double x0 = width - lw + 10, barW = 16;
  const double y0 = 0.2 * height, y1 = 0.8 * height;
  cairo_pattern_t* g = cairo_pattern_create_linear(0, y1, 0, y0);  // bottom 0, top 1
  for (double t : {0.0, 0.5, 1.0}) {
    const Rgb c = importanceColour(t);
    cairo_pattern_add_color_stop_rgb(g, t, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, x0, y0, barW, y1 - y0);
  cairo_set_source(cr, g);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(g);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::clamp(height / 40.0, 9.0, 14.0));
  for (int k = 0; k <= 4; ++k) {
    const double t = k / 4.0, y = y1 - t * (y1 - y0);
    cairo_move_to(cr, x0 + barW, y);
    cairo_line_to(cr, x0 + barW + 4, y);
    cairo_stroke(cr);
    char label[16];
    std::snprintf(label, sizeof label, "%.2f", t);
    cairo_move_to(cr, x0 + barW + 7, y + 4);
    cairo_show_text(cr, label);
  }
  cairo_move_to(cr, x0 - 4, y0 - 12);
  cairo_show_text(cr, "importance");
}

// Paints the model and the legend onto cr.
void paint(cairo_t* cr, const RgbImage& img, int width, int height) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, std::max(1, img.width), std::max(1, img.height));
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
      auto* q = reinterpret_cast<std::uint32_t*>(data + y * stride) + x;
      *q = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
    }
  cairo_surface_mark_dirty(s);
  cairo_set_source_surface(cr, s, 0, 0);
  cairo_paint(cr);
  cairo_surface_destroy(s);
  drawLegend(cr, width, height);
}

}  // namespace

Rgb importanceColour(double t) {
  const Rgb green{0.0, 0.75, 0.0}, blue{0.0, 0.0, 1.0}, red{1.0, 0.0, 0.0};
  if (!(t > 0.0)) return green;
  if (t >= 1.0) return red;
  return t < 0.5 ? mix(green, blue, 2.0 * t) : mix(blue, red, 2.0 * t - 1.0);
}

RgbImage importanceImage(const PreparedScene& scene, int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw InputError("importance picture: size must be between 1x1 and 16384x16384 pixels");
  RenderOptions opt;
  opt.bufferScale = kScale;
  opt.opaque = true;  // everything is shown here, glassware included
  const SceneView view = prepareView(scene, ViewRequest{scene.scene().camera, width, height}, opt);
  const std::vector<Light>& lights = scene.scene().lights;
  const Vec3 light = lights.empty() ? Vec3(view.camera.toViewer(Vec3::Zero())) : lights[0].direction.normalized();
  const Shader shader{scene, view, light};
  RgbImage img;
  img.width = width;
  img.height = height;
  img.rgb.assign(static_cast<std::size_t>(width) * height * 3, 255);
  parallelFor(height, 8, [&](std::size_t r0, std::size_t r1) {
    for (std::size_t y = r0; y < r1; ++y)
      for (int x = 0; x < width; ++x) {
        Rgb sum{0, 0, 0};
        for (int j = 0; j < kScale; ++j)
          for (int i = 0; i < kScale; ++i) {
            bool hit;
            const Rgb c = shader.at(x * kScale + i, static_cast<int>(y) * kScale + j, hit);
            sum = {sum.r + c.r, sum.g + c.g, sum.b + c.b};
          }
        const double k = 1.0 / (kScale * kScale);
        std::uint8_t* p = &img.rgb[(y * width + x) * 3];
        p[0] = static_cast<std::uint8_t>(std::lround(std::clamp(sum.r * k, 0.0, 1.0) * 255));
        p[1] = static_cast<std::uint8_t>(std::lround(std::clamp(sum.g * k, 0.0, 1.0) * 255));
        p[2] = static_cast<std::uint8_t>(std::lround(std::clamp(sum.b * k, 0.0, 1.0) * 255));
      }
  });
  return img;
}

void renderImportancePicture(const PreparedScene& scene, const std::string& path, int width, int height) {
  const PictureFormat format = pictureFormatOf(path);
  if (width < 120 || height < 60 || width > 16384 || height > 16384)
    throw InputError("importance picture: size must be between 120x60 and 16384x16384 pixels");
  const RgbImage img = importanceImage(scene, width - legendWidth(width), height);
  CairoPictureOptions options;
  options.opaque = true;
  writeCairoPicture(path, format, width, height, [&](cairo_t* cr) { paint(cr, img, width, height); }, options);
}

}  // namespace silimp
