// A scene to draw: loaded from any file `silimp render` reads (STEP, IGES,
// IRIT, scene JSON, meshes...), from scene JSON text, or from mesh arrays.
// Cheap to copy: copies share the geometry, and a change made to one copy
// (setStyle, setLight) does not reach the others.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "silimp/export.hpp"

namespace silimp::api {

using Vec3 = std::array<double, 3>;
using Vec2 = std::array<double, 2>;

// A view: unset fields are chosen by framing the scene, as `silimp render` does.
struct Camera {
  enum class Projection { Orthographic, Perspective };
  Projection projection = Projection::Orthographic;
  std::optional<Vec3> direction;  // orthographic: from the viewer into the scene
  std::optional<Vec3> eye, target, up;
  double fov = 35.0;                // perspective: vertical field of view, degrees
  double margin = 0.05;             // framing: share of the frame left empty
  int width = 1024, height = 1024;  // pixels; one side 0: the framed scene's proportions
};

struct ObjectInfo {
  std::string name, source;
  int faces = 0;      // smooth faces (NURBS, subdivision limit, Bezier patches)
  int triangles = 0;  // of its mesh, if any
  bool transparent = false;
  std::vector<std::string> warnings;  // what loading skipped, and why
};

class SILIMP_API Scene {
 public:
  // Any file `silimp render` takes. Error (status 2) naming the file otherwise.
  static Scene load(const std::string& path);
  // Scene JSON (docs/scenes.md); files it names resolve against path's folder.
  static Scene fromJson(const std::string& text, const std::string& path = "scene.json");
  // A triangle mesh: x, y, z per vertex and three vertex indices per triangle.
  static Scene fromMesh(std::span<const double> vertices, std::span<const std::int32_t> triangles,
                        const std::string& name = "mesh");

  const std::string& path() const;
  // Its length unit's short name ("mm", "in", ...); empty for a lone file
  // that states none (a mesh, IRIT). Coordinates are in it, as the file has them.
  const std::string& unit() const;
  std::vector<ObjectInfo> objects() const;
  int faceCount() const;
  std::array<Vec3, 2> bounds() const;  // lowest and highest corner
  // The scene's own camera and picture size (from its JSON, or defaults).
  Camera camera() const;

  // Lays the keys of a scene JSON "style" object over the style, e.g.
  // {"preset": "technical", "seed": 7} (docs/scenes.md lists them).
  void setStyle(const std::string& json);
  // One light, towards `direction` (the style's shading strokes follow it).
  void setLight(const Vec3& direction, double intensity = 1.0);

  struct Data;  // the library's own scene
  const Data& data() const { return *d_; }

 private:
  explicit Scene(std::shared_ptr<Data> d);
  Data& own();  // a copy of the data when another Scene shares it
  std::shared_ptr<Data> d_;
};

}  // namespace silimp::api
