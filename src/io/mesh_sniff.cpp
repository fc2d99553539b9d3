#include "io/mesh_sniff.hpp"

#include <cctype>
#include <cstring>
#include <filesystem>

#include "io/file_format.hpp"

namespace silimp {
namespace {

// OFF and its variants: [ST][C][N][4][n]OFF.
bool isOffHead(const std::string& head) {
  std::size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  std::size_t j = i;
  while (j < head.size() && j < i + 5 && std::strchr("STCN4n", head[j]) != nullptr) ++j;
  return head.compare(j, 3, "OFF") == 0;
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

}  // namespace

bool isPlyHead(const std::string& head) {
  return head.size() >= 4 && head.rfind("ply", 0) == 0 && (head[3] == '\n' || head[3] == '\r');
}

std::uint32_t binaryStlTriangleCount(const std::string& head) {
  std::uint32_t n = 0;
  std::memcpy(&n, head.data() + 80, 4);  // little-endian, as the format and x86
  return n;
}

bool binaryStlSizeMatches(const std::string& head, std::uint64_t size) {
  return head.size() >= 84 && size == 84 + 50ull * binaryStlTriangleCount(head);
}

bool looksLikeMesh(const std::string& path, const std::string& head) {
  if (isPlyHead(head) || isOffHead(head) || head.rfind("solid", 0) == 0 || hasObjVertexLine(head)) return true;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && binaryStlSizeMatches(head, size)) return true;
  const std::string ext = lowerExtension(path);
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off";
}

}  // namespace silimp
