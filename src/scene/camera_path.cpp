#include "scene/camera_path.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace silimp {
namespace {

// The Catmull-Rom tangent at key i for uneven times: the time-weighted mean
// of the two neighbouring slopes (one-sided at the ends).
template <class T>
T tangent(const std::vector<double>& t, const std::vector<T>& p, std::size_t i) {
  const std::size_t n = p.size();
  if (i == 0) return (p[1] - p[0]) / (t[1] - t[0]);
  if (i == n - 1) return (p[n - 1] - p[n - 2]) / (t[n - 1] - t[n - 2]);
  const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
  return ((p[i] - p[i - 1]) * (h1 / h0) + (p[i + 1] - p[i]) * (h0 / h1)) / (h0 + h1);
}

// Cubic Hermite on segment [t[i], t[i+1]] at time x.
template <class T>
T hermite(const std::vector<double>& t, const std::vector<T>& p, std::size_t i, double x) {
  const double h = t[i + 1] - t[i], s = (x - t[i]) / h, s2 = s * s, s3 = s2 * s;
  const T m0 = tangent(t, p, i) * h, m1 = tangent(t, p, i + 1) * h;
  return p[i] * (2 * s3 - 3 * s2 + 1) + m0 * (s3 - 2 * s2 + s) + p[i + 1] * (-2 * s3 + 3 * s2) + m1 * (s3 - s2);
}

}  // namespace

CameraPath::CameraPath(std::vector<CameraKey> keys, const Vec3& sceneUp, const std::string& where)
    : keys_(std::move(keys)) {
  if (keys_.size() < 2) throw InputError(where + ": a camera path needs at least two keys");
  const CameraSpec& first = keys_.front().camera;
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    const std::string at = where + ": key " + std::to_string(i);
    CameraSpec& c = keys_[i].camera;
    if (!std::isfinite(keys_[i].time)) throw InputError(at + ": time must be finite");
    if (i > 0 && !(keys_[i].time > keys_[i - 1].time)) throw InputError(at + ": times must increase");
    if (!c.eye || !c.target) throw InputError(at + ": give both \"eye\" and \"target\"");
    if (!((*c.target - *c.eye).norm() > 0.0)) throw InputError(at + ": eye and target coincide");
    if (c.projection != first.projection) throw InputError(at + ": every key must have the same projection");
    if (c.viewHeight.has_value() != first.viewHeight.has_value())
      throw InputError(at + ": give \"view_height\" on every key or on none");
    if (!c.up) c.up = sceneUp;
  }
}

CameraSpec CameraPath::at(double time) const {
  const double x = std::clamp(time, begin(), end());
  std::vector<double> t;
  std::vector<Vec3> eye, target, up;
  std::vector<double> fov, height, margin;
  for (const CameraKey& k : keys_) {
    t.push_back(k.time);
    eye.push_back(*k.camera.eye);
    target.push_back(*k.camera.target);
    up.push_back(k.camera.up->normalized());
    fov.push_back(k.camera.fovDegrees);
    height.push_back(k.camera.viewHeight.value_or(1.0));
    margin.push_back(k.camera.margin);
  }
  const std::size_t i = std::min<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin(), t.size() - 1) - 1;
  CameraSpec c;
  c.projection = keys_.front().camera.projection;
  c.eye = hermite(t, eye, i, x);
  c.target = hermite(t, target, i, x);
  c.up = hermite(t, up, i, x);
  c.fovDegrees = std::clamp(hermite(t, fov, i, x), 1.0, 170.0);
  c.margin = std::clamp(hermite(t, margin, i, x), 0.0, 0.45);
  if (keys_.front().camera.viewHeight) c.viewHeight = std::max(hermite(t, height, i, x), 1e-12 * height[i]);
  return c;
}

}  // namespace silimp
