#include "fuzz_support.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace silimp::fuzz {
namespace {

const std::filesystem::path& ownFolder() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("silimp-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d / "empty");
    return d;
  }();
  return dir;
}

}  // namespace

std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

std::string inputFile(const std::string& name, std::string_view bytes) {
  const std::string path = (ownFolder() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) fail("cannot write " + path);
  return path;
}

const std::string& emptyFolder() {
  static const std::string dir = (ownFolder() / "empty").string();
  return dir;
}

void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::abort();
}

void checkFaces(const std::vector<Face>& faces) {
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Face& f = faces[i];
    if (!f.surface) fail("face " + std::to_string(i) + " has no surface");
    const Domain d = f.surface->domain();
    if (!(d.u0 <= d.u1 && d.v0 <= d.v1) || !std::isfinite(d.u0) || !std::isfinite(d.u1) || !std::isfinite(d.v0) ||
        !std::isfinite(d.v1))
      fail("face " + std::to_string(i) + ": bad domain");
    for (const auto& [u, v] : {std::pair{d.u0, d.v0}, {d.u1, d.v0}, {d.u0, d.v1}, {d.u1, d.v1},
                               {d.center().x(), d.center().y()}}) {
      const SurfacePoint p = f.surface->evaluate(u, v);
      if (!p.d.p.allFinite() || !p.f.n.allFinite()) fail("face " + std::to_string(i) + ": non-finite point or normal");
    }
  }
}

void checkMesh(const TriMesh& mesh) {
  for (const Vec3& p : mesh.positions)
    if (!p.allFinite()) fail("non-finite mesh vertex");
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= mesh.vertexCount()) fail("triangle corner out of range");
}

}  // namespace silimp::fuzz
