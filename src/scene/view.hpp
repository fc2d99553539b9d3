// A resolved view: what view-dependent lines (silhouettes, isoclines w.r.t.
// the view, paper §3) need to know about the camera. render/camera.hpp
// derives it from the scene's CameraSpec and the scene's extent.
#pragma once

#include "core/vec.hpp"
#include "scene/scene.hpp"

namespace silimp {

struct ViewSpec {
  Projection projection = Projection::Orthographic;
  Vec3 direction = -Vec3::UnitZ();  // unit, from the viewer into the scene (orthographic; central ray in perspective)
  Vec3 eye = Vec3::Zero();          // perspective centre of projection
  // Unit direction from a point towards the viewer.
  Vec3 toViewer(const Vec3& p) const {
    return projection == Projection::Orthographic ? Vec3(-direction) : Vec3((eye - p).normalized());
  }
};

}  // namespace silimp
