// `silimp info FILE [--json]`: what a file holds once read — faces (degrees,
// poles, rational, trims), meshes (vertices, triangles, boundary and
// non-manifold edges), bounding box, unit, the faces that were skipped and
// why, and the other warnings of reading.
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/cad_model.hpp"
#include "io/load.hpp"
#include "scene/colour.hpp"
#include "mesh/mesh_topology.hpp"

namespace silimp::cli {
namespace {

using nlohmann::json;

struct InfoOptions {
  std::string file;
  bool json = false;
  bool strict = false;
};

json faceJson(const Face& f) {
  json j{{"index", f.sourceIndex}};
  if (!f.name.empty()) j["name"] = f.name;
  if (const NurbsSurface* s = f.nurbs()) {
    j["type"] = s->isBezier() ? "bezier" : "nurbs";
    j["degree"] = {s->degreeU(), s->degreeV()};
    j["poles"] = {s->nU(), s->nV()};
    j["rational"] = s->rational();
  } else {
    j["type"] = "subdivision patch";
  }
  const Domain d = f.surface->domain();
  j["domain"] = {d.u0, d.u1, d.v0, d.v1};
  j["periodic"] = {f.surface->periodicU(), f.surface->periodicV()};
  j["reversed"] = f.reversed;
  if (f.color) j["color"] = colourText(*f.color);
  if (f.trim) {
    j["trim_loops"] = f.trim->loops().size();
    j["trim_curves"] = f.trim->curveCount();
    j["trim_tolerance"] = f.trim->tolerance();
  } else {
    j["trim_loops"] = 0;
  }
  return j;
}

json boxJson(const Box3& b) {
  if (b.empty()) return nullptr;
  return {{"min", {b.lo.x(), b.lo.y(), b.lo.z()}}, {"max", {b.hi.x(), b.hi.y(), b.hi.z()}}};
}

int runInfo(const InfoOptions& o) {
  const Scene scene = loadScene(o.file);
  const std::vector<std::string> losses = reportReadingLosses(scene, o.strict);
  json faces = json::array(), meshes = json::array(), skipped = json::array(), warnings = json::array();
  int rational = 0, trimmed = 0, triangles = 0;
  for (const SceneObject& obj : scene.objects) {
    for (const Face& f : obj.faces) {
      faces.push_back(faceJson(f));
      if (f.nurbs() && f.nurbs()->rational()) ++rational;
      if (f.trim) ++trimmed;
    }
    if (obj.mesh) {
      const MeshTopology t = buildTopology(*obj.mesh);
      meshes.push_back({{"name", obj.name}, {"vertices", obj.mesh->vertexCount()},
                        {"triangles", obj.mesh->triangleCount()}, {"edges", t.edgeCount()},
                        {"boundary_edges", t.boundaryEdgeCount}, {"non_manifold_edges", t.nonManifoldEdgeCount}});
      triangles += obj.mesh->triangleCount();
    }
    for (const auto& w : obj.warnings) (isSkippedFaceWarning(w) ? skipped : warnings).push_back(w);
  }
  const Box3 box = scene.bounds();
  if (o.json) {
    json j{{"file", o.file}, {"kind", fileFormatName(detectFileFormat(o.file))}, {"unit", scene.unit.empty() ? json(nullptr) : json(scene.unit)},
           {"objects", scene.objects.size()}, {"faces", faces.size()}, {"surfaces", faces},
           {"meshes", meshes}, {"bbox", boxJson(box)}, {"skipped_faces", skipped.size()}, {"skipped", skipped},
           {"warnings", warnings}, {"read_in_part", losses}};
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::ostringstream s;
  s << o.file << ": " << fileFormatName(detectFileFormat(o.file))
    << (scene.unit.empty() ? std::string(", no unit stated") : ", unit " + scene.unit) << "\n";
  s << "  objects   " << scene.objects.size() << "\n";
  s << "  faces     " << faces.size() << " (" << rational << " rational, " << trimmed << " trimmed)\n";
  for (const json& f : faces) {
    s << "    " << std::setw(4) << f["index"].get<int>() << "  " << f["type"].get<std::string>();
    if (f.contains("degree"))
      s << " degree " << f["degree"][0] << "x" << f["degree"][1] << ", poles " << f["poles"][0] << "x" << f["poles"][1]
        << (f["rational"].get<bool>() ? ", rational" : "");
    const json& d = f["domain"];
    s << ", domain [" << d[0].get<double>() << ", " << d[1].get<double>() << "] x [" << d[2].get<double>() << ", "
      << d[3].get<double>() << "]";
    if (f["trim_loops"].get<int>() > 0) s << ", " << f["trim_loops"] << " trim loop(s)";
    if (f.contains("color")) s << ", colour " << f["color"].get<std::string>();
    if (f.contains("name")) s << "  \"" << f["name"].get<std::string>() << "\"";
    s << "\n";
  }
  if (!meshes.empty()) {
    s << "  meshes    " << meshes.size() << " (" << triangles << " triangles)\n";
    for (const json& m : meshes)
      s << "    " << m["name"].get<std::string>() << ": " << m["vertices"] << " vertices, " << m["triangles"]
        << " triangles, " << m["boundary_edges"] << " boundary and " << m["non_manifold_edges"]
        << " non-manifold edges\n";
  }
  if (!box.empty())
    s << "  bbox      [" << box.lo.x() << ", " << box.lo.y() << ", " << box.lo.z() << "] .. [" << box.hi.x() << ", "
      << box.hi.y() << ", " << box.hi.z() << "]\n";
  if (!skipped.empty()) s << "  skipped   " << skipped.size() << (skipped.size() == 1 ? " face" : " faces") << "\n";
  for (const json& w : skipped) s << "    " << w.get<std::string>() << "\n";
  for (const json& w : warnings) s << "  warning   " << w.get<std::string>() << "\n";
  std::cout << s.str();
  return kExitOk;
}

const CommandRegistration reg(10, "info", "What a geometry or scene file holds", [](CLI::App& sub) {
  auto o = std::make_shared<InfoOptions>();
  sub.add_option("FILE", o->file, "STEP, IGES, IRIT (.itd), native surface JSON, scene JSON, mesh (OBJ/PLY/STL/OFF) or teapot file")
      ->required();
  sub.add_flag("--json", o->json,
               "Print JSON (\"faces\": the number of faces drawn, \"skipped_faces\": of those not drawn, "
               "\"skipped\": why, \"warnings\": the other notes of reading, \"read_in_part\": what reading lost, "
               "a line per file)");
  addStrictOption(sub, o->strict);
  return [o] { return runInfo(*o); };
});

}  // namespace
}  // namespace silimp::cli
