// A camera moving through keyframes (silimp animate --path): each key a
// camera with its eye and target set, at a time in seconds. Eye, target, up,
// field of view and orthographic view height are each interpolated by cubic
// Hermite segments whose tangents are the Catmull-Rom ones for uneven times
// (one-sided at the ends), so each is C1 in time; the camera's orientation,
// a smooth function of (target - eye) and up, is C1 wherever they are not
// parallel (docs/animation.md).
#pragma once

#include <vector>

#include "scene/scene.hpp"

namespace silimp {

struct CameraKey {
  double time = 0.0;
  CameraSpec camera;  // eye and target set; up unset: the scene's
};

class CameraPath {
 public:
  // Throws InputError "<where>: ..." unless there are at least two keys, at
  // increasing times, each with an eye and a target apart, all of one
  // projection, and with a view height on all orthographic keys or none.
  CameraPath(std::vector<CameraKey> keys, const Vec3& sceneUp, const std::string& where);

  double begin() const { return keys_.front().time; }
  double end() const { return keys_.back().time; }
  // The camera at time t (clamped to [begin, end]): projection, eye, target,
  // up, fov, margin and view height set.
  CameraSpec at(double t) const;

 private:
  std::vector<CameraKey> keys_;
};

}  // namespace silimp
