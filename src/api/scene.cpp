#include <cmath>

#include "api/guard.hpp"
#include "api/scene_data.hpp"
#include "io/load.hpp"
#include "io/scene_json.hpp"
#include "mesh/trimesh.hpp"

namespace silimp::api {

Scene::Scene(std::shared_ptr<Data> d) : d_(std::move(d)) {}

Scene::Data& Scene::own() {
  if (d_.use_count() > 1) d_ = std::make_shared<Data>(*d_);
  return *d_;
}

Scene Scene::load(const std::string& path) {
  return guarded([&] { return Scene(std::make_shared<Data>(Data{loadScene(path)})); });
}

Scene Scene::fromJson(const std::string& text, const std::string& path) {
  return guarded([&] { return Scene(std::make_shared<Data>(Data{parseScene(text, path)})); });
}

Scene Scene::fromMesh(std::span<const double> vertices, std::span<const std::int32_t> triangles,
                      const std::string& name) {
  return guarded([&] {
    if (vertices.size() % 3 != 0 || triangles.size() % 3 != 0)
      throw InputError(name + ": expected 3 numbers per vertex and 3 indices per triangle");
    auto mesh = std::make_shared<TriMesh>();
    for (std::size_t i = 0; i < vertices.size(); i += 3)
      mesh->positions.emplace_back(vertices[i], vertices[i + 1], vertices[i + 2]);
    for (std::size_t i = 0; i < triangles.size(); i += 3)
      mesh->triangles.emplace_back(triangles[i], triangles[i + 1], triangles[i + 2]);
    try {
      validateMesh(*mesh);
    } catch (const InputError& e) {
      rethrowWithFile(name, e);
    }
    silimp::Scene scene;
    scene.path = name;
    scene.unit.clear();  // a mesh states no unit
    SceneObject obj;
    obj.name = name;
    obj.source = "inline";
    obj.mesh = std::move(mesh);
    scene.objects.push_back(std::move(obj));
    return Scene(std::make_shared<Data>(Data{std::move(scene)}));
  });
}

const std::string& Scene::path() const { return d_->scene.path; }
const std::string& Scene::unit() const { return d_->scene.unit; }

std::vector<ObjectInfo> Scene::objects() const {
  std::vector<ObjectInfo> out;
  for (const SceneObject& o : d_->scene.objects)
    out.push_back({o.name, o.source, static_cast<int>(o.faces.size()), o.mesh ? o.mesh->triangleCount() : 0,
                   o.transparent, o.warnings});
  return out;
}

int Scene::faceCount() const { return d_->scene.faceCount(); }

std::array<Vec3, 2> Scene::bounds() const {
  const Box3 b = d_->scene.bounds();
  return {toApi(b.lo), toApi(b.hi)};
}

Camera cameraOf(const silimp::Scene& scene) {
  const CameraSpec& c = scene.camera;
  Camera r;
  r.projection =
      c.projection == Projection::Perspective ? Camera::Projection::Perspective : Camera::Projection::Orthographic;
  const auto opt = [](const std::optional<silimp::Vec3>& v) {
    return v ? std::optional<Vec3>(toApi(*v)) : std::nullopt;
  };
  r.direction = opt(c.direction);
  r.eye = opt(c.eye);
  r.target = opt(c.target);
  r.up = opt(c.up);
  r.fov = c.fovDegrees;
  r.margin = c.margin;
  r.width = scene.width;
  r.height = scene.height;
  return r;
}

Camera Scene::camera() const { return cameraOf(d_->scene); }

void Scene::setStyle(const std::string& json) {
  guarded([&] {
    Style s = d_->scene.style;
    applyStyleJson(json, s);  // a bad key changes nothing
    own().scene.style = s;
  });
}

void Scene::setLight(const Vec3& direction, double intensity) {
  guarded([&] {
    const silimp::Vec3 d = fromApi(direction);
    if (!d.allFinite() || d.norm() == 0.0 || !std::isfinite(intensity))
      throw InputError("light: expected a finite, non-zero direction and a finite intensity");
    own().scene.lights = {Light{d.normalized(), intensity}};
  });
}

}  // namespace silimp::api
