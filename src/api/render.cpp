#include "silimp/render.hpp"

#include <chrono>

#include "api/guard.hpp"
#include "api/scene_data.hpp"
#include "core/parallel.hpp"
#include "render/cairo_output.hpp"
#include "render/lines_json.hpp"
#include "render/render_scene.hpp"

namespace silimp::api {
namespace {

silimp::ViewRequest viewOf(const Camera& c) {
  const auto inRange = [](int n) { return n >= 0 && n <= 16384; };
  if (!inRange(c.width) || !inRange(c.height) || (c.width == 0 && c.height == 0))
    throw InputError("camera: the picture must be 1 to 16384 pixels a side (one side may be 0)");
  silimp::ViewRequest v;
  v.width = c.width;
  v.height = c.height;
  CameraSpec& s = v.camera;
  s.projection = c.projection == Camera::Projection::Perspective ? Projection::Perspective : Projection::Orthographic;
  const auto set = [](std::optional<silimp::Vec3>& to, const std::optional<Vec3>& from, const char* name) {
    if (!from) return;
    to = fromApi(*from);
    if (!to->allFinite()) throw InputError(std::string("camera.") + name + ": coordinates must be finite");
  };
  set(s.direction, c.direction, "direction");
  set(s.eye, c.eye, "eye");
  set(s.target, c.target, "target");
  set(s.up, c.up, "up");
  if ((s.direction && s.direction->norm() == 0.0) || (s.up && s.up->norm() == 0.0))
    throw InputError("camera: direction and up must not be zero");
  if (s.eye && s.target && *s.eye == *s.target) throw InputError("camera: eye and target coincide");
  if (!(c.fov > 0.0 && c.fov < 180.0)) throw InputError("camera.fov: must lie in (0, 180) degrees");
  if (!(c.margin >= 0.0 && c.margin < 0.5)) throw InputError("camera.margin: must lie in [0, 0.5)");
  s.fovDegrees = c.fov;
  s.margin = c.margin;
  return v;
}

std::vector<Vec3> positions(const std::vector<StrokeVertex>& points) {
  std::vector<Vec3> out;
  out.reserve(points.size());
  for (const StrokeVertex& v : points) out.push_back(toApi(v.p));
  return out;
}

}  // namespace

struct Drawing::Data {
  std::shared_ptr<const PreparedScene> prepared;
  RenderResult result;
  RenderStats stats;
};

Drawing::Drawing(std::shared_ptr<const Data> d) : d_(std::move(d)) {}
int Drawing::width() const { return d_->result.drawing.width; }
int Drawing::height() const { return d_->result.drawing.height; }
std::string Drawing::svg() const {
  return guarded([&] { return drawingBytes(d_->result.drawing, PictureFormat::Svg); });
}
std::string Drawing::pdf() const {
  return guarded([&] { return drawingBytes(d_->result.drawing, PictureFormat::Pdf); });
}
std::string Drawing::png() const {
  return guarded([&] { return drawingBytes(d_->result.drawing, PictureFormat::Png); });
}
void Drawing::save(const std::string& path) const {
  guarded([&] { writeDrawing(d_->result.drawing, path); });
}
const RenderStats& Drawing::stats() const { return d_->stats; }

std::string Drawing::linesJson() const {
  return guarded([&] {
    const RenderResult& r = d_->result;
    return silimp::linesJson(r.camera, *d_->prepared, r.strokes, r.pieces);
  });
}

std::vector<Line> Drawing::lines() const {
  const PreparedScene& scene = *d_->prepared;
  const RenderResult& r = d_->result;
  std::vector<Line> out;
  for (const StrokePiece& p : r.pieces) {
    if (!p.visible) continue;
    const silimp::Stroke& s = r.strokes[p.stroke];
    Line line;
    line.kind = strokeKindName(s.kind);
    line.object = scene.objectOf(s.part);
    if (scene.kind(s.part) == PartKind::Surface) line.face = scene.surface(s.part).faceIndex;
    for (const ScreenPoint& q : p.screen) line.points.push_back({q.x, q.y});
    line.points3d = positions(p.points);
    out.push_back(std::move(line));
  }
  return out;
}

struct Renderer::Data {
  RenderSettings settings;
  std::unique_ptr<SceneRenderer> renderer;
};

Renderer::Renderer(const Scene& scene, const RenderSettings& settings) : d_(std::make_unique<Data>()) {
  guarded([&] {
    if (settings.scale < 1 || settings.scale > 8) throw InputError("render settings: scale must lie in 1 to 8");
    d_->settings = settings;
    ThreadLimit threads(settings.threads);
    RenderOptions options;
    options.bufferScale = settings.scale;
    d_->renderer = std::make_unique<SceneRenderer>(scene.data().scene, options);
  });
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Drawing Renderer::render() const { return render(cameraOf(d_->renderer->prepared().scene())); }

Drawing Renderer::render(const Camera& camera) const {
  return guarded([&] {
    const silimp::ViewRequest view = viewOf(camera);
    ThreadLimit threads(d_->settings.threads);
    const auto t0 = std::chrono::steady_clock::now();
    auto data = std::make_shared<Drawing::Data>();
    data->prepared = d_->renderer->sharedPrepared();
    data->result = d_->renderer->render(view);
    RenderStats& st = data->stats;
    const RenderResult& r = data->result;
    st.strokes = static_cast<int>(r.strokes.size());
    for (const StrokePiece& p : r.pieces) st.visiblePieces += p.visible;
    st.isoclineSeeds = r.isoclineSeeds;
    st.orthoclineSeeds = r.orthoclineSeeds;
    st.strokesCut = r.strokesCut;
    st.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return Drawing(std::move(data));
  });
}

void Renderer::render(const Camera& camera, const std::string& path) const {
  guarded([&] {
    pictureFormatOf(path);  // a bad name fails before any work
    render(camera).save(path);
  });
}

std::vector<ImportanceMap> Renderer::importanceMaps() const {
  const SceneImportance& imp = d_->renderer->prepared().importance();
  std::vector<ImportanceMap> out;
  for (std::size_t o = 0; o < imp.objects.size(); ++o)
    for (std::size_t f = 0; f < imp.objects[o].faces.size(); ++f) {
      const FaceImportance& fi = imp.objects[o].faces[f];
      ImportanceMap m;
      m.object = static_cast<int>(o);
      m.face = static_cast<int>(f);
      m.width = fi.width;
      m.height = fi.height;
      m.u0 = fi.domain.u0;
      m.u1 = fi.domain.u1;
      m.v0 = fi.domain.v0;
      m.v1 = fi.domain.v1;
      m.values.assign(fi.normalized.begin(), fi.normalized.end());
      m.raw.assign(fi.value.begin(), fi.value.end());
      out.push_back(std::move(m));
    }
  return out;
}

double Renderer::importance(int object, int face, double u, double v) const {
  return guarded([&] {
    const SceneImportance& imp = d_->renderer->prepared().importance();
    if (object < 0 || object >= static_cast<int>(imp.objects.size()) || face < 0 ||
        face >= static_cast<int>(imp.objects[object].faces.size()))
      throw InputError("importance: no face " + std::to_string(face) + " of object " + std::to_string(object) +
                       " with importance");
    if (!std::isfinite(u) || !std::isfinite(v)) throw InputError("importance: (u, v) must be finite");
    return static_cast<double>(imp.objects[object].faces[face].sample(u, v));
  });
}

std::vector<float> Renderer::meshImportance(int object) const {
  const SceneImportance& imp = d_->renderer->prepared().importance();
  if (object < 0 || object >= static_cast<int>(imp.objects.size()) || !imp.objects[object].mesh) return {};
  return imp.objects[object].mesh->triangleNormalized;
}

std::vector<Stroke> Renderer::strokes() const {
  const PreparedScene& scene = d_->renderer->prepared();
  std::vector<Stroke> out;
  for (const silimp::Stroke& s : d_->renderer->fixedStrokes().strokes) {
    Stroke r;
    r.kind = strokeKindName(s.kind);
    r.object = scene.objectOf(s.part);
    r.points = positions(s.points);
    if (scene.kind(s.part) == PartKind::Surface) {
      r.face = scene.surface(s.part).faceIndex;
      for (const StrokeVertex& v : s.points) r.uv.push_back({v.uv.x(), v.uv.y()});
    }
    out.push_back(std::move(r));
  }
  return out;
}

Drawing render(const Scene& scene, const Camera& camera) { return Renderer(scene).render(camera); }

void render(const Scene& scene, const Camera& camera, const std::string& path) { Renderer(scene).render(camera, path); }

}  // namespace silimp::api
