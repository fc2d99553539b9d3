#include "xml_check.hpp"

#include <cctype>
#include <cstdlib>

namespace silimp::test {
namespace {

class Reader {
 public:
  explicit Reader(const std::string& t) : t_(t) {}

  XmlElement document() {
    if (starts("<?xml")) {
      const std::size_t end = t_.find("?>", i_);
      if (end == std::string::npos) fail("unterminated XML declaration");
      i_ = end + 2;
    }
    misc();
    if (i_ >= t_.size() || t_[i_] != '<') fail("expected the root element");
    XmlElement root = element();
    misc();
    if (i_ != t_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("XML not well-formed at byte " + std::to_string(i_) + ": " + why);
  }
  bool starts(const char* s) const { return t_.compare(i_, std::char_traits<char>::length(s), s) == 0; }
  void spaces() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  // Whitespace and comments (outside the root, or between children).
  void misc() {
    for (;;) {
      spaces();
      if (!starts("<!--")) return;
      const std::size_t end = t_.find("-->", i_ + 4);
      if (end == std::string::npos) fail("unterminated comment");
      i_ = end + 3;
    }
  }
  static bool nameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
  static bool nameChar(char c) {
    return nameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
  }
  std::string name() {
    if (i_ >= t_.size() || !nameStart(t_[i_])) fail("expected a name");
    const std::size_t b = i_;
    while (i_ < t_.size() && nameChar(t_[i_])) ++i_;
    return t_.substr(b, i_ - b);
  }
  // Character data up to (not including) `stop`, entities resolved.
  std::string chars(char stop) {
    std::string out;
    while (i_ < t_.size() && t_[i_] != stop) {
      const char c = t_[i_];
      if (c == '<') fail("bare '<'");
      if (c == '&') {
        const std::size_t semi = t_.find(';', i_);
        if (semi == std::string::npos) fail("bare '&'");
        const std::string ent = t_.substr(i_ + 1, semi - i_ - 1);
        if (ent == "amp") out += '&';
        else if (ent == "lt") out += '<';
        else if (ent == "gt") out += '>';
        else if (ent == "quot") out += '"';
        else if (ent == "apos") out += '\'';
        else if (ent.size() > 1 && ent[0] == '#') out += '?';
        else fail("unknown entity &" + ent + ";");
        i_ = semi + 1;
        continue;
      }
      out += c;
      ++i_;
    }
    return out;
  }
  XmlElement element() {
    ++i_;  // '<'
    XmlElement e;
    e.name = name();
    for (;;) {
      const std::size_t before = i_;
      spaces();
      if (i_ >= t_.size()) fail("unterminated start tag <" + e.name);
      if (starts("/>")) {
        i_ += 2;
        return e;
      }
      if (t_[i_] == '>') {
        ++i_;
        break;
      }
      if (i_ == before) fail("attributes must be separated by whitespace");
      const std::string key = name();
      spaces();
      if (i_ >= t_.size() || t_[i_] != '=') fail("attribute " + key + " without '='");
      ++i_;
      spaces();
      if (i_ >= t_.size() || (t_[i_] != '"' && t_[i_] != '\'')) fail("attribute " + key + " not quoted");
      const char q = t_[i_++];
      std::string value = chars(q);
      if (i_ >= t_.size()) fail("unterminated attribute " + key);
      ++i_;
      if (!e.attributes.emplace(key, std::move(value)).second) fail("repeated attribute " + key);
    }
    for (;;) {
      chars('<');  // text between children
      if (i_ >= t_.size()) fail("element <" + e.name + "> not closed");
      if (starts("<!--")) {
        misc();
        continue;
      }
      if (starts("</")) {
        i_ += 2;
        const std::string closing = name();
        if (closing != e.name) fail("</" + closing + "> closes <" + e.name + ">");
        spaces();
        if (i_ >= t_.size() || t_[i_] != '>') fail("malformed end tag");
        ++i_;
        return e;
      }
      e.children.push_back(element());
    }
  }

  const std::string& t_;
  std::size_t i_ = 0;
};

}  // namespace

std::string XmlElement::attr(const std::string& key) const {
  auto it = attributes.find(key);
  return it == attributes.end() ? std::string() : it->second;
}

XmlElement parseXml(const std::string& text) { return Reader(text).document(); }

PathData parsePathData(const std::string& d) {
  PathData out;
  const char* s = d.c_str();
  char command = 0;
  for (;;) {
    while (std::isspace(static_cast<unsigned char>(*s)) || *s == ',') ++s;
    if (!*s) break;
    if (out.closed) throw std::runtime_error("path data continues after Z: " + d.substr(0, 40));
    if (std::isalpha(static_cast<unsigned char>(*s))) {
      command = *s++;
      if (command == 'Z') {
        out.closed = true;
        continue;
      }
      if (command != 'M' && command != 'L') throw std::runtime_error(std::string("unexpected path command ") + command);
      if (command == 'M' && !out.points.empty()) throw std::runtime_error("a second M in one path");
      continue;
    }
    if (!command) throw std::runtime_error("path data does not start with M");
    char* end = nullptr;
    const double x = std::strtod(s, &end);
    if (end == s) throw std::runtime_error("bad number in path data near \"" + std::string(s).substr(0, 12) + "\"");
    s = end;
    while (std::isspace(static_cast<unsigned char>(*s)) || *s == ',') ++s;
    const double y = std::strtod(s, &end);
    if (end == s) throw std::runtime_error("odd count of coordinates in path data");
    s = end;
    out.points.emplace_back(x, y);
    if (command == 'M') command = 'L';  // implicit lineto after the first pair
  }
  return out;
}

}  // namespace silimp::test
