// The camera path file of `silimp animate --path` (docs/animation.md):
// {"keys": [{"time": seconds, and a scene camera's keys}, ...]}, each key
// perspective unless it says otherwise.
#pragma once

#include <string>

#include "scene/camera_path.hpp"

namespace silimp {

// Throws InputError "<path>: <problem>".
CameraPath readCameraPath(const std::string& path, const Vec3& sceneUp);
CameraPath parseCameraPath(const std::string& text, const std::string& path, const Vec3& sceneUp);

}  // namespace silimp
