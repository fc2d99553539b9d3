#include "io/mesh_reader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "io/assimp_log.hpp"
#include "io/file_format.hpp"
#include "io/mesh_sniff.hpp"
#include "io/mesh_welding.hpp"
#include "io/ply_header.hpp"
#include "io/raw_polygons.hpp"
#include "io/text_file.hpp"
#include "io/triangle_strips.hpp"

namespace silimp {
namespace {

std::uint64_t fileSize(const std::string& path) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot open file");
  return n;
}

// What Assimp is to read: the file itself, or (PLY triangle strips) a copy
// with the strips renamed to faces.
struct ImportSource {
  bool strips = false;
  std::string stripsAsFaces;
};

// Checks what the file declares against its size where Assimp does not
// (PLY counts, binary STL triangle count), and prepares strips.
// An OFF header ("OFF" or a variant such as COFF, then the vertex, face and
// edge counts) against the file's size: each vertex line holds at least
// three numbers ("0 0 0\n", 6 bytes), each face line at least a count and
// an index ("1 0\n"). Assimp allocates what the header claims before it
// reads, so a damaged count would cost gigabytes before any error.
void checkOffLength(const std::string& path, const std::string& head, std::uint64_t size) {
  std::istringstream in(head);
  std::string word;
  while (in >> word && word[0] == '#') std::getline(in, word);  // comment lines
  // Assimp reads the counts right after "OFF", even with no space between
  // ("OFF747774 0777..." declared 747774 vertices and 7.8e14 faces), and
  // reads a file named .off without the keyword from its first word.
  const std::size_t keyword = word.find("OFF");
  if (keyword == std::string::npos && lowerExtension(path) != ".off") return;
  std::string counts[2] = {keyword == std::string::npos ? word : word.substr(keyword + 3), ""};
  while (in >> std::ws && in.peek() == '#') std::getline(in, word);
  if (counts[0].empty() && !(in >> counts[0])) return;  // Assimp names what is wrong
  if (!(in >> counts[1])) return;
  std::uint64_t values[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    // Assimp reads a count's leading digits (and wraps past 64 bits), so do we.
    const std::string& c = counts[k];
    const auto r = std::from_chars(c.data(), c.data() + c.size(), values[k]);
    if (r.ec == std::errc::result_out_of_range)
      throw InputError(path + ": damaged OFF: the header's count " + c.substr(0, 24) + (c.size() > 24 ? "..." : "") +
                       " is too large");
    if (r.ec != std::errc()) return;  // no digits: Assimp names what is wrong
  }
  const std::uint64_t vertices = values[0], faces = values[1];
  const double need = 6.0 * static_cast<double>(vertices) + 4.0 * static_cast<double>(faces);
  if (need > static_cast<double>(size))
    throw InputError(path + ": truncated or damaged OFF: the header declares " + std::to_string(vertices) +
                     " vertices and " + std::to_string(faces) + " faces, more than the file's " +
                     std::to_string(size) + " bytes can hold");
}

ImportSource checkDeclaredSizes(const std::string& path, const std::string& head, std::uint64_t size) {
  ImportSource src;
  // Assimp reads a file as PLY by its name or a leading "ply" in any case,
  // and loops for ever on a header it cannot end: such files must pass our
  // header check first.
  const bool plyLike = lowerExtension(path) == ".ply" ||
                       (head.size() >= 3 && std::tolower(static_cast<unsigned char>(head[0])) == 'p' &&
                        std::tolower(static_cast<unsigned char>(head[1])) == 'l' &&
                        std::tolower(static_cast<unsigned char>(head[2])) == 'y');
  if (plyLike && !isPlyHead(head)) throw InputError(path + ": not a PLY file (its first line is not \"ply\")");
  if (isPlyHead(head)) {
    const PlyHeader ply = parsePlyHeader(path, head);
    const std::string data = ply.ascii ? readFilePrefix(path, size) : std::string();
    checkPlyLength(path, ply, ply.ascii ? data : head, size);
    src.strips = plyHasStrips(path, ply);
    if (src.strips) src.stripsAsFaces = plyStripsAsFaces(path, ply, ply.ascii ? data : readFilePrefix(path, size));
  } else if (lowerExtension(path) == ".stl" && head.rfind("solid", 0) != 0 && size >= 84 &&
             !binaryStlSizeMatches(head, size)) {
    const std::uint32_t n = binaryStlTriangleCount(head);
    throw InputError(path + ": truncated or damaged binary STL: " + std::to_string(n) + " triangles need " +
                     std::to_string(84 + 50ull * n) + " bytes, the file has " + std::to_string(size));
  } else {
    checkOffLength(path, head, size);
  }
  return src;
}

// Only positions matter: dropping the rest lets JoinIdenticalVertices weld
// by position alone (vertices split for texture seams join again).
void keepPositionsOnly(Assimp::Importer& importer) {
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
}

void checkFinite(const std::string& path, const aiScene* scene) {
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& p = mesh->mVertices[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        std::ostringstream s;
        s << path << ": non-finite vertex coordinate (" << p.x << ", " << p.y << ", " << p.z << ")";
        throw InputError(s.str());
      }
    }
  }
}

// Faces with no corners or corners past the mesh's vertices: Assimp's PLY
// loader passes them on from misaligned data, and its post-processing steps
// crash on them.
void checkFaceIndices(const std::string& path, const aiScene* scene) {
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices)
        throw InputError(path + ": face " + std::to_string(f) + " has no corners");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw InputError(path + ": face " + std::to_string(f) + " names vertex " + std::to_string(face.mIndices[k]) +
                           " of " + std::to_string(mesh->mNumVertices));
    }
  }
}

// Appends the mesh's vertices and returns the index of its first.
int appendPositions(const aiMesh* mesh, RawPolygons& out) {
  const int base = static_cast<int>(out.positions.size());
  for (unsigned i = 0; i < mesh->mNumVertices; ++i)
    out.positions.emplace_back(mesh->mVertices[i].x, mesh->mVertices[i].y, mesh->mVertices[i].z);
  return base;
}

void appendFaces(const aiMesh* mesh, RawPolygons& out) {
  const int base = appendPositions(mesh, out);
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices < 3) continue;  // points and lines carry no surface (counted before)
    out.faceSizes.push_back(static_cast<int>(face.mNumIndices));
    for (unsigned k = 0; k < face.mNumIndices; ++k) out.faceIndices.push_back(base + static_cast<int>(face.mIndices[k]));
  }
}

// Each "face" Assimp read from the renamed PLY is one strip.
void appendStrips(const std::string& path, const aiMesh* mesh, RawPolygons& out) {
  const int base = appendPositions(mesh, out);
  for (unsigned f = 0; f < mesh->mNumFaces; ++f)
    appendStripTriangles(path, f, mesh->mFaces[f].mIndices, mesh->mFaces[f].mNumIndices, mesh->mNumVertices, base,
                         out);
}

// Records each mesh's polygons, then lets Assimp triangulate in place:
// polygon k becomes the next size_k - 2 triangles of its mesh. Keeps the
// record in raw.polygonSizes when the triangle counts bear it out.
const aiScene* triangulate(const std::string& path, Assimp::Importer& importer, const aiScene* scene,
                           RawPolygons& raw) {
  std::vector<int> sizes;
  std::vector<std::size_t> expected(scene->mNumMeshes, 0);
  bool anyPolygon = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const unsigned n = mesh->mFaces[f].mNumIndices;
      if (n < 3) continue;
      sizes.push_back(static_cast<int>(n));
      expected[m] += n - 2;
      anyPolygon = anyPolygon || n > 3;
    }
  }
  if (!anyPolygon) return scene;
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
  if (!scene) throw InputError(path + ": " + importer.GetErrorString());
  for (unsigned m = 0; m < scene->mNumMeshes && m < expected.size(); ++m) {
    std::size_t tris = 0;
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) tris += scene->mMeshes[m]->mFaces[f].mNumIndices == 3;
    raw.polygonSizesValid = raw.polygonSizesValid && tris == expected[m];
  }
  raw.polygonSizesValid = raw.polygonSizesValid && scene->mNumMeshes == expected.size();
  if (raw.polygonSizesValid) raw.polygonSizes = std::move(sizes);
  return scene;
}

RawPolygons importPolygons(const std::string& path, bool triangulated, std::vector<std::string>* warnings) {
  const std::uint64_t size = fileSize(path);
  if (size == 0) throw InputError(path + ": empty file");
  const std::string head = readFilePrefix(path, 1 << 16);
  if (head.empty()) throw InputError(path + ": cannot read file");
  const ImportSource src = checkDeclaredSizes(path, head, size);

  Assimp::Importer importer;
  keepPositionsOnly(importer);
  AssimpLogCapture log;
  const aiScene* scene =
      src.strips ? importer.ReadFileFromMemory(src.stripsAsFaces.data(), src.stripsAsFaces.size(), 0, "ply")
                 : importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene) {
    const std::string why = importer.GetErrorString();
    // Assimp catches its own allocation failure and reports it as text.
    if (why.find("bad_alloc") != std::string::npos)
      throw InputError(path + ": out of memory while reading it (a damaged count or vertex index?)");
    throw InputError(path + ": " + why);
  }
  if (const std::string* m = log.firstDataLoss()) throw InputError(path + ": " + *m);
  checkFinite(path, scene);

  RawPolygons raw;
  if (src.strips) {
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) appendStrips(path, scene->mMeshes[m], raw);
  } else {
    checkFaceIndices(path, scene);  // (strips are checked as they are unrolled)
    // Points and lines carry no surface: post-processing removes them, and
    // the partial-read warning counts them.
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
      for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f)
        raw.pointsAndLines += scene->mMeshes[m]->mFaces[f].mNumIndices < 3;
    scene = importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices |
                                         aiProcess_SortByPType | aiProcess_PreTransformVertices);
    if (!scene) throw InputError(path + ": no triangles or polygons (" + importer.GetErrorString() + ")");
    if (triangulated) scene = triangulate(path, importer, scene, raw);
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) appendFaces(scene->mMeshes[m], raw);
  }
  weldAndCompact(raw, !src.strips && scene->mNumMeshes > 1, warnings);
  if (!raw.polygonSizesValid) raw.polygonSizes.clear();
  if (raw.faceSizes.empty()) throw InputError(path + ": no triangles or polygons");
  return raw;
}

}  // namespace

TriMesh readMesh(const std::string& path, std::vector<std::string>* warnings) {
  RawPolygons raw = importPolygons(path, true, warnings);
  TriMesh mesh;
  mesh.positions = std::move(raw.positions);
  mesh.triangles.reserve(raw.faceSizes.size());
  std::size_t at = 0;
  for (int size : raw.faceSizes) {
    if (size == 3)
      mesh.triangles.emplace_back(raw.faceIndices[at], raw.faceIndices[at + 1], raw.faceIndices[at + 2]);
    at += size;
  }
  mesh.polygonSizes = std::move(raw.polygonSizes);
  if (mesh.triangles.size() != raw.faceSizes.size()) mesh.polygonSizes.clear();
  try {
    validateMesh(mesh);
  } catch (const InputError& e) {
    rethrowWithFile(path, e);
  }
  return mesh;
}

PolygonMesh readPolygonMesh(const std::string& path, std::vector<std::string>* warnings) {
  RawPolygons raw = importPolygons(path, false, warnings);
  PolygonMesh mesh;
  mesh.positions = std::move(raw.positions);
  mesh.faceSizes = std::move(raw.faceSizes);
  mesh.faceIndices = std::move(raw.faceIndices);
  try {
    validatePolygonMesh(mesh);
  } catch (const InputError& e) {
    rethrowWithFile(path, e);
  }
  return mesh;
}

}  // namespace silimp
