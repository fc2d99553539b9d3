// Moving scene objects: transforms are baked into the geometry at load time
// (exact for NURBS, whose poles transform; meshes are rebuilt). Plumbing.
#pragma once

#include "scene/scene.hpp"

namespace silimp {

// Applies xf to every face and the mesh of obj. A mirroring transform
// (negative determinant) flips faces' `reversed` so outward stays outward.
void transformObject(SceneObject& obj, const Eigen::Affine3d& xf);

}  // namespace silimp
