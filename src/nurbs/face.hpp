// A face: a parametric surface (NURBS or subdivision limit patch), the part of
// its domain that is kept (trim), and its orientation. The unit of importance
// maps, seeding and stroke tracing on smooth geometry (paper §2.2, §3).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "nurbs/surface.hpp"
#include "nurbs/trim.hpp"

namespace silimp {

struct Face {
  std::shared_ptr<const ParametricSurface> surface;
  std::shared_ptr<const Trim> trim;  // null: the whole rectangular domain
  bool reversed = false;             // outward normal is -S_u x S_v
  std::string name;
  std::optional<Vec3> color;         // RGB in [0,1] where the file gives one
  int sourceIndex = -1;              // the face's number in its source (file order)

  const NurbsSurface* nurbs() const { return dynamic_cast<const NurbsSurface*>(surface.get()); }
  bool inside(double u, double v) const { return !trim || trim->inside(u, v); }
  // Outward unit normal: N, flipped for reversed faces.
  Vec3 outward(const Vec3& n) const { return reversed ? Vec3(-n) : n; }
};

}  // namespace silimp
