#include "io/ply_header.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>
#include <string_view>

#include "core/error.hpp"

namespace silimp {
namespace {

int plyTypeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// The rest of a "property TYPE NAME" or "property list COUNT ITEM NAME" line.
PlyProperty parseProperty(const std::string& path, const std::string& line, std::istringstream& words) {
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
  return p;
}

// One non-blank line per element instance.
void checkAsciiLength(const std::string& path, const PlyHeader& h, const std::string& data) {
  std::uint64_t declared = 0;
  for (const PlyElement& e : h.elements) declared += e.count;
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
}

// A number as Assimp's ASCII PLY reader takes it: an optional sign, then its
// leading digits (saturating; a token without digits is 0).
std::int64_t leadingNumber(std::string_view token) {
  std::size_t i = 0;
  const bool negative = !token.empty() && token[0] == '-';
  if (!token.empty() && (token[0] == '-' || token[0] == '+')) ++i;
  std::int64_t v = 0;
  for (; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i)
    v = v > (INT64_MAX - 9) / 10 ? INT64_MAX : v * 10 + (token[i] - '0');
  return negative ? -v : v;
}

// Every face's list holds as many items as its count says, and its vertex
// indices name declared vertices. Assimp allocates a list by its count before
// reading it (a count of 7.7 10^22 asked for 20 GB), and indices are better
// refused here than after Assimp has built the mesh.
void checkAsciiFaceIndices(const std::string& path, const PlyHeader& h, const std::string& data) {
  std::uint64_t vertices = 0;
  for (const PlyElement& e : h.elements)
    if (e.name == "vertex") vertices = e.count;
  std::size_t at = h.bytes, lineEnd = at;
  // Moves to the next non-blank line (an element line) and finds its end.
  auto nextLine = [&]() -> bool {
    while (at < data.size()) {
      lineEnd = data.find('\n', at);
      if (lineEnd == std::string::npos) lineEnd = data.size();
      if (data.find_first_not_of(" \t\r", at) < lineEnd) return true;
      at = lineEnd + 1;  // blank: not an element line
    }
    return false;
  };
  // The next whitespace-separated token of the line; empty at its end.
  auto token = [&]() -> std::string_view {
    while (at < lineEnd && std::isspace(static_cast<unsigned char>(data[at]))) ++at;
    const std::size_t from = at;
    while (at < lineEnd && !std::isspace(static_cast<unsigned char>(data[at]))) ++at;
    return std::string_view(data).substr(from, at - from);
  };
  for (const PlyElement& e : h.elements) {
    const bool faces = e.name == "face";
    for (std::uint64_t n = 0; n < e.count && nextLine(); ++n, at = lineEnd + 1) {
      if (!faces) continue;
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          token();
          continue;
        }
        // Assimp allocates a list by its count before it reads the items.
        const std::int64_t count = leadingNumber(token());
        const bool indices = p.name == "vertex_indices" || p.name == "vertex_index";
        for (std::int64_t k = 0; k < count; ++k) {
          const std::string_view item = token();
          if (item.empty())
            throw InputError(path + ": damaged PLY: face " + std::to_string(n) + " says its list '" + p.name +
                             "' has " + std::to_string(count) + " items, its line holds " + std::to_string(k));
          const std::int64_t v = leadingNumber(item);
          if (indices && (v < 0 || static_cast<std::uint64_t>(v) >= vertices))
            throw InputError(path + ": damaged PLY: face " + std::to_string(n) + " has vertex index " +
                             std::to_string(v) + " out of range [0, " + std::to_string(vertices) + ")");
        }
      }
    }
  }
}

// The fixed-size part of every instance.
void checkBinaryLength(const std::string& path, const PlyHeader& h, std::uint64_t size) {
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

}  // namespace

bool PlyHeader::hasElement(const std::string& name) const {
  return std::any_of(elements.begin(), elements.end(), [&](const PlyElement& e) { return e.name == name; });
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
    // Assimp reads on for ever after an end_header or format line it does
    // not take (trailing bytes, another version): both are checked whole.
    if (w == "end_header") {
      if (line.find_first_not_of(" \t", 10) != std::string::npos)
        throw InputError(path + ": PLY end_header line has more on it");
      break;
    }
    if (w == "format") {
      std::string f, version, rest;
      words >> f >> version;
      if (f != "ascii" && f != "binary_little_endian" && f != "binary_big_endian")
        throw InputError(path + ": unknown PLY format '" + f + "'");
      if (version != "1.0" || (words >> rest)) throw InputError(path + ": PLY format line is not '" + f + " 1.0'");
      h.ascii = f == "ascii";
      formatSeen = true;
    } else if (w == "element") {
      PlyElement e;
      long long count = -1;
      words >> e.name >> count;
      if (!words || count < 0) throw InputError(path + ": bad PLY element line '" + line + "'");
      e.count = static_cast<std::uint64_t>(count);
      // Assimp corrupts its heap on a header with two vertex or face elements
      // (found by fuzzing); no file means anything by it.
      if (h.hasElement(e.name)) throw InputError(path + ": damaged PLY: element '" + e.name + "' declared twice");
      h.elements.push_back(e);
    } else if (w == "property") {
      if (h.elements.empty()) throw InputError(path + ": PLY property before any element");
      h.elements.back().properties.push_back(parseProperty(path, line, words));
    }
    // "ply", comments and obj_info lines carry nothing checked here.
  }
  if (!formatSeen) throw InputError(path + ": PLY header has no format line");
  if (std::none_of(h.elements.begin(), h.elements.end(), [](const PlyElement& e) { return e.name == "vertex"; }))
    throw InputError(path + ": PLY header declares no vertex element");
  h.bytes = at;
  return h;
}

void checkPlyLength(const std::string& path, const PlyHeader& h, const std::string& data, std::uint64_t size) {
  if (h.ascii) {
    // ASCII PLY is text: Assimp's reader takes a NUL for the end of its
    // buffer and then allocated 19 GB (found by fuzzing).
    if (const std::size_t nul = data.find('\0'); nul != std::string::npos)
      throw InputError(path + ": damaged PLY: a NUL byte at offset " + std::to_string(nul) + " of an ASCII file");
    checkAsciiLength(path, h, data);
    checkAsciiFaceIndices(path, h, data);
  } else {
    checkBinaryLength(path, h, size);
  }
}

}  // namespace silimp
