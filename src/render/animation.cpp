#include "render/animation.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "render/camera.hpp"
#include "render/front_view.hpp"

namespace silimp {
namespace {

// v turned by `radians` about the unit axis a (Rodrigues).
Vec3 turned(const Vec3& v, const Vec3& a, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return v * c + a.cross(v) * s + a * (a.dot(v) * (1.0 - c));
}

Vec3 perpendicular(const Vec3& a) {
  const Vec3 other = std::abs(a.x()) < 0.9 ? Vec3(Vec3::UnitX()) : Vec3(Vec3::UnitY());
  return a.cross(other).normalized();
}

}  // namespace

AnimationFrames orbitFrames(const PreparedScene& scene, const ViewRequest& base, const Orbit& orbit, double fps) {
  if (orbit.frames < 1) throw InputError("orbit: give at least one frame");
  if (!std::isfinite(orbit.degrees)) throw InputError("orbit: the angle must be finite");
  if (!(fps > 0.0 && std::isfinite(fps))) throw InputError("orbit: frames per second must be positive");
  const CameraSpec spec = viewSpecFor(scene, base.camera);
  const std::vector<std::span<const Vec3>> framing = framingVertices(scene);
  AnimationFrames out;
  std::tie(out.width, out.height) = Camera::fittedSize(spec, framing, base.width, base.height);
  const Camera first = Camera::frame(spec, framing, out.width, out.height);
  const Vec3 axis = spec.up ? spec.up->normalized() : scene.scene().up();
  const Vec3 target = first.target();
  Vec3 d0 = first.forward();
  if (orbit.elevationDegrees) {
    if (!(std::abs(*orbit.elevationDegrees) < 90.0)) throw InputError("orbit: elevation must lie in (-90, 90) degrees");
    Vec3 level = d0 - axis * d0.dot(axis);
    level = level.norm() > 1e-9 ? Vec3(level.normalized()) : perpendicular(axis);
    const double e = *orbit.elevationDegrees * M_PI / 180.0;
    d0 = level * std::cos(e) - axis * std::sin(e);
  }
  if (std::abs(d0.cross(axis).norm()) < 1e-6)
    throw InputError("orbit: the view looks along the up axis, about which it would turn");
  const bool loop = orbit.degrees != 0.0 && std::fmod(std::abs(orbit.degrees), 360.0) == 0.0;
  const double step = (loop               ? orbit.degrees / orbit.frames
                       : orbit.frames > 1 ? orbit.degrees / (orbit.frames - 1)
                                          : 0.0) *
                      M_PI / 180.0;

  // Each frame framed on its own, for the distance (or height) that holds all.
  const bool ortho = spec.projection == Projection::Orthographic;
  double distance = 0.0, height = 0.0;
  std::vector<Vec3> dirs(orbit.frames);
  for (int k = 0; k < orbit.frames; ++k) {
    dirs[k] = turned(d0, axis, step * k);
    CameraSpec own = spec;
    own.eye.reset();
    own.direction = dirs[k];
    own.target = target;
    own.up = axis;
    const Camera c = Camera::frame(own, framing, out.width, out.height);
    distance = std::max(distance, (target - c.eye()).dot(dirs[k]));
    if (ortho) height = std::max(height, c.orthoScale() * out.height);
  }
  if (spec.eye && !ortho) distance = (*spec.eye - target).norm();  // the user's distance
  if (spec.viewHeight) height = *spec.viewHeight;
  for (int k = 0; k < orbit.frames; ++k) {
    CameraSpec c;
    c.projection = spec.projection;
    c.eye = target - dirs[k] * distance;
    c.target = target;
    c.up = axis;
    c.fovDegrees = spec.fovDegrees;
    c.margin = spec.margin;
    if (ortho) c.viewHeight = height;
    out.cameras.push_back(c);
    out.times.push_back(k / fps);
  }
  return out;
}

Vec3 sceneViewDirection(const Scene& scene, const CameraSpec& requested) {
  const CameraSpec c = cameraSpecFor(scene, requested);
  if (c.eye && c.target) return (*c.target - *c.eye).normalized();
  if (c.direction) return c.direction->normalized();
  if (c.eye) return (scene.bounds().center() - *c.eye).normalized();
  return defaultViewDirection();
}

AnimationFrames pathFrames(const PreparedScene& scene, const ViewRequest& base, const CameraPath& path, int frames) {
  if (frames < 1) throw InputError("path: give at least one frame");
  AnimationFrames out;
  const double span = path.end() - path.begin();
  for (int k = 0; k < frames; ++k) {
    const double t = frames > 1 ? span * k / (frames - 1) : 0.0;
    out.cameras.push_back(path.at(path.begin() + t));
    out.times.push_back(t);
  }
  const CameraSpec spec = viewSpecFor(scene, out.cameras.front());
  std::tie(out.width, out.height) = Camera::fittedSize(spec, framingVertices(scene), base.width, base.height);
  return out;
}

}  // namespace silimp
