// Rectangular parameter domains of surfaces and their pieces: the (u, v)
// space in which importance maps, seeds and strokes live (paper §2.2, §3).
#pragma once

#include <algorithm>

#include "core/vec.hpp"

namespace silimp {

// Rectangular parameter domain [u0,u1] x [v0,v1].
struct Domain {
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
  double width() const { return u1 - u0; }
  double height() const { return v1 - v0; }
  Vec2 center() const { return {0.5 * (u0 + u1), 0.5 * (v0 + v1)}; }
  bool contains(double u, double v) const { return u >= u0 && u <= u1 && v >= v0 && v <= v1; }
  Vec2 clamp(Vec2 p) const {
    return {std::min(std::max(p.x(), u0), u1), std::min(std::max(p.y(), v0), v1)};
  }
};

}  // namespace silimp
