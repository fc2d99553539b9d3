#include "render/lines_json.hpp"

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"

namespace silimp {
namespace {

nlohmann::json vec3(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

std::string linesJson(const Camera& camera, const PreparedScene& scene, const std::vector<Stroke>& strokes,
                      const std::vector<StrokePiece>& pieces) {
  using nlohmann::json;
  const ViewSpec view = camera.view();
  json j;
  j["view"] = {{"projection", view.projection == Projection::Orthographic ? "orthographic" : "perspective"},
               {"direction", vec3(view.direction)},
               {"eye", vec3(view.eye)},
               {"width", camera.width()},
               {"height", camera.height()}};
  json list = json::array();
  for (const StrokePiece& piece : pieces) {
    if (!piece.visible || piece.stroke < 0 || piece.stroke >= static_cast<int>(strokes.size())) continue;
    const Stroke& s = strokes[piece.stroke];
    json e;
    e["type"] = std::string(strokeKindName(s.kind));
    e["part"] = s.part.index;
    e["object"] = scene.objectOf(s.part);
    if (s.line) e["line"] = *s.line;
    json p3 = json::array(), p2 = json::array();
    for (std::size_t i = 0; i < piece.points.size(); ++i) {
      p3.push_back(vec3(piece.points[i].p));
      p2.push_back(json::array({piece.screen[i].x, piece.screen[i].y}));
    }
    if (scene.kind(s.part) == PartKind::Surface) {
      e["face"] = scene.surface(s.part).faceIndex;
      json uv = json::array();
      for (const StrokeVertex& v : piece.points) uv.push_back(json::array({v.uv.x(), v.uv.y()}));
      e["uv"] = std::move(uv);
    } else {
      json tri = json::array(), bary = json::array();
      for (const StrokeVertex& v : piece.points) {
        tri.push_back(v.mesh.triangle);
        bary.push_back(json::array({v.mesh.bary.x(), v.mesh.bary.y()}));
      }
      e["triangle"] = std::move(tri);
      e["barycentric"] = std::move(bary);
    }
    e["points3d"] = std::move(p3);
    e["points2d"] = std::move(p2);
    list.push_back(std::move(e));
  }
  j["strokes"] = std::move(list);
  return j.dump() + "\n";
}

void writeLinesJson(const std::string& path, const Camera& camera, const PreparedScene& scene,
                    const std::vector<Stroke>& strokes, const std::vector<StrokePiece>& pieces) {
  writeFileAtomically(path, linesJson(camera, scene, strokes, pieces));
}

}  // namespace silimp
