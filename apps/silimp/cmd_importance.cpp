// `silimp importance FILE`: silhouette importance (paper §2) of given cells
// (--cells, one JSON object per line), as map files per face and value files
// per mesh (--maps DIR, paper §3's importance texture), as the colour-coded
// picture of Fig. 5 (-o), or as a summary.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <map>
#include <span>
#include <sstream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "importance/importance_map.hpp"
#include "importance/scene_importance.hpp"
#include "importance/surface_importance.hpp"
#include "io/face_lines.hpp"
#include "io/importance_files.hpp"
#include "io/load.hpp"
#include "render/importance_view.hpp"

namespace silimp::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ImportanceCliOptions {
  std::string file, cells, maps, picture, format = "exr", meshFormat = "ply", method = "paper", rule = "average";
  bool json = false;
  int resolution = 0, maxResolution = 512;
  int width = 0, height = 0;  // picture size; 0: the scene's
  double percentile = 0.99;
  CommonOptions common;
};

const std::map<std::string, SurfaceMethod> kMethods = {
    {"paper", SurfaceMethod::Paper}, {"exact", SurfaceMethod::Exact}, {"intrinsic", SurfaceMethod::Intrinsic}};
const std::map<std::string, MapFileFormat> kMapFormats = {
    {"exr", MapFileFormat::Exr}, {"tiff", MapFileFormat::Tiff}, {"png", MapFileFormat::Png}};
const std::map<std::string, MeshValueFormat> kMeshFormats = {{"ply", MeshValueFormat::Ply}, {"csv", MeshValueFormat::Csv}};

std::string where(const std::string& file, int line) { return file + ":" + std::to_string(line) + ": "; }

// --cells: "face u0 u1 v0 v1" per line ('#' comments, blank lines skipped).
int runCells(const ImportanceCliOptions& o) {
  const SceneObject obj = loadGeometry(o.file);
  if (obj.faces.empty()) throw InputError(o.file + ": has no surfaces (cells need a parameter domain)");
  std::map<int, const Face*> byIndex;
  for (const Face& f : obj.faces) byIndex[f.sourceIndex] = &f;
  std::string out;
  for (const FaceLine& entry : readFaceLines(o.cells, 4, "face u0 u1 v0 v1")) {
    const long long face = entry.face;
    const double u0 = entry.values[0], u1 = entry.values[1], v0 = entry.values[2], v1 = entry.values[3];
    const int lineNo = entry.line;
    const auto it = byIndex.find(static_cast<int>(face));
    if (face < 0 || face > 1 << 30 || it == byIndex.end())
      throw InputError(where(o.cells, lineNo) + "no face " + std::to_string(face) + " in " + o.file);
    const Face& f = *it->second;
    const Domain d = f.surface->domain();
    const double slack = 1e-12 * std::max({1.0, std::abs(d.u0), std::abs(d.u1), std::abs(d.v0), std::abs(d.v1)});
    if (!(u0 < u1) || !(v0 < v1)) throw InputError(where(o.cells, lineNo) + "empty cell (need u0 < u1 and v0 < v1)");
    if (!(u0 >= d.u0 - slack && u1 <= d.u1 + slack && v0 >= d.v0 - slack && v1 <= d.v1 + slack)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << where(o.cells, lineNo) << "cell [" << u0 << ", " << u1 << "] x [" << v0 << ", " << v1 << "] leaves face "
          << face << "'s domain [" << d.u0 << ", " << d.u1 << "] x [" << d.v0 << ", " << d.v1 << "]";
      throw InputError(msg.str());
    }
    const Domain cell{std::max(u0, d.u0), std::min(u1, d.u1), std::max(v0, d.v0), std::min(v1, d.v1)};
    const CellImportance c = cellImportance(*f.surface, cell);
    float inside = 1.0f;
    if (f.trim && !f.trim->empty()) rowCoverage(*f.trim, cell, 1, cell.v0, cell.v1, 64, {&inside, 1});
    json j{{"face", face},    {"u0", u0},         {"u1", u1},         {"v0", v0},
           {"v1", v1},        {"paper", c.paper}, {"exact", c.exact}, {"intrinsic", c.intrinsic},
           {"inside", inside}};
    if (!c.inHemisphere) j["in_hemisphere"] = false;
    if (o.json) {
      out += j.dump() + "\n";
    } else {
      std::ostringstream os;
      os.precision(6);
      os << "face " << face << " [" << u0 << ", " << u1 << "] x [" << v0 << ", " << v1 << "]: paper " << c.paper
         << "  exact " << c.exact << "  intrinsic " << c.intrinsic << "  inside " << inside
         << (c.inHemisphere ? "" : "  (normals span more than a hemisphere)") << "\n";
      out += os.str();
    }
  }
  std::cout << out;
  return kExitOk;
}

ImportanceOptions importanceOptions(const ImportanceCliOptions& o) {
  ImportanceOptions io;
  io.method = kMethods.at(o.method);
  io.rule = o.rule == "maximum" ? TriangleRule::Maximum : TriangleRule::Average;
  io.resolution = o.resolution;
  io.maxResolution = o.maxResolution;
  io.minResolution = std::min(io.minResolution, o.maxResolution);
  io.normalizePercentile = o.percentile;
  io.allChannels = true;
  return io;
}

// A channel as the file writers take it, whatever its storage.
std::span<const float> view(const auto& channel) { return {channel.data(), channel.size()}; }

FaceMapTexels texels(const FaceImportance& f) {
  return {f.width,           f.height,         view(f.paper),   view(f.exact),
          view(f.intrinsic), view(f.normalized), view(f.coverage)};
}

MeshValues values(const MeshImportance& m) {
  return {view(m.vertex), view(m.vertexNormalized), view(m.triangle), view(m.triangleNormalized),
          view(m.seedWeight)};
}

json domainJson(const Domain& d) { return json::array({d.u0, d.u1, d.v0, d.v1}); }

int runMaps(const ImportanceCliOptions& o) {
  const Scene scene = loadScene(o.file);
  const SceneImportance si = computeImportance(scene, importanceOptions(o));
  std::error_code ec;
  fs::create_directories(o.maps, ec);
  if (!fs::is_directory(o.maps)) throw InputError(o.maps + ": cannot create folder");
  const MapFileFormat format = kMapFormats.at(o.format);
  json maps = json::array(), meshes = json::array();
  for (std::size_t ob = 0; ob < scene.objects.size(); ++ob) {
    const SceneObject& obj = scene.objects[ob];
    const ObjectImportance& oi = si.objects[ob];
    for (std::size_t k = 0; k < oi.faces.size(); ++k) {
      const FaceImportance& f = oi.faces[k];
      const int index = obj.faces[k].sourceIndex >= 0 ? obj.faces[k].sourceIndex : static_cast<int>(k);
      const std::string name = "o" + std::to_string(ob) + "_f" + std::to_string(index) + mapFileExtension(format);
      writeFaceMap((fs::path(o.maps) / name).string(), texels(f), format);
      maps.push_back({{"object", ob},
                      {"object_name", obj.name},
                      {"face", index},
                      {"file", name},
                      {"width", f.width},
                      {"height", f.height},
                      {"domain", domainJson(f.domain)},
                      {"wide_texels", f.wideTexels},
                      {"expected_silhouette_length", expectedSilhouetteLength(f)}});
    }
    if (oi.mesh && obj.mesh) {
      const std::string stem = "o" + std::to_string(ob) + "_mesh";
      const json files = writeMeshValues(o.maps, stem, *obj.mesh, values(*oi.mesh), kMeshFormats.at(o.meshFormat));
      meshes.push_back({{"object", ob},
                        {"object_name", obj.name},
                        {"files", files},
                        {"boundary_edges", oi.mesh->topology->boundaryEdgeCount},
                        {"non_manifold_edges", oi.mesh->topology->nonManifoldEdgeCount}});
    }
  }
  const json index{{"source", o.file},
                   {"method", o.method},
                   {"surface_normalizer", si.surfaceNormalizer},
                   {"mesh_normalizer", si.meshNormalizer},
                   {"percentile", o.percentile},
                   {"image_rows", mapFileLayout(format)},
                   {"maps", maps},
                   {"meshes", meshes}};
  writeFileAtomically((fs::path(o.maps) / "importance.json").string(), index.dump(2) + "\n");
  if (!o.common.quiet)
    std::cout << "wrote " << maps.size() << " map(s) and " << meshes.size() << " mesh file set(s) to " << o.maps
              << " (index: importance.json)\n";
  return kExitOk;
}

// No mode: a summary of the scene's importance.
int runSummary(const ImportanceCliOptions& o) {
  const Scene scene = loadScene(o.file);
  const SceneImportance si = computeImportance(scene, importanceOptions(o));
  json objects = json::array();
  std::ostringstream os;
  os.precision(5);
  os << "method " << o.method << ", normalisers: surfaces " << si.surfaceNormalizer << ", meshes " << si.meshNormalizer
     << "\n";
  for (std::size_t ob = 0; ob < scene.objects.size(); ++ob) {
    const SceneObject& obj = scene.objects[ob];
    const ObjectImportance& oi = si.objects[ob];
    double length = 0.0, area = 0.0;
    std::size_t texels = 0;
    int wide = 0;
    for (const FaceImportance& f : oi.faces) {
      length += expectedSilhouetteLength(f);
      for (std::size_t i = 0; i < f.area.size(); ++i) area += double(f.area[i]) * f.coverage[i];
      texels += f.value.size();
      wide += f.wideTexels;
    }
    json j{{"object", ob},       {"name", obj.name}, {"faces", oi.faces.size()},
           {"texels", texels},   {"area", area},     {"expected_silhouette_length", length},
           {"wide_texels", wide}};
    os << "object " << ob << " \"" << obj.name << "\": " << oi.faces.size() << " faces, " << texels << " texels, area "
       << area << ", expected silhouette length " << length;
    if (oi.mesh) {
      double sum = 0.0;
      for (float t : oi.mesh->triangle) sum += t;
      const double mean = oi.mesh->triangle.empty() ? 0.0 : sum / oi.mesh->triangle.size();
      j["mesh"] = {{"edges", oi.mesh->edge.size()},
                   {"boundary_edges", oi.mesh->topology->boundaryEdgeCount},
                   {"non_manifold_edges", oi.mesh->topology->nonManifoldEdgeCount},
                   {"mean_triangle_importance", mean}};
      os << "; mesh: " << oi.mesh->edge.size() << " edges (" << oi.mesh->topology->boundaryEdgeCount << " boundary, "
         << oi.mesh->topology->nonManifoldEdgeCount << " non-manifold), mean triangle importance " << mean;
    }
    if (!obj.importance) os << " (importance: false)";
    os << "\n";
    objects.push_back(j);
  }
  if (o.json) {
    std::cout << json{{"method", o.method},
                      {"surface_normalizer", si.surfaceNormalizer},
                      {"mesh_normalizer", si.meshNormalizer},
                      {"objects", objects}}
                     .dump()
              << "\n";
  } else {
    std::cout << os.str();
  }
  return kExitOk;
}

// -o: the colour-coded picture of paper Fig. 5 (render/importance_view.hpp).
int runPicture(const ImportanceCliOptions& o) {
  PrepareOptions po;
  po.importance = importanceOptions(o);
  const PreparedScene scene(loadScene(o.file), po);
  const int width = o.width > 0 ? o.width : scene.scene().width;
  const int height = o.height > 0 ? o.height : scene.scene().height;
  renderImportancePicture(scene, o.picture, width, height);
  if (!o.common.quiet) std::cerr << "silimp: wrote " << o.picture << " (" << width << "x" << height << ")\n";
  return kExitOk;
}

int runImportance(const ImportanceCliOptions& o) {
  ThreadLimit limit(o.common.threads);
  if (int(!o.cells.empty()) + int(!o.maps.empty()) + int(!o.picture.empty()) > 1)
    throw InputError("--cells, --maps and -o: choose one");
  if (!o.cells.empty()) return runCells(o);
  if (!o.maps.empty()) return runMaps(o);
  if (!o.picture.empty()) return runPicture(o);
  return runSummary(o);
}

const CommandRegistration reg(
    50, "importance", "Silhouette importance of cells (--cells), as map files (--maps), a picture (-o), or a summary",
    [](CLI::App& sub) {
      auto o = std::make_shared<ImportanceCliOptions>();
      sub.add_option("FILE", o->file, "Surface, mesh or scene file")->required();
      sub.add_option("--cells", o->cells, "Text file with one \"face u0 u1 v0 v1\" per line ('#' comments)");
      sub.add_flag("--json", o->json, "One JSON object per cell (--cells) or a JSON summary");
      sub.add_option("--maps", o->maps, "Folder for one map per face, one value file per mesh, and importance.json");
      sub.add_option(
          "-o,--output", o->picture,
          "The colour-coded picture (paper Fig. 5: green, blue, red) from the scene's camera, .png/.pdf/.svg");
      sub.add_option("--width", o->width, "Picture width in pixels (0: the scene's)")->check(numberIn(0, 16384));
      sub.add_option("--height", o->height, "Picture height in pixels (0: the scene's)")->check(numberIn(0, 16384));
      sub.add_option("--format", o->format, "Map files: exr, tiff (float, named channels) or png (16-bit, normalised)")
          ->check(CLI::IsMember({"exr", "tiff", "png"}));
      sub.add_option("--mesh-format", o->meshFormat, "Mesh values: ply (properties) or csv")
          ->check(CLI::IsMember({"ply", "csv"}));
      sub.add_option("--resolution", o->resolution, "Texels per side of every map (0: automatic from the face's size)")
          ->check(numberIn(0, 16384));
      sub.add_option("--max-resolution", o->maxResolution, "Automatic resolution: at most this many texels per side")
          ->check(numberIn(1, 16384));
      sub.add_option("--method", o->method, "Normalised importance from: paper (Eq. 3), exact (Theorem 2), intrinsic")
          ->check(CLI::IsMember({"paper", "exact", "intrinsic"}));
      sub.add_option("--rule", o->rule, "Mesh triangles: average (the paper's) or maximum of their edges")
          ->check(CLI::IsMember({"average", "maximum"}));
      sub.add_option("--percentile", o->percentile,
                     "Normaliser: the area-weighted quantile of the raw values that becomes 1 (1: the maximum)")
          ->check(numberIn(1e-9, 1.0));
      addThreadsOption(sub, o->common);
      sub.add_flag("--quiet", o->common.quiet, "No line saying what was written (--maps, -o)");
      sub.footer(
          "--cells keys: face, u0, u1, v0, v1, paper (Eq. 3 at the centre: (|N_u| du + |N_v| dv)/pi), exact (hull\n"
          "perimeter of the corner normals / 2pi), intrinsic (sigma at the centre, expected silhouette length\n"
          "per unit area), inside (fraction of the cell inside the face's trim); in_hemisphere: false when the\n"
          "corner normals span more than a hemisphere (exact is then 1). Faces are numbered as in `silimp probe`.\n"
          "Maps: EXR/TIFF channels paper, exact, intrinsic, mask; PNG Y (normalised) and A (mask); the top image\n"
          "row is v = v1. Details: docs/importance.md.");
      return [o] { return runImportance(*o); };
    });

}  // namespace
}  // namespace silimp::cli
