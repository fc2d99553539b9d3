#include "io/load.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "io/cad_model.hpp"
#include "io/cad_sniff.hpp"
#include "io/irit_reader.hpp"
#include "io/mesh_reader.hpp"
#include "io/mesh_sniff.hpp"
#include "io/scene_json.hpp"
#include "io/surface_json.hpp"
#include "io/text_file.hpp"
#include "io/teapot_reader.hpp"
#include "io/units.hpp"
#include "mesh/subdivision.hpp"

namespace silimp {
namespace {

// Newell's format: a line with one integer (the patch count), then lines
// of 16 comma-separated integers.
bool looksLikeTeapot(const std::string& head) {
  std::istringstream in(head);
  std::string first, second;
  while (std::getline(in, first) && first.find_first_not_of(" \t\r") == std::string::npos) {
  }
  while (std::getline(in, second) && second.find_first_not_of(" \t\r") == std::string::npos) {
  }
  const auto isInt = [](const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
    if (b == std::string::npos) return false;
    for (auto i = b; i <= e; ++i)
      if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    return true;
  };
  if (!isInt(first)) return false;
  int commas = 0;
  for (char c : second) {
    if (c == ',') ++commas;
    else if (!std::isdigit(static_cast<unsigned char>(c)) && !std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return commas == 15;
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

FileFormat detectFileFormat(const std::string& path) {
  const std::string head = fileHead(path);
  if (looksLikeStep(head)) return FileFormat::Step;
  if (looksLikeIges(head)) return FileFormat::Iges;
  const auto first = head.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && head[first] == '{') {
    // JSON: a scene has "objects" at the top level, a surface file "faces".
    try {
      const auto j = nlohmann::json::parse(readTextFile(path));
      if (j.is_object() && j.contains("objects")) return FileFormat::SceneJson;
      return FileFormat::SurfaceJson;
    } catch (const nlohmann::json::exception&) {
      return looksLikeSceneJson(head) ? FileFormat::SceneJson : FileFormat::SurfaceJson;  // the parser names the error
    }
  }
  if (looksLikeIrit(head)) return FileFormat::Irit;
  if (looksLikeTeapot(head)) return FileFormat::Teapot;
  if (looksLikeMesh(path, head)) return FileFormat::Mesh;
  if (lowerExtension(path) == ".itd") return FileFormat::Irit;  // damaged IRIT, but named so: precise errors
  return cadFormat(path, head);  // damaged STEP or IGES, but named so: precise errors
}

SceneObject loadGeometry(const std::string& path, const LoadOptions& options) {
  SceneObject obj;
  obj.source = path;
  obj.name = stem(path);
  const FileFormat format = detectFileFormat(path);
  if (options.subdivision && format != FileFormat::Mesh)
    throw InputError(path + ": subdivision needs a mesh file (OBJ, PLY, STL, OFF) as its control mesh");
  switch (format) {
    case FileFormat::Step:
    case FileFormat::Iges: {
      CadModel m = loadCad(path);
      obj.faces = std::move(m.faces);
      obj.warnings = std::move(m.warnings);
      obj.metersPerUnit = m.metersPerUnit;
      break;
    }
    case FileFormat::Irit: {
      IritModel m = readIrit(path);
      obj.faces = std::move(m.faces);
      obj.mesh = std::move(m.mesh);
      obj.warnings = std::move(m.warnings);
      break;  // IRIT states no length unit: metersPerUnit stays 0
    }
    case FileFormat::SurfaceJson: {
      SurfaceFile f = readSurfaceFile(path);
      obj.faces = std::move(f.faces);
      obj.metersPerUnit = metersPerUnit(f.unit);
      break;
    }
    case FileFormat::Teapot:
      obj.faces = readTeapot(path);
      break;
    case FileFormat::Mesh:
      if (!options.subdivision) {
        obj.mesh = std::make_shared<TriMesh>(readMesh(path, &obj.warnings));
      } else {
        SubdivisionOptions so;
        so.scheme = *options.subdivision;
        try {
          obj.faces = SubdivisionSurface(readPolygonMesh(path, &obj.warnings), so).faces();
        } catch (const InputError& e) {
          rethrowWithFile(path, e);
        }
      }
      break;
    case FileFormat::SceneJson:
      throw InputError(path + ": is a scene file; give it where a scene is expected (e.g. silimp render)");
    case FileFormat::Unknown:
      throw InputError(path + ": not a recognised format (STEP, IGES, IRIT .itd, surface or scene JSON, OBJ, PLY, STL, "
                       "OFF, teapot)");
  }
  return obj;
}

Scene loadScene(const std::string& path) {
  if (detectFileFormat(path) == FileFormat::SceneJson) return readSceneFile(path);
  Scene scene;
  scene.path = path;
  scene.objects.push_back(loadGeometry(path));
  const char* u = unitName(scene.objects[0].metersPerUnit);
  scene.unit = u ? u : "";
  return scene;
}

}  // namespace silimp
