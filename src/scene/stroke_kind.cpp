#include "scene/stroke_kind.hpp"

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
    case StrokeKind::Suggestive: return "suggestive";
    case StrokeKind::Ridge: return "ridge";
    case StrokeKind::Valley: return "valley";
  }
  return "unknown";
}

std::optional<StrokeKind> strokeKindNamed(std::string_view name) {
  for (int k = 0; k < kStrokeKindCount; ++k)
    if (strokeKindName(static_cast<StrokeKind>(k)) == name) return static_cast<StrokeKind>(k);
  return std::nullopt;
}

std::string strokeKindNames() {
  std::string s;
  for (int k = 0; k < kStrokeKindCount; ++k) (s += k ? ", " : "") += strokeKindName(static_cast<StrokeKind>(k));
  return s;
}

}  // namespace silimp
