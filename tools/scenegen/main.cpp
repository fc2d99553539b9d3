// scenegen: writes the generated scenes of scenes/ (geometry as STEP and
// IGES through OpenCASCADE or as native surface JSON, plus scene files).
// Usage: scenegen OUTPUT_DIR   (normally the repository's scenes/ folder)
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <set>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/surface_json.hpp"
#include "scenes.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace silimp;

namespace {

json objectsOf(const scenegen::SceneBuilder& b, const std::string& file, const std::set<std::string>& transparent) {
  json objs = json::array();
  for (const auto& [name, first, last] : b.objects()) {
    json o{{"name", name}, {"file", file}, {"select", json::array({json::array({first, last})})}};
    if (transparent.count(name)) o["transparent"] = true;
    objs.push_back(o);
  }
  return objs;
}

void writeJson(const fs::path& path, const json& j) { writeFileAtomically(path.string(), j.dump(2) + "\n"); }

void dinner(const fs::path& dir) {
  const auto b = scenegen::dinnerScene();
  occt::writeCad((dir / "dinner.step").string(), b.faces(), FileFormat::Step);
  occt::writeCad((dir / "dinner.igs").string(), b.faces(), FileFormat::Iges);
  const std::set<std::string> glass{"wine glasses", "tumblers"};
  json scene{{"$schema", "../../docs/scene.schema.json"},
             {"comment", "The paper's Figure 12 dinner scene analogue: about forty NURBS surfaces (mm)."},
             {"unit", "mm"},
             {"objects", objectsOf(b, "dinner.step", glass)},
             {"camera", {{"projection", "perspective"}, {"eye", {1750, -2350, 1850}}, {"target", {0, 0, 540}},
                         {"up", {0, 0, 1}}, {"fov", 40}}},
             {"lights", json::array({{{"direction", {-0.35, -0.6, 0.75}}, {"intensity", 1.0}}})},
             {"style", {{"isoclines", 6000}, {"orthoclines", 6000}, {"length", 0.03}, {"seed", 1}}},
             {"output", {{"width", 1024}, {"height", 1024}}}};
  writeJson(dir / "dinner.json", scene);
  scene["objects"] = objectsOf(b, "dinner.igs", glass);
  scene["comment"] = "The dinner scene read from its IGES copy.";
  writeJson(dir / "dinner-iges.json", scene);
}

void mask(const fs::path& dir) {
  const auto b = scenegen::maskScene();
  occt::writeCad((dir / "mask.step").string(), b.faces(), FileFormat::Step);
  json camera{{"projection", "orthographic"}, {"direction", {0.9, -0.2, -1}}, {"up", {0, 1, 0}}};
  json light = json::array({{{"direction", {-0.4, 0.5, 0.75}}}});
  writeJson(dir / "mask.json", {{"$schema", "../../docs/scene.schema.json"},
                                {"comment", "Paper Fig. 12(b,c): one trimmed bicubic surface, 50 x 50 poles, turned a little so that the nose shows its silhouettes."},
                                {"objects", json::array({{{"name", "mask"}, {"file", "mask.step"}}})},
                                {"camera", camera}, {"lights", light},
                                {"style", {{"isoclines", 5000}, {"orthoclines", 5000}, {"length", 0.04}}},
                                {"output", {{"width", 800}, {"height", 1000}}}});
  writeJson(dir / "mask-silhouettes.json",
            {{"$schema", "../../docs/scene.schema.json"},
             {"comment", "Paper Fig. 12(b): the mask with silhouettes (and boundaries) only."},
             {"objects", json::array({{{"name", "mask"}, {"file", "mask.step"}}})},
             {"camera", camera}, {"lights", light},
             {"style", {{"isoclines", 0}, {"orthoclines", 0}}},
             {"output", {{"width", 800}, {"height", 1000}}}});
}

void wineGlass(const fs::path& dir) {
  const auto b = scenegen::wineGlassScene();
  SurfaceFile f;
  f.faces = b.faces();
  writeFileAtomically((dir / "wineglass.surfaces.json").string(), surfaceFileToJson(f));
  json camera{{"projection", "orthographic"}, {"direction", {0, 1, -0.25}}, {"up", {0, 0, 1}}};
  auto style = [](int iso, int ortho, int curv) {
    return json{{"isoclines", iso}, {"orthoclines", ortho}, {"curvature", curv}, {"threshold", 0.0}};
  };
  const json objects = json::array({{{"name", "wine glass"}, {"file", "wineglass.surfaces.json"}}});
  const char* names[3] = {"wineglass-isoclines.json", "wineglass-orthoclines.json", "wineglass-curvature.json"};
  const json styles[3] = {style(3000, 0, 0), style(0, 3000, 0), style(0, 0, 3000)};
  for (int k = 0; k < 3; ++k)
    writeJson(dir / names[k], {{"$schema", "../../docs/scene.schema.json"},
                               {"comment", "Paper Fig. 4: a simple wine glass, strokes of one kind."},
                               {"objects", objects}, {"camera", camera}, {"style", styles[k]},
                               {"output", {{"width", 600}, {"height", 800}}}});
  writeJson(dir / "wineglass.json", {{"$schema", "../../docs/scene.schema.json"},
                                     {"comment", "A wine glass with importance isoclines and shading orthoclines."},
                                     {"objects", objects}, {"camera", camera},
                                     {"output", {{"width", 600}, {"height", 800}}}});
}

}  // namespace

int main(int argc, char** argv) {
  // An option is never a folder to write scenes into (scenegen --help).
  if (argc != 2 || argv[1][0] == '-') {
    std::cerr << "usage: scenegen OUTPUT_DIR (writes OUTPUT_DIR/dinner, mask and wineglass)\n";
    return argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") ? 0 : 2;
  }
  try {
    const fs::path out(argv[1]);
    for (const char* sub : {"dinner", "mask", "wineglass"}) fs::create_directories(out / sub);
    dinner(out / "dinner");
    mask(out / "mask");
    wineGlass(out / "wineglass");
    return 0;
  } catch (const InputError& e) {
    std::cerr << "scenegen: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "scenegen: " << e.what() << "\n";
    return 1;
  }
}
