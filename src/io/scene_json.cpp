#include "io/scene_json.hpp"
#include "scene/style_preset.hpp"

#include <fnmatch.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>

#include "core/error.hpp"
#include "io/json_text.hpp"
#include "io/load.hpp"
#include "io/surface_json.hpp"
#include "io/text_file.hpp"
#include "io/units.hpp"
#include "scene/colour.hpp"
#include "scene/transform.hpp"

namespace silimp {
namespace {

using json = nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& why) { throw InputError(where + ": " + why); }

double number(const json& j, const std::string& where) {
  if (!j.is_number()) fail(where, "expected a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(where, "not finite");
  return x;
}

bool boolean(const json& j, const std::string& where) {
  if (!j.is_boolean()) fail(where, "expected true or false");
  return j.get<bool>();
}

std::string string(const json& j, const std::string& where) {
  if (!j.is_string()) fail(where, "expected a string");
  return j.get<std::string>();
}

Vec3 colour(const json& j, const std::string& where) {
  const std::optional<Vec3> c = j.is_string() ? parseColour(j.get<std::string>()) : std::nullopt;
  if (!c) fail(where, "expected a colour \"#rrggbb\"");
  return *c;
}

Vec3 vec3(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) fail(where, "expected [x, y, z]");
  return {number(j[0], where), number(j[1], where), number(j[2], where)};
}

Vec3 direction(const json& j, const std::string& where) {
  const Vec3 d = vec3(j, where);
  if (!(d.norm() > 0.0)) fail(where, "direction must not be zero");
  return d.normalized();
}

int boundedInt(const json& j, const std::string& where, int lo, int hi) {
  if (!j.is_number_integer()) fail(where, "expected an integer");
  const auto v = j.get<long long>();
  if (v < lo || v > hi) fail(where, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

void checkKeys(const json& j, const std::string& where, std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : j.items()) {
    bool ok = key.rfind("$", 0) == 0 || key == "comment";
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) fail(where, "unknown key \"" + key + "\"");
  }
}

Eigen::Affine3d parseTransform(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "expected an object");
  checkKeys(j, where, {"matrix", "scale", "rotate", "translate"});
  Eigen::Affine3d xf = Eigen::Affine3d::Identity();
  if (j.contains("matrix")) {
    const json& M = j.at("matrix");
    if (!M.is_array() || M.size() != 4) fail(where + ".matrix", "expected 4 rows of 4 numbers");
    Mat4 m;
    for (int r = 0; r < 4; ++r) {
      if (!M[r].is_array() || M[r].size() != 4) fail(where + ".matrix", "expected 4 rows of 4 numbers");
      for (int c = 0; c < 4; ++c) m(r, c) = number(M[r][c], where + ".matrix");
    }
    if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) fail(where + ".matrix", "last row must be 0 0 0 1 (affine)");
    xf.matrix() = m;
  }
  // Applied in the order scale, rotate, translate (after any matrix).
  if (j.contains("scale")) {
    const json& s = j.at("scale");
    const Vec3 k = s.is_array() ? vec3(s, where + ".scale") : Vec3::Constant(number(s, where + ".scale"));
    if (!(k.cwiseAbs().minCoeff() > 0.0)) fail(where + ".scale", "must not be zero");
    xf = Eigen::Scaling(k) * xf;
  }
  if (j.contains("rotate")) {
    const json& r = j.at("rotate");
    checkKeys(r, where + ".rotate", {"axis", "degrees"});
    const Vec3 axis = direction(r.value("axis", json::array({0, 0, 1})), where + ".rotate.axis");
    const double deg = number(r.value("degrees", json(0.0)), where + ".rotate.degrees");
    xf = Eigen::AngleAxisd(deg * M_PI / 180.0, axis) * xf;
  }
  if (j.contains("translate")) xf = Eigen::Translation3d(vec3(j.at("translate"), where + ".translate")) * xf;
  if (!(std::abs(xf.linear().determinant()) > 0.0)) fail(where, "transform is singular");
  return xf;
}

// "select": [index, [first, last], "name glob", ...] keeps the faces whose
// source index or name matches any entry.
std::vector<Face> selectFaces(const std::vector<Face>& faces, const json& sel, const std::string& where) {
  if (!sel.is_array()) fail(where, "expected an array of indices, [first, last] ranges or name patterns");
  std::vector<Face> out;
  for (const Face& f : faces) {
    bool keep = false;
    for (const json& e : sel) {
      if (e.is_number_integer()) {
        keep = keep || f.sourceIndex == e.get<int>();
      } else if (e.is_array() && e.size() == 2 && e[0].is_number_integer() && e[1].is_number_integer()) {
        keep = keep || (f.sourceIndex >= e[0].get<int>() && f.sourceIndex <= e[1].get<int>());
      } else if (e.is_string()) {
        keep = keep || ::fnmatch(e.get<std::string>().c_str(), f.name.c_str(), 0) == 0;
      } else {
        fail(where, "entries are face indices, [first, last] ranges or name patterns");
      }
    }
    if (keep) out.push_back(f);
  }
  if (out.empty()) fail(where, "selects no face");
  return out;
}

void parseStyle(const json& j, Style& s, const std::string& where) {
  if (!j.is_object()) fail(where, "expected an object");
  checkKeys(j, where,
            {"silhouettes",
             "boundaries",
             "creases",
             "isoclines",
             "orthoclines",
             "curvature",
             "isoparametric",
             "length",
             "length_absolute",
             "length_by_importance",
             "threshold",
             "crease_angle",
             "separation",
             "placement",
             "inverse_shading",
             "shading_direction",
             "hidden",
             "line_width",
             "silhouette_width",
             "seed",
             "background",
             "colors",
             "color_source",
             "tone",
             "preset",
             "curved_shading",
             "jitter",
             "normal_smoothing",
             "isocline_direction",
             "suggestive",
             "ridges",
             "valleys",
             "suggestive_threshold",
             "ridge_threshold"});
  // A preset first: the other keys override it.
  if (j.contains("preset")) {
    const std::string name = string(j.at("preset"), where + ".preset");
    try {
      applyStylePreset(name, s);
    } catch (const InputError&) {
      fail(where + ".preset", "expected " + stylePresetNames() + ", got \"" + name + "\"");
    }
  }
  auto b = [&](const char* k, bool& v) {
    if (j.contains(k)) v = boolean(j.at(k), where + "." + k);
  };
  auto count = [&](const char* k, int& v) {
    if (j.contains(k)) v = boundedInt(j.at(k), where + "." + k, 0, 10000000);
  };
  // A seed count, or "auto": as many as give the tone in the picture.
  auto seeds = [&](const char* k, int& v) {
    if (j.contains(k) && j.at(k).is_string()) {
      if (j.at(k).get<std::string>() != "auto") fail(where + "." + k, "expected a seed count or \"auto\"");
      v = Style::kFollowTone;
    } else {
      count(k, v);
    }
  };
  auto real = [&](const char* k, double& v, double lo, double hi) {
    if (!j.contains(k)) return;
    v = number(j.at(k), where + "." + k);
    if (v < lo || v > hi) fail(where + "." + k, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  b("silhouettes", s.silhouettes);
  b("boundaries", s.boundaries);
  b("creases", s.creases);
  b("suggestive", s.suggestive);
  b("ridges", s.ridges);
  b("valleys", s.valleys);
  seeds("isoclines", s.isoclines);
  seeds("orthoclines", s.orthoclines);
  count("curvature", s.curvatureLines);
  count("isoparametric", s.isoparametric);
  real("length", s.strokeLength, 0.0, 1e12);
  b("length_absolute", s.lengthAbsolute);
  b("length_by_importance", s.lengthByImportance);
  real("threshold", s.threshold, 0.0, 1.0);
  for (auto [k, t] :
       {std::pair{"suggestive_threshold", &s.suggestiveThreshold}, {"ridge_threshold", &s.ridgeThreshold}})
    if (j.contains(k)) {
      double v = 0.0;
      real(k, v, 0.0, 1e300);
      *t = v;
    }
  real("tone", s.tone, 0.001, 1.0);
  real("jitter", s.jitter, 0.0, 100.0);
  b("curved_shading", s.curvedShading);
  real("crease_angle", s.creaseAngleDegrees, 0.0, 180.0);
  real("normal_smoothing", s.normalSmoothing, 0.0, 10.0);
  real("separation", s.separation, 0.0, 1e12);
  b("inverse_shading", s.inverseShading);
  real("line_width", s.lineWidth, 0.0, 1000.0);
  real("silhouette_width", s.silhouetteWidth, 0.0, 1000.0);
  if (j.contains("placement")) {
    const std::string p = string(j.at("placement"), where + ".placement");
    if (p == "random")
      s.placement = SeedPlacement::Random;
    else if (p == "stratified")
      s.placement = SeedPlacement::Stratified;
    else if (p == "blue-noise")
      s.placement = SeedPlacement::BlueNoise;
    else
      fail(where + ".placement", "expected \"random\", \"stratified\" or \"blue-noise\"");
  }
  if (j.contains("shading_direction")) {
    const std::string d = string(j.at("shading_direction"), where + ".shading_direction");
    if (d != "orthocline" && d != "isocline")
      fail(where + ".shading_direction", "expected \"orthocline\" or \"isocline\"");
    s.shadingIsoclines = d == "isocline";
  }
  if (j.contains("isocline_direction"))
    s.isoclineDirection = direction(j.at("isocline_direction"), where + ".isocline_direction");
  if (j.contains("hidden")) {
    const std::string h = string(j.at("hidden"), where + ".hidden");
    if (h != "drop" && h != "dashed") fail(where + ".hidden", "expected \"drop\" or \"dashed\"");
    s.hidden = h == "dashed" ? HiddenStyle::Dashed : HiddenStyle::Drop;
  }
  if (j.contains("seed")) {
    if (!j.at("seed").is_number_unsigned()) fail(where + ".seed", "expected a non-negative integer");
    s.seed = j.at("seed").get<std::uint64_t>();
  }
  if (j.contains("background")) {
    s.clearBackground = j.at("background") == "none";
    if (!s.clearBackground) s.background = colour(j.at("background"), where + ".background");
  }
  if (j.contains("colors")) {
    const json& c = j.at("colors");
    if (!c.is_object()) fail(where + ".colors", "expected an object of stroke kinds and \"#rrggbb\" colours");
    for (const auto& [name, value] : c.items()) {
      const std::optional<StrokeKind> k = strokeKindNamed(name);
      if (!k) fail(where + ".colors." + name, "not a stroke kind (" + strokeKindNames() + ")");
      s.kindColors[static_cast<int>(*k)] = colour(value, where + ".colors." + name);
    }
  }
  if (j.contains("color_source")) {
    const std::string c = string(j.at("color_source"), where + ".color_source");
    if (c != "ink" && c != "file") fail(where + ".color_source", "expected \"ink\" or \"file\"");
    s.colors = c == "file" ? ColorSource::File : ColorSource::Ink;
  }
}

void parseCamera(const json& j, CameraSpec& c, const std::string& where) {
  if (!j.is_object()) fail(where, "expected an object");
  checkKeys(j, where, {"projection", "direction", "eye", "target", "up", "fov", "margin", "view_height"});
  if (j.contains("projection")) {
    const std::string p = string(j.at("projection"), where + ".projection");
    if (p == "orthographic")
      c.projection = Projection::Orthographic;
    else if (p == "perspective")
      c.projection = Projection::Perspective;
    else
      fail(where + ".projection", "expected \"orthographic\" or \"perspective\"");
  }
  if (j.contains("direction")) c.direction = direction(j.at("direction"), where + ".direction");
  if (j.contains("eye")) c.eye = vec3(j.at("eye"), where + ".eye");
  if (j.contains("target")) c.target = vec3(j.at("target"), where + ".target");
  if (j.contains("up")) c.up = direction(j.at("up"), where + ".up");
  if (j.contains("fov")) {
    c.fovDegrees = number(j.at("fov"), where + ".fov");
    if (!(c.fovDegrees > 0.0 && c.fovDegrees < 180.0)) fail(where + ".fov", "must lie in (0, 180) degrees");
  }
  if (j.contains("margin")) {
    c.margin = number(j.at("margin"), where + ".margin");
    if (!(c.margin >= 0.0 && c.margin < 0.5)) fail(where + ".margin", "must lie in [0, 0.5)");
  }
  if (j.contains("view_height")) {
    c.viewHeight = number(j.at("view_height"), where + ".view_height");
    if (!(*c.viewHeight > 0.0 && std::isfinite(*c.viewHeight))) fail(where + ".view_height", "must be positive");
  }
  if (c.eye && c.target && (*c.eye - *c.target).norm() == 0.0) fail(where, "eye and target coincide");
}

SceneObject parseObject(const json& j, const std::string& where, const std::filesystem::path& base,
                        std::map<std::string, SceneObject>& cache, double sceneMeters) {
  if (!j.is_object()) fail(where, "expected an object");
  checkKeys(j, where,
            {"name", "file", "surface", "surfaces", "subdivision", "select", "transform", "transparent", "importance",
             "color"});
  SceneObject obj;
  const int sources = int(j.contains("file")) + int(j.contains("surface")) + int(j.contains("surfaces"));
  if (sources != 1) fail(where, "give exactly one of \"file\", \"surface\" or \"surfaces\"");
  if (j.contains("file")) {
    const std::string rel = string(j.at("file"), where + ".file");
    const std::string path = (base / rel).lexically_normal().string();
    LoadOptions opt;
    if (j.contains("subdivision")) {
      const std::string s = string(j.at("subdivision"), where + ".subdivision");
      if (s == "catmull-clark")
        opt.subdivision = SubdivisionScheme::CatmullClark;
      else if (s == "loop")
        opt.subdivision = SubdivisionScheme::Loop;
      else if (s != "none")
        fail(where + ".subdivision", "expected \"catmull-clark\", \"loop\" or \"none\"");
    }
    const std::string key = path + "|" + (opt.subdivision ? std::to_string(int(*opt.subdivision)) : "none");
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, loadGeometry(path, opt)).first;
    obj = it->second;
  } else {
    obj.source = "inline";
    const json faces = j.contains("surface") ? json::array({j.at("surface")}) : j.at("surfaces");
    if (!faces.is_array() || faces.empty()) fail(where + ".surfaces", "expected a non-empty array");
    for (std::size_t i = 0; i < faces.size(); ++i) {
      obj.faces.push_back(parseFace(faces[i], where + ".surfaces[" + std::to_string(i) + "]"));
      obj.faces.back().sourceIndex = static_cast<int>(i);
    }
  }
  if (j.contains("select")) {
    obj.faces = selectFaces(obj.faces, j.at("select"), where + ".select");
    if (obj.mesh) fail(where + ".select", "selects faces, but this object is a mesh");
  }
  if (j.contains("name")) obj.name = string(j.at("name"), where + ".name");
  if (obj.name.empty()) obj.name = where;
  if (j.contains("transparent")) obj.transparent = boolean(j.at("transparent"), where + ".transparent");
  if (j.contains("importance")) obj.importance = boolean(j.at("importance"), where + ".importance");
  if (j.contains("color")) obj.color = colour(j.at("color"), where + ".color");
  // Objects from files in another length unit are scaled into the scene's,
  // before their own transform (which is written in scene units).
  if (sceneMeters > 0.0 && obj.metersPerUnit > 0.0 && std::abs(obj.metersPerUnit / sceneMeters - 1.0) > 1e-12)
    transformObject(obj, Eigen::Affine3d(Eigen::Scaling(obj.metersPerUnit / sceneMeters)));
  if (j.contains("transform")) transformObject(obj, parseTransform(j.at("transform"), where + ".transform"));
  return obj;
}

// The keys a scene shares with a batch job: camera, lights, style, output.
void applySettings(const json& j, Scene& scene) {
  if (j.contains("camera")) parseCamera(j.at("camera"), scene.camera, "camera");
  if (j.contains("lights")) {
    const json& L = j.at("lights");
    if (!L.is_array() || L.size() > 8) fail("lights", "expected an array of at most 8 lights");
    scene.lights.clear();
    for (std::size_t i = 0; i < L.size(); ++i) {
      const std::string w = "lights[" + std::to_string(i) + "]";
      if (!L[i].is_object()) fail(w, "expected an object");
      checkKeys(L[i], w, {"direction", "intensity"});
      Light light;
      if (L[i].contains("direction")) light.direction = direction(L[i].at("direction"), w + ".direction");
      if (L[i].contains("intensity")) light.intensity = number(L[i].at("intensity"), w + ".intensity");
      scene.lights.push_back(light);
    }
  }
  if (j.contains("style")) parseStyle(j.at("style"), scene.style, "style");
  if (j.contains("output")) {
    const json& o = j.at("output");
    if (!o.is_object()) fail("output", "expected an object");
    checkKeys(o, "output", {"width", "height"});
    if (o.contains("width")) scene.width = boundedInt(o.at("width"), "output.width", 16, 16384);
    if (o.contains("height")) scene.height = boundedInt(o.at("height"), "output.height", 16, 16384);
  }
}

}  // namespace

bool looksLikeSceneJson(const std::string& head) {
  const auto brace = head.find_first_not_of(" \t\r\n");
  return brace != std::string::npos && head[brace] == '{' && head.find("\"objects\"") != std::string::npos;
}

Scene parseScene(const std::string& text, const std::string& path) {
  const json j = parseJsonText(text, path);
  try {
    if (!j.is_object()) fail("scene", "the top level must be an object");
    checkKeys(j, "scene", {"unit", "objects", "camera", "lights", "style", "output"});
    Scene scene;
    scene.path = path;
    const auto base = std::filesystem::path(path).parent_path();
    if (j.contains("unit")) {
      const std::string name = string(j.at("unit"), "unit");
      const LengthUnitRow* unit = findLengthUnit(name);
      if (!unit) fail("unit", unknownLengthUnit(name));
      scene.unit = unit->name;  // the short name, whatever the spelling
    }
    if (!j.contains("objects") || !j.at("objects").is_array() || j.at("objects").empty())
      fail("objects", "expected a non-empty array");
    std::map<std::string, SceneObject> cache;
    const json& objs = j.at("objects");
    for (std::size_t i = 0; i < objs.size(); ++i)
      scene.objects.push_back(
          parseObject(objs[i], "objects[" + std::to_string(i) + "]", base, cache, metersPerUnit(scene.unit)));
    applySettings(j, scene);
    return scene;
  } catch (const InputError& e) {
    rethrowWithFile(path, e);
  } catch (const json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

void applySceneSettings(const nlohmann::json& settings, Scene& scene) {
  try {
    if (!settings.is_object()) fail("settings", "expected an object");
    checkKeys(settings, "settings", {"camera", "lights", "style", "output"});
    applySettings(settings, scene);
  } catch (const json::exception& e) {
    throw InputError(e.what());
  }
}

void applyStyleJson(const std::string& text, Style& style) {
  const json j = parseJsonText(text, "style");
  try {
    parseStyle(j, style, "style");
  } catch (const json::exception& e) {
    throw InputError(std::string("style: ") + e.what());
  }
}

void applyCameraJson(const std::string& text, CameraSpec& camera, const std::string& where) {
  applyCameraJson(parseJsonText(text, where), camera, where);
}

void applyCameraJson(const nlohmann::json& j, CameraSpec& camera, const std::string& where) {
  try {
    parseCamera(j, camera, where);
  } catch (const json::exception& e) {
    throw InputError(where + ": " + e.what());
  }
}

Scene readSceneFile(const std::string& path) { return parseScene(readTextFile(path), path); }

}  // namespace silimp
