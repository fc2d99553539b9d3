#include "scene/scene.hpp"

namespace silimp {

Box3 SceneObject::bounds() const {
  Box3 b;
  for (const Face& f : faces) b.add(f.surface->bounds());
  if (mesh)
    for (const Vec3& p : mesh->positions) b.add(p);
  return b;
}

Box3 Scene::bounds() const {
  Box3 b;
  for (const SceneObject& o : objects) b.add(o.bounds());
  return b;
}

int Scene::faceCount() const {
  int n = 0;
  for (const SceneObject& o : objects) n += static_cast<int>(o.faces.size());
  return n;
}

bool Scene::meshesOnly() const {
  if (objects.empty()) return false;
  for (const SceneObject& o : objects)
    if (!o.faces.empty() || !o.mesh) return false;
  return true;
}

Vec3 Scene::up() const {
  if (camera.up) return camera.up->normalized();
  return meshesOnly() ? Vec3::UnitY() : Vec3::UnitZ();
}

}  // namespace silimp
