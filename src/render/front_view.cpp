#include "render/front_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace silimp {
namespace {

constexpr int kCandidates = 8;

// Calls take(object, area, unit outward normal, normalised importance) for
// every triangle of the scene with a normal: the faces' framing triangles
// (importance sampled at each one's centre) and the meshes' own; importance
// 0 on objects that take none.
template <class Take>
void eachTriangle(const PreparedScene& scene, Take&& take) {
  for (const SurfacePart& s : scene.surfaces()) {
    if (!s.framing) continue;
    const FaceTessellation& t = *s.framing;
    for (const Eigen::Vector3i& f : t.triangles) {
      const Vec3 n = t.normals[f[0]] + t.normals[f[1]] + t.normals[f[2]];
      const double area =
          0.5 * (t.positions[f[1]] - t.positions[f[0]]).cross(t.positions[f[2]] - t.positions[f[0]]).norm();
      if (!(n.squaredNorm() > 0.0) || !std::isfinite(area)) continue;
      const Vec2 uv = (t.uv[f[0]] + t.uv[f[1]] + t.uv[f[2]]) / 3.0;
      take(s.object, area, Vec3(n.normalized()), s.importance ? s.importance->sample(uv.x(), uv.y()) : 0.0);
    }
  }
  for (const MeshPart& m : scene.meshes()) {
    const FaceGeometry& g = *m.data.faces;
    for (std::size_t t = 0; t < g.normals.size(); ++t)
      if (g.normals[t].squaredNorm() > 0.0)
        take(m.object, g.areas[t], g.normals[t], m.importance ? double(m.importance->triangleNormalized[t]) : 0.0);
  }
}

// The importance each view in `views` sees (visibleImportance), in one pass:
// per object, both the front-facing sum and the two-sided one, and its
// area-weighted normal sum, which says afterwards which of the two counts.
// An object is open (a sheet, a scan) when that sum does not cancel as a
// closed surface's does, by the share scanFront uses; it is drawn from
// either side alike.
template <std::size_t K>
std::array<double, K> seenBy(const PreparedScene& scene, const std::array<Vec3, K>& views) {
  struct Seen {
    Vec3 normalSum = Vec3::Zero();
    double area = 0.0;
    std::array<double, K> front{}, both{};
  };
  std::vector<Seen> seen(scene.scene().objects.size());
  eachTriangle(scene, [&](int object, double area, const Vec3& n, double importance) {
    Seen& o = seen[object];
    o.normalSum += area * n;
    o.area += area;
    const double w = area * importance;
    if (!(w > 0.0)) return;
    for (std::size_t k = 0; k < K; ++k) {
      const double c = -n.dot(views[k]);  // cos(normal, towards the viewer)
      o.front[k] += w * std::max(0.0, c);
      o.both[k] += w * std::abs(c);
    }
  });
  std::array<double, K> total{};
  for (const Seen& o : seen) {
    const bool open = o.normalSum.norm() > kScanFrontShare * o.area;
    for (std::size_t k = 0; k < K; ++k) total[k] += open ? o.both[k] : o.front[k];
  }
  return total;
}

}  // namespace

double visibleImportance(const PreparedScene& scene, const Vec3& forward) {
  return seenBy<1>(scene, {forward})[0];
}

Vec3 frontView(const PreparedScene& scene, const Vec3& up, const Vec3& forward) {
  const Vec3 u = up.normalized();
  // A horizontal frame from the world axis most nearly level.
  Eigen::Index axis = 0;
  u.cwiseAbs().minCoeff(&axis);
  Vec3 a = Vec3::Unit(axis) - u[axis] * u;
  if (!(a.norm() > 1e-9) || !forward.allFinite()) return forward;
  a.normalize();
  const Vec3 b = u.cross(a);
  const double x = forward.dot(a), y = forward.dot(b), z = forward.dot(u);
  const std::array<std::array<double, 2>, kCandidates> level{
      {{x, y}, {-x, y}, {x, -y}, {-x, -y}, {y, x}, {-y, x}, {y, -x}, {-y, -x}}};
  std::array<Vec3, kCandidates> view;
  for (int k = 0; k < kCandidates; ++k) view[k] = level[k][0] * a + level[k][1] * b + z * u;
  const std::array<double, kCandidates> seen = seenBy(scene, view);
  const double best = *std::max_element(seen.begin(), seen.end());
  if (!(best > 0.0)) return forward;
  int pick = 0;
  for (int k = 1; k < kCandidates; ++k) {
    if (seen[k] < kFrontShare * best) continue;
    if (seen[pick] < kFrontShare * best || view[k].dot(forward) > view[pick].dot(forward)) pick = k;
  }
  return view[pick];
}

CameraSpec viewSpecFor(const PreparedScene& scene, const CameraSpec& requested) {
  CameraSpec spec = cameraSpecFor(scene.scene(), requested);
  if (requested.direction || requested.eye) return spec;
  const Vec3 up = spec.up.value_or(Vec3::UnitZ());
  if (scanFront(scene.scene(), up)) return spec;
  spec.direction = frontView(scene, up, spec.direction.value_or(defaultViewDirection()));
  return spec;
}

}  // namespace silimp
