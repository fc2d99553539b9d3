#include "io/importance_files.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "io/image_file.hpp"

namespace silimp {
namespace {

// Image rows run from the top, i.e. from v1 down to v0, columns from u0.
FloatImage mapImage(const FaceMapTexels& f, bool png) {
  FloatImage img;
  img.width = f.width;
  img.height = f.height;
  if (png)
    img.channels = {"Y", "A"};  // normalised importance, trim mask
  else
    img.channels = {"paper", "exact", "intrinsic", "mask"};
  const std::size_t nc = img.channels.size();
  img.pixels.resize(static_cast<std::size_t>(f.width) * f.height * nc);
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * f.width + c;
      float* px = img.pixels.data() + (static_cast<std::size_t>(f.height - 1 - r) * f.width + c) * nc;
      if (png) {
        px[0] = f.normalized[i];
        px[1] = f.coverage[i];
      } else {
        px[0] = f.paper[i];
        px[1] = f.exact[i];
        px[2] = f.intrinsic[i];
        px[3] = f.coverage[i];
      }
    }
  return img;
}

std::string meshPly(const TriMesh& m, const MeshValues& mv) {
  std::ostringstream os;
  os.precision(9);
  os << "ply\nformat ascii 1.0\ncomment silimp importance: Theorem 1 (alpha/pi), normalised to [0,1]\n"
     << "element vertex " << m.vertexCount()
     << "\nproperty float x\nproperty float y\nproperty float z\nproperty float importance\n"
        "property float importance_normalized\n"
     << "element face " << m.triangleCount()
     << "\nproperty list uchar int vertex_indices\nproperty float importance\nproperty float importance_normalized\n"
        "property float seed_weight\nend_header\n";
  for (int v = 0; v < m.vertexCount(); ++v) {
    const Vec3& p = m.positions[v];
    os << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << mv.vertex[v] << ' ' << mv.vertexNormalized[v] << '\n';
  }
  for (int t = 0; t < m.triangleCount(); ++t) {
    const Eigen::Vector3i& f = m.triangles[t];
    os << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << ' ' << mv.triangle[t] << ' ' << mv.triangleNormalized[t] << ' '
       << mv.seedWeight[t] << '\n';
  }
  return os.str();
}

std::string vertexCsv(const TriMesh& m, const MeshValues& mv) {
  std::ostringstream os;
  os.precision(9);
  os << "vertex,x,y,z,importance,importance_normalized\n";
  for (int v = 0; v < m.vertexCount(); ++v) {
    const Vec3& p = m.positions[v];
    os << v << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << mv.vertex[v] << ',' << mv.vertexNormalized[v]
       << '\n';
  }
  return os.str();
}

std::string triangleCsv(const TriMesh& m, const MeshValues& mv) {
  std::ostringstream os;
  os.precision(9);
  os << "triangle,a,b,c,importance,importance_normalized,seed_weight\n";
  for (int t = 0; t < m.triangleCount(); ++t) {
    const Eigen::Vector3i& f = m.triangles[t];
    os << t << ',' << f[0] << ',' << f[1] << ',' << f[2] << ',' << mv.triangle[t] << ',' << mv.triangleNormalized[t]
       << ',' << mv.seedWeight[t] << '\n';
  }
  return os.str();
}

}  // namespace

const char* mapFileExtension(MapFileFormat format) {
  switch (format) {
    case MapFileFormat::Exr: return ".exr";
    case MapFileFormat::Tiff: return ".tif";
    case MapFileFormat::Png: break;
  }
  return ".png";
}

const char* mapFileLayout(MapFileFormat format) {
  if (format == MapFileFormat::Png) return "top row is v = v1; Y = normalised importance, A = trim coverage";
  return "top row is v = v1; paper, exact: probability per texel; intrinsic: sigma (1/length); mask: trim coverage";
}

void writeFaceMap(const std::string& path, const FaceMapTexels& map, MapFileFormat format) {
  const bool png = format == MapFileFormat::Png;
  const std::size_t n = static_cast<std::size_t>(std::max(map.width, 0)) * std::max(map.height, 0);
  for (std::span<const float> c : png ? std::vector{map.normalized, map.coverage}
                                      : std::vector{map.paper, map.exact, map.intrinsic, map.coverage})
    if (c.size() != n) throw std::invalid_argument("writeFaceMap: a channel does not hold width x height texels");
  writeImageFile(path, mapImage(map, png), png ? PixelType::UInt16 : PixelType::Float);
}

std::vector<std::string> writeMeshValues(const std::string& dir, const std::string& stem, const TriMesh& mesh,
                                         const MeshValues& values, MeshValueFormat format) {
  const std::filesystem::path d(dir);
  if (format == MeshValueFormat::Ply) {
    writeFileAtomically((d / (stem + ".ply")).string(), meshPly(mesh, values));
    return {stem + ".ply"};
  }
  writeFileAtomically((d / (stem + "_vertices.csv")).string(), vertexCsv(mesh, values));
  writeFileAtomically((d / (stem + "_triangles.csv")).string(), triangleCsv(mesh, values));
  return {stem + "_vertices.csv", stem + "_triangles.csv"};
}

}  // namespace silimp
