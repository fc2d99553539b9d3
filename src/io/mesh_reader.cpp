#include "io/mesh_reader.hpp"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/Logger.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numeric>
#include <sstream>

#include "core/error.hpp"

namespace silimp {

namespace {

// ---------------------------------------------------------------------------
// Assimp's logger: silent, but its errors are kept. Some loaders report data
// loss only there (OFF clamps an index out of range to the last vertex and
// logs "Vertex index is out of range"; a wrong count in an OFF header is
// logged, then the import goes on). Messages go to the importing thread's
// list, so imports on several threads do not mix.

thread_local std::vector<std::string>* t_assimpErrors = nullptr;

class CaptureLogger : public Assimp::Logger {
 public:
  CaptureLogger() : Assimp::Logger(Assimp::Logger::NORMAL) {}
  bool attachStream(Assimp::LogStream*, unsigned int) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned int) override { return false; }

 private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char* message) override { keep(message); }
  void OnError(const char* message) override { keep(message); }
  static void keep(const char* message) {
    if (t_assimpErrors) t_assimpErrors->emplace_back(message);
  }
};

void installLogger() {
  static std::once_flag once;
  static CaptureLogger logger;
  std::call_once(once, [] { Assimp::DefaultLogger::set(&logger); });
}

// Logged messages that mean the data read is not the data in the file.
// (Others, such as a missing OBJ material library, are harmless here.)
bool isDataLoss(const std::string& m) {
  static const char* const kFatal[] = {"out of range", "is incorrect", "unexpected EOF", "too small", "Invalid number",
                                       "not yet complete", "was expected", "more than 3 vertices", "zero indices"};
  for (const char* f : kFatal)
    if (m.find(f) != std::string::npos) return true;
  return false;
}

// Collects Assimp's messages for one import on this thread.
class LogCapture {
 public:
  LogCapture() {
    installLogger();
    previous_ = t_assimpErrors;
    t_assimpErrors = &messages_;
  }
  ~LogCapture() { t_assimpErrors = previous_; }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  const std::string* firstDataLoss() const {
    for (const std::string& m : messages_)
      if (isDataLoss(m)) return &m;
    return nullptr;
  }

 private:
  std::vector<std::string> messages_;
  std::vector<std::string>* previous_ = nullptr;
};

// ---------------------------------------------------------------------------
// File access.

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string readBytes(const std::string& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::string data;
  std::array<char, 65536> buf;
  while (data.size() < limit && in) {
    in.read(buf.data(), static_cast<std::streamsize>(std::min(buf.size(), limit - data.size())));
    data.append(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return data;
}

std::uint64_t fileSize(const std::string& path) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot open file");
  return n;
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool isPly(const std::string& head) {
  return head.size() >= 4 && startsWith(head, "ply") && (head[3] == '\n' || head[3] == '\r');
}

// OFF and its variants: [ST][C][N][4][n]OFF.
bool isOff(const std::string& head) {
  std::size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  std::size_t j = i;
  while (j < head.size() && j < i + 5 && std::strchr("STCN4n", head[j]) != nullptr) ++j;
  return head.compare(j, 3, "OFF") == 0;
}

// A binary STL is an 80-byte header, a triangle count and 50 bytes a triangle.
bool binaryStlSizeMatches(const std::string& head, std::uint64_t size) {
  if (head.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, head.data() + 80, 4);  // little-endian, as the format and x86
  return size == 84 + 50ull * n;
}

bool hasObjVertexLine(const std::string& head) {
  for (std::size_t at = 0; at < head.size();) {
    if (head.compare(at, 2, "v ") == 0 || head.compare(at, 2, "v\t") == 0) return true;
    const std::size_t nl = head.find('\n', at);
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  return false;
}

// ---------------------------------------------------------------------------
// PLY header: enough to check counts against the data (Assimp reads a
// truncated ASCII PLY without complaint, repeating the last face) and to
// route triangle strips around Assimp 5.2's strip bug (assimp#6296: only one
// triangle survives), by reading the strips as one polygon each and
// decoding them here.

struct PlyProperty {
  bool list = false;
  int size = 0;       // bytes of a scalar property or of a list's count
  std::string name;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  bool ascii = false;
  std::size_t bytes = 0;  // header length, through "end_header\n"
  std::vector<PlyElement> elements;
};

int plyTypeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

PlyHeader parsePlyHeader(const std::string& path, const std::string& head) {
  PlyHeader h;
  std::size_t at = 0;
  bool formatSeen = false;
  for (;;) {
    const std::size_t nl = head.find('\n', at);
    if (nl == std::string::npos) throw InputError(path + ": PLY header has no end_header line");
    std::string line = head.substr(at, nl - at);
    at = nl + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w == "end_header") break;
    if (w == "format") {
      std::string f;
      words >> f;
      if (f != "ascii" && f != "binary_little_endian" && f != "binary_big_endian")
        throw InputError(path + ": unknown PLY format '" + f + "'");
      h.ascii = f == "ascii";
      formatSeen = true;
    } else if (w == "element") {
      PlyElement e;
      long long count = -1;
      words >> e.name >> count;
      if (!words || count < 0) throw InputError(path + ": bad PLY element line '" + line + "'");
      e.count = static_cast<std::uint64_t>(count);
      h.elements.push_back(e);
    } else if (w == "property") {
      if (h.elements.empty()) throw InputError(path + ": PLY property before any element");
      PlyProperty p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string countType, itemType;
        words >> countType >> itemType;
        p.list = true;
        p.size = plyTypeSize(countType);
        if (plyTypeSize(itemType) == 0) p.size = 0;
      } else {
        p.size = plyTypeSize(type);
      }
      words >> p.name;
      if (!words || p.size == 0) throw InputError(path + ": bad PLY property line '" + line + "'");
      h.elements.back().properties.push_back(p);
    }
    // "ply", comments and obj_info lines carry nothing checked here.
  }
  if (!formatSeen) throw InputError(path + ": PLY header has no format line");
  h.bytes = at;
  return h;
}

// The data must hold at least what the header declares: one line per element
// instance (ASCII), or the fixed-size part of every instance (binary; a list
// counts only its length field, so this is a lower bound).
void checkPlyLength(const std::string& path, const PlyHeader& h, const std::string& data, std::uint64_t size) {
  std::uint64_t declared = 0;
  for (const PlyElement& e : h.elements) declared += e.count;
  if (h.ascii) {
    std::uint64_t lines = 0;
    bool blank = true;
    for (std::size_t i = h.bytes; i < data.size(); ++i) {
      const char c = data[i];
      if (c == '\n') {
        lines += !blank;
        blank = true;
      } else if (!std::isspace(static_cast<unsigned char>(c))) {
        blank = false;
      }
    }
    lines += !blank;
    if (lines < declared)
      throw InputError(path + ": truncated PLY: the header declares " + std::to_string(declared) +
                       " element lines, the file holds " + std::to_string(lines));
  } else {
    std::uint64_t need = h.bytes;
    for (const PlyElement& e : h.elements) {
      std::uint64_t per = 0;
      for (const PlyProperty& p : e.properties) per += p.size;
      need += per * e.count;
    }
    if (size < need)
      throw InputError(path + ": truncated PLY: the header needs at least " + std::to_string(need) +
                       " bytes, the file has " + std::to_string(size));
  }
}

// ---------------------------------------------------------------------------
// Merging Assimp's meshes.

// All polygons of a file, before any welding across meshes.
struct RawPolygons {
  std::vector<Vec3> positions;
  std::vector<int> faceSizes, faceIndices;
  std::vector<int> polygonSizes;  // when triangulated: the source polygons
  bool polygonSizesValid = true;
};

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

void appendFaces(const aiMesh* mesh, RawPolygons& out) {
  const int base = static_cast<int>(out.positions.size());
  for (unsigned i = 0; i < mesh->mNumVertices; ++i)
    out.positions.emplace_back(mesh->mVertices[i].x, mesh->mVertices[i].y, mesh->mVertices[i].z);
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices < 3) continue;  // points and lines carry no surface
    out.faceSizes.push_back(static_cast<int>(face.mNumIndices));
    for (unsigned k = 0; k < face.mNumIndices; ++k) out.faceIndices.push_back(base + static_cast<int>(face.mIndices[k]));
  }
}

// Decodes triangle strips (read as one polygon each; -1 restarts a strip)
// into triangles, alternating the winding so that all face the same way.
// Degenerate triangles, which strips use as joints, are skipped.
void appendStrips(const std::string& path, const aiMesh* mesh, RawPolygons& out) {
  const int base = static_cast<int>(out.positions.size());
  for (unsigned i = 0; i < mesh->mNumVertices; ++i)
    out.positions.emplace_back(mesh->mVertices[i].x, mesh->mVertices[i].y, mesh->mVertices[i].z);
  constexpr unsigned kRestart = 0xffffffffu;
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& strip = mesh->mFaces[f];
    unsigned a = kRestart, b = kRestart;
    bool odd = false;
    for (unsigned k = 0; k < strip.mNumIndices; ++k) {
      const unsigned c = strip.mIndices[k];
      if (c == kRestart) {
        a = b = kRestart;
        odd = false;
        continue;
      }
      if (c >= mesh->mNumVertices)
        throw InputError(path + ": triangle strip " + std::to_string(f) + " has vertex index " + std::to_string(c) +
                         " out of range [0, " + std::to_string(mesh->mNumVertices) + ")");
      if (a != kRestart && b != kRestart) {
        if (a != b && b != c && c != a) {
          const unsigned t[3] = {odd ? b : a, odd ? a : b, c};
          out.faceSizes.push_back(3);
          for (unsigned v : t) out.faceIndices.push_back(base + static_cast<int>(v));
        }
        odd = !odd;
      }
      a = b;
      b = c;
    }
  }
}

// Welds exactly coincident positions (across the file's meshes), drops
// faces that then repeat a vertex and vertices no face uses.
void weldAndCompact(RawPolygons& raw, bool weld, std::vector<std::string>* warnings) {
  const std::size_t nv = raw.positions.size();
  std::vector<int> remap(nv);
  std::iota(remap.begin(), remap.end(), 0);
  if (weld) {
    std::vector<int> order(nv);
    std::iota(order.begin(), order.end(), 0);
    auto less = [&](int a, int b) {
      const Vec3 &p = raw.positions[a], &q = raw.positions[b];
      if (p.x() != q.x()) return p.x() < q.x();
      if (p.y() != q.y()) return p.y() < q.y();
      if (p.z() != q.z()) return p.z() < q.z();
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t i = 1; i < nv; ++i)
      if (raw.positions[order[i]] == raw.positions[order[i - 1]]) remap[order[i]] = remap[order[i - 1]];
  }
  std::vector<int> sizes, indices, sorted;
  std::size_t at = 0, dropped = 0;
  for (int size : raw.faceSizes) {
    const auto first = raw.faceIndices.begin() + static_cast<std::ptrdiff_t>(at);
    at += size;
    sorted.clear();
    for (auto it = first; it != first + size; ++it) sorted.push_back(remap[*it]);
    const std::size_t start = indices.size();
    indices.insert(indices.end(), sorted.begin(), sorted.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      indices.resize(start);
      ++dropped;
      continue;
    }
    sizes.push_back(size);
  }
  if (dropped) {
    if (warnings) warnings->push_back("dropped " + std::to_string(dropped) + " face(s) that repeat a vertex (degenerate)");
    raw.polygonSizesValid = false;  // the record of source polygons no longer matches
  }
  // Keep the used vertices in their relative order.
  std::vector<int> newIndex(nv, -1);
  for (int v : indices) newIndex[v] = 0;
  std::vector<Vec3> positions;
  for (std::size_t v = 0; v < nv; ++v)
    if (newIndex[v] == 0) {
      newIndex[v] = static_cast<int>(positions.size());
      positions.push_back(raw.positions[v]);
    }
  for (int& v : indices) v = newIndex[v];
  raw.positions = std::move(positions);
  raw.faceSizes = std::move(sizes);
  raw.faceIndices = std::move(indices);
}

// ---------------------------------------------------------------------------
// The import.

RawPolygons importPolygons(const std::string& path, bool triangulate, std::vector<std::string>* warnings) {
  const std::uint64_t size = fileSize(path);
  if (size == 0) throw InputError(path + ": empty file");
  const std::string head = readBytes(path, 1 << 16);
  if (head.empty()) throw InputError(path + ": cannot read file");

  Assimp::Importer importer;
  // Only positions matter: dropping the rest lets JoinIdenticalVertices weld
  // by position alone (vertices split for texture seams join again).
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  LogCapture log;
  RawPolygons raw;

  bool strips = false;
  std::string stripped;  // the file with its strips renamed to faces
  if (isPly(head)) {
    const PlyHeader ply = parsePlyHeader(path, head);
    const std::string data = ply.ascii ? readBytes(path, size) : std::string();
    checkPlyLength(path, ply, ply.ascii ? data : head, size);
    const bool hasFaces = std::any_of(ply.elements.begin(), ply.elements.end(),
                                      [](const PlyElement& e) { return e.name == "face"; });
    strips = std::any_of(ply.elements.begin(), ply.elements.end(),
                         [](const PlyElement& e) { return e.name == "tristrips"; });
    if (strips && hasFaces)
      throw InputError(path + ": PLY with both faces and triangle strips is not supported");
    if (strips) {
      stripped = ply.ascii ? data : readBytes(path, size);
      const std::size_t at = stripped.find("element tristrips");
      if (at == std::string::npos || at >= ply.bytes)
        throw InputError(path + ": PLY strips element must read 'element tristrips <count>'");
      stripped.replace(at, std::strlen("element tristrips"), "element face");
    }
  } else if (lowerExtension(path) == ".stl" && !startsWith(head, "solid") && size >= 84 &&
             !binaryStlSizeMatches(head, size)) {
    std::uint32_t n = 0;
    std::memcpy(&n, head.data() + 80, 4);
    throw InputError(path + ": truncated or damaged binary STL: " + std::to_string(n) + " triangles need " +
                     std::to_string(84 + 50ull * n) + " bytes, the file has " + std::to_string(size));
  }

  const aiScene* scene =
      strips ? importer.ReadFileFromMemory(stripped.data(), stripped.size(), 0, "ply")
             : importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene) throw InputError(path + ": " + importer.GetErrorString());
  if (const std::string* m = log.firstDataLoss()) throw InputError(path + ": " + *m);
  checkFinite(path, scene);

  if (strips) {
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) appendStrips(path, scene->mMeshes[m], raw);
    raw.polygonSizes.clear();
  } else {
    scene = importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices |
                                         aiProcess_SortByPType | aiProcess_PreTransformVertices);
    if (!scene) throw InputError(path + ": no triangles or polygons (" + importer.GetErrorString() + ")");
    if (triangulate) {
      // Record each mesh's polygons, then let Assimp triangulate in place:
      // polygon k becomes the next size_k - 2 triangles of its mesh.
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
      if (anyPolygon) {
        scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
        if (!scene) throw InputError(path + ": " + importer.GetErrorString());
        for (unsigned m = 0; m < scene->mNumMeshes && m < expected.size(); ++m) {
          std::size_t tris = 0;
          for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) tris += scene->mMeshes[m]->mFaces[f].mNumIndices == 3;
          raw.polygonSizesValid = raw.polygonSizesValid && tris == expected[m];
        }
        raw.polygonSizesValid = raw.polygonSizesValid && scene->mNumMeshes == expected.size();
        if (raw.polygonSizesValid) raw.polygonSizes = std::move(sizes);
      }
    }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) appendFaces(scene->mMeshes[m], raw);
  }
  weldAndCompact(raw, !strips && scene->mNumMeshes > 1, warnings);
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

bool looksLikeMesh(const std::string& path, const std::string& head) {
  if (isPly(head) || isOff(head) || startsWith(head, "solid") || hasObjVertexLine(head)) return true;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && binaryStlSizeMatches(head, size)) return true;
  const std::string ext = lowerExtension(path);
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off";
}

}  // namespace silimp
