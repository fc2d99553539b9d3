// The kinds of line a drawing is made of: named in the style, the scene
// JSON, the command line, the pen table and the lines JSON alike.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace silimp {

enum class StrokeKind {
  Silhouette,
  Boundary,
  Crease,
  Isocline,
  Orthocline,
  Curvature,
  Isoparametric,
  Suggestive,  // suggestive contours (view-dependent feature lines)
  Ridge,       // ridges and valleys (view-independent feature lines)
  Valley
};
constexpr int kStrokeKindCount = 10;

// "silhouette", "boundary", "crease", "isocline", "orthocline", "curvature", "isoparametric",
// "suggestive", "ridge", "valley".
std::string_view strokeKindName(StrokeKind k);
// The kind with that name; none for any other text.
std::optional<StrokeKind> strokeKindNamed(std::string_view name);
// Every kind's name, in order, joined by ", " (for messages).
std::string strokeKindNames();

}  // namespace silimp
