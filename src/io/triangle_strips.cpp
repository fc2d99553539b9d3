#include "io/triangle_strips.hpp"

#include <cstring>

#include "core/error.hpp"

namespace silimp {

bool plyHasStrips(const std::string& path, const PlyHeader& header) {
  const bool strips = header.hasElement("tristrips");
  if (strips && header.hasElement("face"))
    throw InputError(path + ": PLY with both faces and triangle strips is not supported");
  return strips;
}

std::string plyStripsAsFaces(const std::string& path, const PlyHeader& header, std::string bytes) {
  const std::size_t at = bytes.find("element tristrips");
  if (at == std::string::npos || at >= header.bytes)
    throw InputError(path + ": PLY strips element must read 'element tristrips <count>'");
  bytes.replace(at, std::strlen("element tristrips"), "element face");
  return bytes;
}

void appendStripTriangles(const std::string& path, unsigned strip, const unsigned* indices, unsigned count,
                          unsigned vertexCount, int base, RawPolygons& out) {
  constexpr unsigned kRestart = 0xffffffffu;
  unsigned a = kRestart, b = kRestart;
  bool odd = false;
  for (unsigned k = 0; k < count; ++k) {
    const unsigned c = indices[k];
    if (c == kRestart) {
      a = b = kRestart;
      odd = false;
      continue;
    }
    if (c >= vertexCount)
      throw InputError(path + ": triangle strip " + std::to_string(strip) + " has vertex index " + std::to_string(c) +
                       " out of range [0, " + std::to_string(vertexCount) + ")");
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

}  // namespace silimp
