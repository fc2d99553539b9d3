// The parts of a prepared scene: every smooth face and every triangle mesh of
// the scene's objects, each addressed by a PartId. Plumbing for paper §3–4.
#pragma once

#include <compare>

namespace silimp {

enum class PartKind { Surface, Mesh };

// A part's place in PreparedScene's flat list (objects in order; an
// object's faces first, then its mesh).
struct PartId {
  int index = 0;
  friend auto operator<=>(PartId, PartId) = default;
};

}  // namespace silimp
