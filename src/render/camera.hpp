// The camera: orthographic or perspective projection of the scene onto the
// output picture, with automatic framing. Gives the ViewSpec that
// view-dependent strokes use (paper §3) and the world -> pixel map. Plumbing.
#pragma once

#include <optional>
#include <span>
#include <utility>

#include "core/vec.hpp"
#include "scene/scene.hpp"
#include "scene/view.hpp"

namespace silimp {

// Screen position in output pixels (x right, y down, origin at the top-left
// corner of the picture) and depth: the distance along the viewing axis
// from the eye plane (orthographic) or the eye (perspective).
struct ScreenPoint {
  double x = 0, y = 0, depth = 0;
};

class Camera {
 public:
  Camera() = default;

  // Resolves a CameraSpec for a picture of width x height pixels. `extent`
  // are points the picture must show (e.g. tessellation vertices); unset
  // fields of the spec are chosen so that they fill the frame less the
  // margin. Defaults: a 3/4 view from above-front, +z up (+y when looking
  // along z). Throws InputError for contradictory or degenerate settings
  // (zero direction, eye == target, up parallel to the view, bad fov).
  static Camera frame(const CameraSpec& spec, std::span<const Vec3> extent, int width, int height);
  // The same over several point lists (e.g. one per tessellated part).
  static Camera frame(const CameraSpec& spec, std::span<const std::span<const Vec3>> extent, int width, int height);
  // A picture size with the framed extent's proportions when one side is
  // given and the other is 0 (both given: unchanged): the other side
  // follows, within [16, 16384] pixels, so the margin holds all round.
  static std::pair<int, int> fittedSize(const CameraSpec& spec, std::span<const std::span<const Vec3>> extent,
                                        int width, int height);

  Projection projection() const { return projection_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Unit vectors of the camera frame: right, up (on screen) and forward
  // (into the scene).
  const Vec3& right() const { return right_; }
  const Vec3& up() const { return up_; }
  const Vec3& forward() const { return forward_; }
  const Vec3& eye() const { return eye_; }  // perspective centre; orthographic: a point on the eye plane
  const Vec3& target() const { return target_; }
  double fovDegrees() const { return fovDegrees_; }
  // Orthographic: world units per output pixel.
  double orthoScale() const { return orthoScale_; }
  // Perspective: focal length in pixels.
  double focal() const { return focal_; }
  // Smallest depth that is drawn (perspective; 0 for orthographic).
  double nearDepth() const { return near_; }

  ScreenPoint project(const Vec3& p) const;
  // The point at output pixel (x, y) and the given depth (inverse of project).
  Vec3 unproject(double x, double y, double depth) const;
  // Depth of p (without projecting).
  double depthOf(const Vec3& p) const { return (p - eye_).dot(forward_); }
  // World size of one output pixel at a given depth.
  double pixelSize(double depth) const;
  // Unit direction from p towards the viewer.
  Vec3 toViewer(const Vec3& p) const;

  // What view-dependent strokes need.
  ViewSpec view() const;

 private:
  Projection projection_ = Projection::Orthographic;
  int width_ = 1, height_ = 1;
  Vec3 right_ = Vec3::UnitX(), up_ = Vec3::UnitY(), forward_ = -Vec3::UnitZ();
  Vec3 eye_ = Vec3::Zero(), target_ = Vec3::Zero();
  double fovDegrees_ = 35.0;
  double orthoScale_ = 1.0;      // world per pixel
  double cx_ = 0.5, cy_ = 0.5;   // pixel position of the optical axis
  double ox_ = 0.0, oy_ = 0.0;   // orthographic: camera-plane coordinates of the picture centre
  double focal_ = 1.0;
  double near_ = 0.0;
};

// The default view direction (from the viewer into the scene): from
// above-front-right, looking down about 35 degrees, for +z up.
Vec3 defaultViewDirection();

// The scene's camera with its up axis settled: scenes made of meshes only
// are taken as +y up (the OBJ/PLY convention: bunny, armadillo, cow), the
// rest as +z up (CAD); an unset view direction is then the 3/4 view from
// above-front for that up axis. The front of a scan (scanFront) is the side
// its scanner saw; other shapes face -y (z up) or +z (y up), which a view
// then turns to their most detailed side (viewSpecFor, render/front_view.hpp).
// Set fields are kept.
CameraSpec cameraSpecFor(const Scene& scene);
// The same for another camera of the scene's (another view).
CameraSpec cameraSpecFor(const Scene& scene, CameraSpec camera);

// A scan is open where the scanner did not see: its area-weighted normal sum
// (which is zero for a closed surface) points to the side that was seen. The
// horizontal part of that sum over the scene's meshes, as a unit vector, when
// it exceeds kScanFrontShare of their area; none otherwise (a closed mesh,
// or one open at its base only).
inline constexpr double kScanFrontShare = 0.1;
std::optional<Vec3> scanFront(const Scene& scene, const Vec3& up);

}  // namespace silimp
