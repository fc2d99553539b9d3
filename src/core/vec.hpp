// Small fixed-size vector types shared by every layer.
// Eigen's fixed-size types; no paper section (plumbing).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace silimp {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

// Axis-aligned box; empty until a point is added.
struct Box3 {
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  bool empty() const { return lo.x() > hi.x(); }
  void add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Box3& b) {
    if (!b.empty()) { add(b.lo); add(b.hi); }
  }
  Vec3 center() const { return 0.5 * (lo + hi); }
  double diagonal() const { return empty() ? 0.0 : (hi - lo).norm(); }
};

}  // namespace silimp
