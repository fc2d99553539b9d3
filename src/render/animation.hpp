// The cameras of an animation's frames (silimp animate, docs/animation.md):
// an orbit about the scene's up axis, or a keyframed path. Each camera is
// set in full (eye, target, up, and the field of view or the orthographic
// view height), so no frame is framed on its own: the scale holds from
// frame to frame, and each frame is a `render` of its camera.
#pragma once

#include <optional>
#include <vector>

#include "render/render_scene.hpp"
#include "scene/camera_path.hpp"

namespace silimp {

struct Orbit {
  double degrees = 360.0;                  // about the up axis through the target; negative: clockwise from above
  std::optional<double> elevationDegrees;  // the view's angle down from the horizontal (unset: the base view's)
  int frames = 120;
};

struct AnimationFrames {
  std::vector<CameraSpec> cameras;  // one per frame
  std::vector<double> times;        // seconds from the first frame's
  int width = 0, height = 0;        // the picture size every frame shares
};

// The base view's camera (as `render` frames it) turned about the up axis
// through its target. The eye keeps the greatest distance, or the
// orthographic picture the greatest height, that any frame's own framing
// asks for, so the whole orbit keeps one scale with the scene inside the
// frame. A whole number of turns steps by degrees / frames (the loop does
// not repeat its first frame); otherwise the first and last frames are the
// orbit's ends. Frame times are k / fps.
AnimationFrames orbitFrames(const PreparedScene& scene, const ViewRequest& base, const Orbit& orbit, double fps);

// The direction an animation's importance strokes follow isoclines of when
// the style gives none (Style::isoclineDirection): the scene's own view
// direction for `requested` (its camera's, else the 3/4 view from
// above-front for its up axis), before a view turns to the shape's front.
Vec3 sceneViewDirection(const Scene& scene, const CameraSpec& requested);

// `frames` cameras at even times over the path (frames >= 2; 1: its start).
AnimationFrames pathFrames(const PreparedScene& scene, const ViewRequest& base, const CameraPath& path, int frames);

}  // namespace silimp
