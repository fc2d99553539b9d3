#include "render/front_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace silimp {
namespace {

constexpr int kCandidates = 8;

// Per object: whether it is open like a sheet or a scan, its area-weighted
// normals not cancelling as a closed surface's do (by the share scanFront
// uses). An open object is drawn from either side alike, so it is seen from
// both.
std::vector<std::uint8_t> openObjects(const PreparedScene& scene) {
  const std::size_t n = scene.scene().objects.size();
  std::vector<Vec3> sum(n, Vec3::Zero());
  std::vector<double> area(n, 0.0);
  for (const SurfacePart& s : scene.surfaces()) {
    if (!s.framing) continue;
    const FaceTessellation& t = *s.framing;
    for (const Eigen::Vector3i& f : t.triangles) {
      const Vec3 n3 = t.normals[f[0]] + t.normals[f[1]] + t.normals[f[2]];
      const double a =
          0.5 * (t.positions[f[1]] - t.positions[f[0]]).cross(t.positions[f[2]] - t.positions[f[0]]).norm();
      if (!(n3.squaredNorm() > 0.0) || !std::isfinite(a)) continue;
      sum[s.object] += a * n3.normalized();
      area[s.object] += a;
    }
  }
  for (const MeshPart& m : scene.meshes()) {
    const FaceGeometry& g = *m.data.faces;
    for (std::size_t t = 0; t < g.normals.size(); ++t) {
      sum[m.object] += g.areas[t] * g.normals[t];
      area[m.object] += g.areas[t];
    }
  }
  std::vector<std::uint8_t> open(n);
  for (std::size_t o = 0; o < n; ++o) open[o] = sum[o].norm() > kScanFrontShare * area[o];
  return open;
}

// Calls take(weight, unit normal, both sides) for every triangle with
// importance: area x normalised importance, its outward normal, and whether
// its object is seen from both sides.
template <class Take>
void eachImportantTriangle(const PreparedScene& scene, Take&& take) {
  const std::vector<std::uint8_t> open = openObjects(scene);
  for (const SurfacePart& s : scene.surfaces()) {
    if (!s.importance || !s.framing) continue;
    const FaceTessellation& t = *s.framing;
    for (const Eigen::Vector3i& f : t.triangles) {
      const Vec3 n = t.normals[f[0]] + t.normals[f[1]] + t.normals[f[2]];
      const double area =
          0.5 * (t.positions[f[1]] - t.positions[f[0]]).cross(t.positions[f[2]] - t.positions[f[0]]).norm();
      const Vec2 uv = (t.uv[f[0]] + t.uv[f[1]] + t.uv[f[2]]) / 3.0;
      const double w = area * s.importance->sample(uv.x(), uv.y());
      if (w > 0.0 && n.squaredNorm() > 0.0) take(w, Vec3(n.normalized()), open[s.object] != 0);
    }
  }
  for (const MeshPart& m : scene.meshes()) {
    if (!m.importance) continue;
    const FaceGeometry& g = *m.data.faces;
    for (std::size_t t = 0; t < g.normals.size(); ++t) {
      const double w = g.areas[t] * m.importance->triangleNormalized[t];
      if (w > 0.0 && g.normals[t].squaredNorm() > 0.0) take(w, g.normals[t], open[m.object] != 0);
    }
  }
}

// The share of a triangle's weight a view sees: cos(normal, towards the
// viewer) when it faces the viewer (or either way when both sides count).
double seenShare(const Vec3& n, const Vec3& forward, bool bothSides) {
  const double c = -n.dot(forward);
  return bothSides ? std::abs(c) : std::max(0.0, c);
}

}  // namespace

double visibleImportance(const PreparedScene& scene, const Vec3& forward) {
  double sum = 0.0;
  eachImportantTriangle(scene, [&](double w, const Vec3& n, bool both) { sum += w * seenShare(n, forward, both); });
  return sum;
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
  std::array<double, kCandidates> seen{};
  eachImportantTriangle(scene, [&](double w, const Vec3& n, bool both) {
    for (int k = 0; k < kCandidates; ++k) seen[k] += w * seenShare(n, view[k], both);
  });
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
