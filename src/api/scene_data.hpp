// What a public Scene holds: the library's own scene.
#pragma once

#include "scene/scene.hpp"
#include "silimp/scene.hpp"

namespace silimp::api {

struct Scene::Data {
  silimp::Scene scene;
};

// Between the public and the library's vectors.
inline Vec3 toApi(const silimp::Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline silimp::Vec3 fromApi(const Vec3& v) { return {v[0], v[1], v[2]}; }

// A scene's own camera and picture size.
Camera cameraOf(const silimp::Scene& scene);

}  // namespace silimp::api
