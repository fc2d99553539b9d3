#include "strokes/stroke.hpp"

namespace silimp {

std::string_view strokeKindName(StrokeKind k) {
  switch (k) {
    case StrokeKind::Silhouette: return "silhouette";
    case StrokeKind::Boundary: return "boundary";
    case StrokeKind::Crease: return "crease";
    case StrokeKind::Isocline: return "isocline";
    case StrokeKind::Orthocline: return "orthocline";
    case StrokeKind::Curvature: return "curvature";
    case StrokeKind::Isoparametric: return "isoparametric";
  }
  return "unknown";
}

}  // namespace silimp
