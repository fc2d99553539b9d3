// The front of a closed shape, for the default view: the side that shows the
// most silhouette importance (paper §2), so that a part's detailed side or a
// figure's face is drawn rather than its plain back or its end.
#pragma once

#include "core/vec.hpp"
#include "prepared/prepared_scene.hpp"
#include "render/camera.hpp"

namespace silimp {

// The importance a view from `forward` (the direction from the viewer into
// the scene) sees, counting occlusion out: the sum over triangles facing the
// viewer of area x normalised importance x cos(normal, towards the viewer).
// An open object (a sheet, a scan: its area-weighted normals sum to more
// than kScanFrontShare of its area) counts both sides. Surfaces count their
// framing triangles (importance sampled at each one's centre), meshes their
// own. Zero for objects that take no importance.
double visibleImportance(const PreparedScene& scene, const Vec3& forward);

// A candidate must see at least this share of the best one's importance.
inline constexpr double kFrontShare = 0.85;

// The default view `forward`, or one of its mirror images at the same height
// about the up axis: reflected across the vertical planes through the world
// axes and the diagonals between them (eight azimuths in all, mirror images
// of the object's bounding box). Of those that see at least kFrontShare of
// the most visibleImportance, the one nearest `forward`: a symmetric shape
// keeps the default, and only a clearly better side turns the view.
Vec3 frontView(const PreparedScene& scene, const Vec3& up, const Vec3& forward);

// The camera of a view: cameraSpecFor, with a view direction left unset
// turned to frontView, unless the scene is a scan (scanFront: it faces the
// side its scanner saw).
CameraSpec viewSpecFor(const PreparedScene& scene, const CameraSpec& requested);

}  // namespace silimp
