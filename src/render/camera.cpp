#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace silimp {
namespace {

Vec3 unitOrThrow(const Vec3& v, const char* what) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n)) throw InputError(std::string("camera: ") + what + " must be a non-zero vector");
  return v / n;
}

}  // namespace

Vec3 defaultViewDirection() { return -Vec3(0.6, -1.0, 0.75).normalized(); }

CameraSpec cameraSpecFor(const Scene& scene) { return cameraSpecFor(scene, scene.camera); }

std::optional<Vec3> scanFront(const Scene& scene, const Vec3& up) {
  Vec3 sum = Vec3::Zero();
  double area = 0.0;
  for (const SceneObject& o : scene.objects) {
    if (!o.mesh) continue;
    const auto& p = o.mesh->positions;
    for (const Eigen::Vector3i& t : o.mesh->triangles) {
      const Vec3 c = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
      if (!c.allFinite()) continue;
      sum += 0.5 * c;
      area += 0.5 * c.norm();
    }
  }
  const Vec3 level = sum - sum.dot(up) * up;
  if (!(area > 0.0) || !(level.norm() > kScanFrontShare * area)) return std::nullopt;
  return Vec3(level.normalized());
}

CameraSpec cameraSpecFor(const Scene& scene, CameraSpec c) {
  if (!scene.meshesOnly() || c.up) return c;
  c.up = Vec3::UnitY();
  if (!c.direction && !c.eye) {
    c.direction = -Vec3(0.6, 0.75, 1.0).normalized();
    // A scan looks at its scanner: the eye goes to the front it saw, 30
    // degrees round to the right and as high as the default.
    if (const std::optional<Vec3> front = scanFront(scene, Vec3::UnitY())) {
      const double turn = 30.0 * M_PI / 180.0;
      const Vec3 level = std::cos(turn) * *front + std::sin(turn) * Vec3::UnitY().cross(*front);
      const double rise = 0.75 / Vec3(0.6, 0.75, 1.0).norm();
      c.direction = -(std::sqrt(1.0 - rise * rise) * level + rise * Vec3::UnitY());
    }
  }
  const Vec3 d = c.eye && c.target ? Vec3(*c.target - *c.eye) : c.direction ? *c.direction : Vec3(Vec3::Zero());
  if (d.norm() > 0 && std::abs(d.normalized().dot(Vec3::UnitY())) > 0.999) c.up = Vec3::UnitZ();
  return c;
}

Camera Camera::frame(const CameraSpec& spec, std::span<const Vec3> extent, int width, int height) {
  const std::span<const Vec3> one[1] = {extent};
  return frame(spec, std::span<const std::span<const Vec3>>(one), width, height);
}

Camera Camera::frame(const CameraSpec& spec, std::span<const std::span<const Vec3>> parts, int width, int height) {
  if (width < 1 || height < 1) throw InputError("camera: picture size must be at least 1x1 pixels");
  if (!(spec.margin >= 0.0 && spec.margin < 0.5)) throw InputError("camera: margin must be in [0, 0.5)");
  Box3 box;
  for (const auto& part : parts)
    for (const Vec3& p : part) box.add(p);
  if (box.empty()) throw InputError("camera: the scene has no geometry to frame");
  // Every point of every part.
  auto each = [&](auto&& f) {
    for (const auto& part : parts)
      for (const Vec3& p : part) f(p);
  };
  if (!std::isfinite(box.diagonal())) throw InputError("camera: the scene's extent is not finite");
  const double diag = std::max(box.diagonal(), 1e-9 * std::max(1.0, box.hi.cwiseAbs().maxCoeff()));
  const Vec3 centre = box.center();

  Camera c;
  c.projection_ = spec.projection;
  c.width_ = width;
  c.height_ = height;
  c.fovDegrees_ = spec.fovDegrees;

  // Viewing axis.
  Vec3 forward;
  if (spec.eye && spec.target) {
    forward = unitOrThrow(*spec.target - *spec.eye, "target - eye");
  } else if (spec.direction) {
    forward = unitOrThrow(*spec.direction, "view direction");
  } else if (spec.eye) {
    forward = unitOrThrow(centre - *spec.eye, "scene centre - eye");
  } else {
    forward = defaultViewDirection();
  }
  Vec3 upHint = spec.up ? unitOrThrow(*spec.up, "up") : Vec3(Vec3::UnitZ());
  if (!spec.up && std::abs(forward.dot(upHint)) > 0.999) upHint = Vec3::UnitY();
  const Vec3 right = forward.cross(upHint);
  if (right.norm() < 1e-9) throw InputError("camera: the up vector is parallel to the view direction");
  c.forward_ = forward;
  c.right_ = right.normalized();
  c.up_ = c.right_.cross(forward).normalized();

  const double m = 1.0 - 2.0 * spec.margin;
  if (spec.projection == Projection::Orthographic) {
    c.target_ = spec.target ? *spec.target : centre;
    double zmin = HUGE_VAL;
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    each([&](const Vec3& p) {
      const Vec3 q = p - c.target_;
      zmin = std::min(zmin, q.dot(forward));
      const double x = q.dot(c.right_), y = q.dot(c.up_);
      xlo = std::min(xlo, x);
      xhi = std::max(xhi, x);
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
    });
    if (spec.target) {  // keep the given target at the centre
      xhi = std::max(std::abs(xlo), std::abs(xhi));
      xlo = -xhi;
      yhi = std::max(std::abs(ylo), std::abs(yhi));
      ylo = -yhi;
    }
    // The eye plane lies in front of everything (depths stay positive).
    c.eye_ = spec.eye ? *spec.eye : Vec3(c.target_ + forward * (zmin - 0.1 * diag));
    const Vec3 t = c.target_ - c.eye_;
    c.ox_ = t.dot(c.right_) + 0.5 * (xlo + xhi);
    c.oy_ = t.dot(c.up_) + 0.5 * (ylo + yhi);
    double s = std::max((xhi - xlo) / (width * m), (yhi - ylo) / (height * m));
    if (!(s > 0.0)) s = diag / std::max(width, height);
    if (spec.viewHeight) {
      if (!(*spec.viewHeight > 0.0 && std::isfinite(*spec.viewHeight)))
        throw InputError("camera: view height must be a positive number");
      s = *spec.viewHeight / height;
    }
    c.orthoScale_ = s;
  } else {
    if (!(spec.fovDegrees > 0.0 && spec.fovDegrees < 179.0))
      throw InputError("camera: field of view must be in (0, 179) degrees");
    const double tanV = std::tan(0.5 * spec.fovDegrees * M_PI / 180.0);
    const double tanH = tanV * width / height;
    c.focal_ = 0.5 * height / tanV;
    c.cx_ = 0.5 * width;
    c.cy_ = 0.5 * height;
    if (spec.eye) {
      c.eye_ = *spec.eye;
      c.target_ = spec.target ? *spec.target : Vec3(c.eye_ + forward * std::max((centre - c.eye_).dot(forward), 1e-9));
    } else {
      c.target_ = spec.target ? *spec.target : centre;
      // Back away until every point is inside the frame less the margin.
      double dist = 0.0;
      each([&](const Vec3& p) {
        const Vec3 q = p - c.target_;
        const double zc = q.dot(forward);
        dist = std::max({dist, std::abs(q.dot(c.right_)) / (tanH * m) - zc, std::abs(q.dot(c.up_)) / (tanV * m) - zc,
                         0.05 * diag - zc});
      });
      c.eye_ = c.target_ - forward * dist;
    }
    c.near_ = 1e-4 * diag;
  }
  return c;
}

std::pair<int, int> Camera::fittedSize(const CameraSpec& spec, std::span<const std::span<const Vec3>> parts, int width,
                                      int height) {
  if ((width > 0) == (height > 0)) return {width, height};
  // Framed in a square of the given side, the extent's half-sizes about the
  // picture's centre (where the framing centres it) give the proportions.
  const int side = std::max(width, height);
  const Camera c = frame(spec, parts, side, side);
  double hx = 0.0, hy = 0.0;
  for (const auto& part : parts)
    for (const Vec3& p : part) {
      const ScreenPoint s = c.project(p);
      hx = std::max(hx, std::abs(s.x - 0.5 * side));
      hy = std::max(hy, std::abs(s.y - 0.5 * side));
    }
  const double ratio = width > 0 ? hy / std::max(hx, 1e-300) : hx / std::max(hy, 1e-300);
  const int other = static_cast<int>(std::clamp(std::lround(side * ratio), 16L, 16384L));
  return width > 0 ? std::pair{width, other} : std::pair{other, height};
}

ScreenPoint Camera::project(const Vec3& p) const {
  const Vec3 q = p - eye_;
  const double z = q.dot(forward_);
  if (projection_ == Projection::Orthographic)
    return {(q.dot(right_) - ox_) / orthoScale_ + 0.5 * width_, 0.5 * height_ - (q.dot(up_) - oy_) / orthoScale_, z};
  const double zz = std::max(z, near_);
  return {cx_ + focal_ * q.dot(right_) / zz, cy_ - focal_ * q.dot(up_) / zz, z};
}

Vec3 Camera::unproject(double x, double y, double depth) const {
  if (projection_ == Projection::Orthographic)
    return eye_ + right_ * ((x - 0.5 * width_) * orthoScale_ + ox_) + up_ * ((0.5 * height_ - y) * orthoScale_ + oy_) +
           forward_ * depth;
  return eye_ + right_ * ((x - cx_) / focal_ * depth) + up_ * ((cy_ - y) / focal_ * depth) + forward_ * depth;
}

double Camera::pixelSize(double depth) const {
  return projection_ == Projection::Orthographic ? orthoScale_ : std::max(depth, near_) / focal_;
}

Vec3 Camera::toViewer(const Vec3& p) const {
  if (projection_ == Projection::Orthographic) return -forward_;
  const Vec3 d = eye_ - p;
  const double n = d.norm();
  return n > 0.0 ? Vec3(d / n) : Vec3(-forward_);
}

ViewSpec Camera::view() const {
  ViewSpec v;
  v.projection = projection_;
  v.direction = forward_;
  v.eye = eye_;
  return v;
}

}  // namespace silimp
