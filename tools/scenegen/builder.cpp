#include "builder.hpp"

namespace silimp::scenegen {
namespace {

SurfacePoint centre(const NurbsSurface& s) {
  const Vec2 c = s.domain().center();
  return s.evaluate(c.x(), c.y());
}

}  // namespace

void SceneBuilder::begin(const std::string& object) {
  const int n = static_cast<int>(faces_.size());
  objects_.emplace_back(object, n, n - 1);
}

void SceneBuilder::add(const std::string& name, NurbsSurface s, bool flip, std::shared_ptr<const Trim> trim) {
  Face f;
  f.surface = std::make_shared<NurbsSurface>(std::move(s));
  f.trim = std::move(trim);
  f.reversed = flip;
  f.name = name;
  f.sourceIndex = static_cast<int>(faces_.size());
  faces_.push_back(std::move(f));
  std::get<2>(objects_.back()) = static_cast<int>(faces_.size()) - 1;
}

void SceneBuilder::addAwayFrom(const std::string& name, NurbsSurface s, const Vec3& inside,
                               std::shared_ptr<const Trim> trim) {
  const SurfacePoint c = centre(s);
  add(name, std::move(s), c.f.n.dot(c.d.p - inside) < 0.0, std::move(trim));
}

void SceneBuilder::addFacing(const std::string& name, NurbsSurface s, const Vec3& dir,
                             std::shared_ptr<const Trim> trim) {
  const SurfacePoint c = centre(s);
  add(name, std::move(s), c.f.n.dot(dir) < 0.0, std::move(trim));
}

void SceneBuilder::addRevolved(const std::string& name, NurbsSurface s, const Vec3& axisPoint) {
  const SurfacePoint c = centre(s);
  const Vec3 inside(axisPoint.x(), axisPoint.y(), c.d.p.z());
  add(name, std::move(s), c.f.n.dot(c.d.p - inside) < 0.0, nullptr);
}

}  // namespace silimp::scenegen
