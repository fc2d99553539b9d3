// Collects the faces of a generated scene with names and outward
// orientation, and remembers which index range each object occupies (the
// scene JSON selects faces by these ranges).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "nurbs/face.hpp"

namespace silimp::scenegen {

class SceneBuilder {
 public:
  // Starts a named object; the faces added until the next begin() belong to it.
  void begin(const std::string& object);
  // Adds a face whose outward normal points away from `inside` at the
  // domain's centre (reversed otherwise).
  void addAwayFrom(const std::string& name, NurbsSurface s, const Vec3& inside,
                   std::shared_ptr<const Trim> trim = nullptr);
  // Adds a face whose outward normal has a positive component along `dir`
  // at the domain's centre; for revolutions: away from their vertical axis
  // through `axisPoint` at the centre's height.
  void addFacing(const std::string& name, NurbsSurface s, const Vec3& dir, std::shared_ptr<const Trim> trim = nullptr);
  void addRevolved(const std::string& name, NurbsSurface s, const Vec3& axisPoint);

  const std::vector<Face>& faces() const { return faces_; }
  // (object name, first face index, last face index), in order.
  const std::vector<std::tuple<std::string, int, int>>& objects() const { return objects_; }

 private:
  void add(const std::string& name, NurbsSurface s, bool flip, std::shared_ptr<const Trim> trim);
  std::vector<Face> faces_;
  std::vector<std::tuple<std::string, int, int>> objects_;
};

}  // namespace silimp::scenegen
