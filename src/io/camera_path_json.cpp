#include "io/camera_path_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/json_text.hpp"
#include "io/scene_json.hpp"
#include "io/text_file.hpp"

namespace silimp {

CameraPath parseCameraPath(const std::string& text, const std::string& path, const Vec3& sceneUp) {
  const nlohmann::json j = parseJsonText(text, path);
  if (!j.is_object() || !j.contains("keys") || !j.at("keys").is_array())
    throw InputError(path + ": expected {\"keys\": [...]}, an array of camera keys");
  for (const auto& [name, value] : j.items())
    if (name != "keys") throw InputError(path + ": unknown key \"" + name + "\" (expected \"keys\")");
  std::vector<CameraKey> keys;
  for (std::size_t i = 0; i < j.at("keys").size(); ++i) {
    const std::string where = path + ": keys[" + std::to_string(i) + "]";
    nlohmann::json key = j.at("keys")[i];
    if (!key.is_object() || !key.contains("time") || !key.at("time").is_number())
      throw InputError(where + ": expected a camera object with a \"time\" in seconds");
    CameraKey k;
    k.time = key.at("time").get<double>();
    key.erase("time");
    k.camera.projection = Projection::Perspective;
    applyCameraJson(key, k.camera, where);
    keys.push_back(std::move(k));
  }
  return CameraPath(std::move(keys), sceneUp, path);
}

CameraPath readCameraPath(const std::string& path, const Vec3& sceneUp) {
  return parseCameraPath(readTextFile(path), path, sceneUp);
}

}  // namespace silimp
