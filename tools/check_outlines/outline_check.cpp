#include "outline_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/atomic_file.hpp"

namespace silimp {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Polyline2> projected(const Camera& cam, const std::vector<std::vector<Vec3>>& lines) {
  std::vector<Polyline2> out;
  for (const auto& l : lines) {
    Polyline2 p;
    for (const Vec3& q : l) {
      const ScreenPoint s = cam.project(q);
      p.emplace_back(s.x, s.y);
    }
    out.push_back(std::move(p));
  }
  return out;
}

void svgLines(std::string& out, const std::vector<Polyline2>& lines, const char* colour, double width) {
  for (const Polyline2& l : lines) {
    if (l.size() < 2) continue;
    out += "<polyline fill=\"none\" stroke=\"" + std::string(colour) + "\" stroke-width=\"" + std::to_string(width) +
           "\" points=\"";
    char buf[64];
    for (const Vec2& p : l) {
      std::snprintf(buf, sizeof buf, "%.2f,%.2f ", p.x(), p.y());
      out += buf;
    }
    out += "\"/>\n";
  }
}

}  // namespace

std::vector<Vec3> outlineViews(int n) {
  // A Fibonacci spiral over the sphere, turned off the axes.
  std::vector<Vec3> out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (k + 0.5) * 2.0 / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z)), a = golden * k + 0.37;
    out.push_back(Vec3(r * std::cos(a), r * std::sin(a), z).normalized());
  }
  return out;
}

SceneRenderer outlineRenderer(Scene scene) {
  Style& s = scene.style;
  s.silhouettes = s.boundaries = s.creases = true;
  s.isoclines = s.orthoclines = s.curvatureLines = s.isoparametric = 0;
  for (SceneObject& o : scene.objects) o.transparent = false;  // OCCT hides with every face
  return SceneRenderer(std::move(scene));
}

OutlineCheck checkOutlines(const std::string& path, const SceneRenderer& renderer, const Vec3& direction,
                           const OutlineOptions& options) {
  OutlineCheck c;
  c.direction = direction;
  ViewRequest view{renderer.prepared().scene().camera, options.size, options.size};
  view.camera.projection = Projection::Orthographic;
  view.camera.direction = direction;
  view.camera.eye.reset();
  view.camera.target.reset();
  auto t0 = std::chrono::steady_clock::now();
  const RenderResult r = renderer.render(view);
  c.msSilimp = msSince(t0);
  for (const StrokePiece& p : r.pieces) {
    if (!p.visible) continue;
    Polyline2 l;
    for (const ScreenPoint& s : p.screen) l.emplace_back(s.x, s.y);
    c.silimp.push_back(std::move(l));
  }
  const Camera& cam = r.camera;
  occt::HlrView hv;
  hv.target = cam.target();
  hv.right = cam.right();
  hv.up = cam.up();
  hv.forward = cam.forward();
  const double pixel = cam.pixelSize(cam.depthOf(cam.target()));
  occt::HlrOptions ho;
  ho.exact = options.exact;
  ho.deflection = 0.25 * pixel;
  ho.sewTolerance = options.sewFraction * renderer.prepared().diagonal();
  t0 = std::chrono::steady_clock::now();
  const occt::HlrLines lines = occt::hiddenLines(path, hv, ho, 0.25 * pixel);
  c.msOcct = msSince(t0);
  c.occt = projected(cam, lines.sharp);
  const std::vector<Polyline2> outlines = projected(cam, lines.outlines);
  c.occt.insert(c.occt.end(), outlines.begin(), outlines.end());
  c.occtSmooth = projected(cam, lines.smooth);
  c.agreement = lineAgreement(c.occt, c.occtSmooth, c.silimp, options.tolerance);
  return c;
}

OutlineCheck checkOutlinesEitherReference(const std::string& path, const SceneRenderer& renderer,
                                          const Vec3& direction, const OutlineOptions& options, double target) {
  OutlineOptions polygonal = options;
  polygonal.exact = false;
  OutlineCheck c = checkOutlines(path, renderer, direction, polygonal);
  const auto worst = [](const OutlineCheck& x) { return std::min(x.agreement.recall, x.agreement.precision); };
  if (worst(c) >= target) return c;
  OutlineOptions exact = options;
  exact.exact = true;
  OutlineCheck e = checkOutlines(path, renderer, direction, exact);
  return worst(e) > worst(c) ? e : c;
}

void writeOutlineOverlay(const OutlineCheck& c, int size, const std::string& path) {
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(size) + "\" height=\"" +
                    std::to_string(size) + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svgLines(svg, c.occtSmooth, "#8ab4e8", 3.0);
  svgLines(svg, c.occt, "#e04030", 3.0);
  svgLines(svg, c.silimp, "black", 1.0);
  svg += "</svg>\n";
  writeFileAtomically(path, svg);
}

}  // namespace silimp
