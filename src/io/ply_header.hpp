// A PLY file's header: enough to check the declared counts against the data
// (Assimp reads a truncated ASCII PLY without complaint, repeating the last
// face) and to find triangle strips (io/triangle_strips.hpp). Plumbing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace silimp {

struct PlyProperty {
  bool list = false;
  int size = 0;  // bytes of a scalar property or of a list's count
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
  bool hasElement(const std::string& name) const;
};

// Parses the header at the start of `head`. Throws InputError "<file>: <problem>".
PlyHeader parsePlyHeader(const std::string& path, const std::string& head);

// The data must hold at least what the header declares: one line per element
// instance (ASCII: `data` is the whole file), or the fixed-size part of every
// instance (binary: `size` bytes; a list counts only its length field, so
// this is a lower bound). ASCII faces must name declared vertices. Throws
// InputError "<file>: truncated PLY: ..." or "<file>: damaged PLY: ...".
void checkPlyLength(const std::string& path, const PlyHeader& h, const std::string& data, std::uint64_t size);

}  // namespace silimp
