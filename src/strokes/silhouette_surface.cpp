#include "strokes/silhouette_surface.hpp"

#include <algorithm>
#include <cmath>

namespace silimp {

double silhouetteFunction(const ViewSpec& view, const SurfacePoint& p) {
  if (view.projection == Projection::Orthographic) return p.f.n.dot(view.direction);
  const Vec3 w = p.d.p - view.eye;
  const double r = w.norm();
  return r > 0.0 ? p.f.n.dot(w) / r : 0.0;
}

StrokeLevel silhouetteLevel(const ViewSpec& view) {
  StrokeLevel level;
  level.d = view.direction;
  if (view.projection == Projection::Perspective) level.eye = view.eye;
  return level;
}

namespace {

// The silhouette function as a field: analytic partials, nodes from the
// first-order grid evaluator, and patches skipped by their normal cones.
class SilhouetteField : public FaceField {
 public:
  explicit SilhouetteField(const ViewSpec& view) : view_(view) {}

  FieldValue at(const Vec2&, const SurfacePoint& sp) const override { return {silhouetteFunction(view_, sp)}; }

  void row(const ParametricSurface& s, std::span<const double> us, double v,
           std::span<FieldValue> out) const override {
    std::vector<SurfaceDerivs> d(us.size());
    s.derivsGrid(us, std::span<const double>(&v, 1), d, 1);  // first order: only the normal is needed
    for (std::size_t a = 0; a < us.size(); ++a) {
      SurfacePoint sp;
      sp.d = d[a];
      sp.f = normalFrame(d[a]);
      if (sp.f.degenerate) sp = s.evaluate(us[a], v);  // the limit normal at a pole
      out[a] = {silhouetteFunction(view_, sp)};
    }
  }

  Inclination partials(const ParametricSurface&, const Vec2&, const SurfacePoint& sp, const Vec3&) const override {
    return levelFunction(silhouetteLevel(view_), sp);
  }

  bool mayHold(const PatchBounds& pb) const override {
    if (view_.projection == Projection::Orthographic) return pb.cone.maySilhouette(view_.direction);
    // Every line of sight to the patch lies in the cone from the eye around
    // its box; a normal can be orthogonal to one of them only if the normal
    // cone widened by that cone's half-angle meets the great circle
    // orthogonal to its axis.
    const Vec3 c = pb.box.center();
    const double radius = 0.5 * (pb.box.hi - pb.box.lo).norm(), dist = (c - view_.eye).norm();
    if (!(dist > radius)) return true;
    NormalCone wide = pb.cone;
    wide.halfAngle += std::asin(radius / dist);
    return wide.maySilhouette((c - view_.eye) / dist);
  }

  int cells(const PatchBounds& pb) const override { return cellsByTurning(pb); }

 private:
  const ViewSpec& view_;
};

}  // namespace

std::vector<std::vector<StrokeVertex>> surfaceSilhouettes(const Face& face, std::span<const PatchBounds> patches,
                                                          const ViewSpec& view, const SilhouetteOptions& options) {
  return zeroSet(face, patches, SilhouetteField(view), options);
}

std::vector<std::vector<StrokeVertex>> surfaceSilhouettes(const Face& face, const ViewSpec& view,
                                                          const SilhouetteOptions& options) {
  return surfaceSilhouettes(face, face.surface->patches(), view, options);
}

}  // namespace silimp
