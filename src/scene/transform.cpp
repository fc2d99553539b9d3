#include "scene/transform.hpp"

#include "nurbs/transformed_surface.hpp"

namespace silimp {

void transformObject(SceneObject& obj, const Eigen::Affine3d& xf) {
  const bool mirror = xf.linear().determinant() < 0.0;
  for (Face& f : obj.faces) {
    if (const NurbsSurface* s = f.nurbs())
      f.surface = std::make_shared<NurbsSurface>(s->transformed(xf));
    else
      f.surface = std::make_shared<TransformedSurface>(f.surface, xf);
    if (mirror) f.reversed = !f.reversed;
  }
  if (obj.mesh) {
    auto m = std::make_shared<TriMesh>(*obj.mesh);
    for (Vec3& p : m->positions) p = xf * p;
    // A mirror turns counter-clockwise triangles clockwise: swap two corners.
    if (mirror)
      for (auto& t : m->triangles) std::swap(t[1], t[2]);
    obj.mesh = m;
  }
}

}  // namespace silimp
