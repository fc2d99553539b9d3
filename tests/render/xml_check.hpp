// A strict reader for the XML subset the SVG writer may produce (elements,
// quoted attributes, entities, comments, one declaration), so the render
// tests can check well-formedness and walk the document without an XML
// library in the build. Plumbing (tests of the paper §4 output).
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace silimp::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  // values with entities resolved
  std::vector<XmlElement> children;
  std::string attr(const std::string& key) const;  // "" when absent
};

// The root element of a whole document. Throws std::runtime_error naming
// the byte offset for anything not well-formed: unbalanced or mismatched
// tags, unquoted or repeated attributes, a bare '<' or '&', text or a second
// element outside the root, an unterminated comment or declaration.
XmlElement parseXml(const std::string& text);

// An SVG path's `d` made of absolute M/L commands (and a final Z): the
// points in order. Throws std::runtime_error for other commands or
// malformed numbers.
struct PathData {
  std::vector<Vec2> points;
  bool closed = false;
};
PathData parsePathData(const std::string& d);

}  // namespace silimp::test
